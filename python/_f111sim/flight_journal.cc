#include "flight_journal.h"

#include <utility>

#include "bindings.h"
#include "f111/common/error.h"
#include "f111/scenario/scenario.h"

namespace f111::python {
namespace {

using json = nlohmann::json;

bool same_pilot(const PilotInputs& a, const PilotInputs& b) {
  return a.stick_lon == b.stick_lon && a.stick_lat == b.stick_lat && a.pedal == b.pedal &&
         a.throttle_lever == b.throttle_lever;
}

// Asks the replayed flight to stop at the step the live one was stopped.
class ReplayObserver : public FlightObserver {
 public:
  explicit ReplayObserver(const Flight& flight) : flight_(flight) {}
  void stop_at(std::optional<std::int64_t> step) { stop_at_ = step; }
  bool stop_requested() override { return stop_at_ && flight_.steps() == *stop_at_; }

 private:
  const Flight& flight_;
  std::optional<std::int64_t> stop_at_;
};

const char* kind_name(JournalEntry::Kind kind) {
  switch (kind) {
    case JournalEntry::Kind::kStep:
      return "step";
    case JournalEntry::Kind::kPilotStep:
      return "pilot_step";
    case JournalEntry::Kind::kAdvance:
      return "advance_to";
    case JournalEntry::Kind::kCommand:
      return "command";
  }
  return "step";
}

[[noreturn]] void bad_bytes(const std::string& what) {
  throw InputError({.source = "f111sim.FlightSnapshot",
                    .field = "pickled state",
                    .value = what,
                    .allowed = "bytes written by pickling an f111sim.FlightSnapshot",
                    .problem = "not a snapshot"});
}

JournalEntry entry_from_json(const json& e) {
  JournalEntry entry;
  const std::string kind = e.at("kind").get<std::string>();
  if (kind == "step") {
    entry.kind = JournalEntry::Kind::kStep;
  } else if (kind == "pilot_step") {
    entry.kind = JournalEntry::Kind::kPilotStep;
    const json& p = e.at("pilot");
    entry.pilot.stick_lon = p.at(0).get<double>();
    entry.pilot.stick_lat = p.at(1).get<double>();
    entry.pilot.pedal = p.at(2).get<double>();
    entry.pilot.throttle_lever = p.at(3).get<double>();
  } else if (kind == "advance_to") {
    entry.kind = JournalEntry::Kind::kAdvance;
    entry.t_s = e.at("t_s").get<double>();
  } else if (kind == "command") {
    entry.kind = JournalEntry::Kind::kCommand;
    entry.spec = e.at("spec").get<std::string>();
    entry.bumpless = e.at("bumpless").get<bool>();
  } else {
    bad_bytes("journal entry kind " + kind);
  }
  entry.count = e.value("count", 0L);
  if (e.contains("interrupted_at_step")) {
    entry.interrupted_at_step = e.at("interrupted_at_step").get<std::int64_t>();
  }
  return entry;
}

}  // namespace

void Journal::add(JournalEntry entry) {
  if (!entries.empty()) {
    JournalEntry& last = entries.back();
    const bool steps =
        entry.kind == JournalEntry::Kind::kStep || entry.kind == JournalEntry::Kind::kPilotStep;
    // n steps then m more are n + m steps (each loop stops when the flight
    // ends), unless a Ctrl-C came in between.
    if (steps && last.kind == entry.kind && !last.interrupted_at_step &&
        (entry.kind == JournalEntry::Kind::kStep || same_pilot(last.pilot, entry.pilot))) {
      last.count += entry.count;
      last.interrupted_at_step = entry.interrupted_at_step;
      return;
    }
  }
  entries.push_back(std::move(entry));
}

FlightStatus perform(Flight& flight, const JournalEntry& entry) {
  switch (entry.kind) {
    case JournalEntry::Kind::kStep:
      for (long k = 0; k < entry.count && flight.status() == FlightStatus::kFlying; ++k) {
        flight.step();
      }
      return flight.status();
    case JournalEntry::Kind::kPilotStep:
      for (long k = 0; k < entry.count && flight.status() == FlightStatus::kFlying; ++k) {
        flight.step(entry.pilot);
      }
      return flight.status();
    case JournalEntry::Kind::kAdvance:
      return flight.advance_to(entry.t_s);
    case JournalEntry::Kind::kCommand:
      return flight.command(read_manoeuvre_command(json::parse(entry.spec), kDictSource),
                            entry.bumpless);
  }
  return flight.status();
}

void replay(Flight& flight, const std::vector<JournalEntry>& entries) {
  ReplayObserver observer(flight);
  flight.set_observer(&observer);
  for (const JournalEntry& entry : entries) {
    observer.stop_at(entry.interrupted_at_step);
    perform(flight, entry);
  }
  flight.set_observer(nullptr);
}

json to_json(const Journal& journal) {
  json entries = json::array();
  for (const JournalEntry& entry : journal.entries) {
    json e = {{"kind", kind_name(entry.kind)}};
    switch (entry.kind) {
      case JournalEntry::Kind::kPilotStep:
        e["pilot"] = {entry.pilot.stick_lon, entry.pilot.stick_lat, entry.pilot.pedal,
                      entry.pilot.throttle_lever};
        e["count"] = entry.count;
        break;
      case JournalEntry::Kind::kStep:
        e["count"] = entry.count;
        break;
      case JournalEntry::Kind::kAdvance:
        e["t_s"] = entry.t_s;
        break;
      case JournalEntry::Kind::kCommand:
        e["spec"] = entry.spec;
        e["bumpless"] = entry.bumpless;
        break;
    }
    if (entry.interrupted_at_step) e["interrupted_at_step"] = *entry.interrupted_at_step;
    entries.push_back(std::move(e));
  }
  return {{"key", journal.key}, {"entries", std::move(entries)}};
}

Journal journal_from_json(const json& json_journal) {
  try {
    Journal journal;
    journal.key = json_journal.at("key");
    for (const json& e : json_journal.at("entries")) journal.entries.push_back(entry_from_json(e));
    return journal;
  } catch (const json::exception& error) {
    bad_bytes(error.what());
  }
}

std::string first_difference(const json& expected, const json& actual) {
  for (const auto& [key, value] : expected.items()) {
    if (!actual.contains(key) || actual.at(key) != value) return key;
  }
  for (const auto& [key, value] : actual.items()) {
    if (!expected.contains(key)) return key;
  }
  return "";
}

}  // namespace f111::python
