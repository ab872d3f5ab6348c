#pragma once

// What a Python Flight did since its start, so that a snapshot can be
// written as bytes (pickled) and restored in another process: the flight's
// identity (its start state and controls, model and options: the "key")
// and every host call that moved it on. The loop is deterministic, so
// replaying the calls on a flight with the same key reproduces the state
// bit for bit, whatever manoeuvre, controller, filter or turbulence state
// it holds; a byte image of those would need every manoeuvre's internals
// written out (the C API's serialisation covers only a flight without one).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "f111/sim/flight.h"

namespace f111::python {

struct JournalEntry {
  enum class Kind { kStep, kPilotStep, kAdvance, kCommand };
  Kind kind = Kind::kStep;
  long count = 0;        // kStep, kPilotStep: the steps asked for
  PilotInputs pilot;     // kPilotStep
  double t_s = 0.0;      // kAdvance
  std::string spec;      // kCommand: the manoeuvre entry as JSON text
  bool bumpless = true;  // kCommand
  // Ctrl-C ended the call: the flight's stop poll answered yes at this step.
  std::optional<std::int64_t> interrupted_at_step;
};

struct Journal {
  nlohmann::json key;  // the start the entries are relative to
  std::vector<JournalEntry> entries;
  // False once a snapshot of another flight (another key) was restored
  // natively: the entries no longer replay from `key`.
  bool replayable = true;

  // Appends, merging steps with the previous entry when that is the same.
  void add(JournalEntry entry);
};

// The host call, on `flight` (shared by the live call and the replay).
FlightStatus perform(Flight& flight, const JournalEntry& entry);

// Replays `entries` on a flight at its start (no observer of its own).
void replay(Flight& flight, const std::vector<JournalEntry>& entries);

nlohmann::json to_json(const Journal& journal);
// Throws InputError naming what is wrong in bytes that are not a journal.
Journal journal_from_json(const nlohmann::json& json);

// The first key of `expected` whose value differs in `actual` (empty when
// they are the same), for the message that refuses a snapshot.
std::string first_difference(const nlohmann::json& expected, const nlohmann::json& actual);

}  // namespace f111::python
