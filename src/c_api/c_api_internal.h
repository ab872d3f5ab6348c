#pragma once

// The C API's handles and its one error path, shared by its source files.
// Every entry point runs its body through guarded(), which turns each
// exception into a result code and the thread's last-error text, so that
// none crosses the C boundary.

#include <cstdint>
#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"
#include "f111sim.h"

struct f111sim_database {
  std::shared_ptr<const f111::AircraftDatabase> database;
  std::string variant;
};

struct f111sim_trim_result {
  std::shared_ptr<const f111::AircraftModel> model;
  f111::TrimSummary summary;
  std::string report;
};

// A flight and what the C API adds to it: a scenario's manoeuvres still to
// fly, and whether the pilot (rather than a manoeuvre) flies it, which is
// what makes a snapshot expressible in bytes.
struct f111sim_flight {
  std::unique_ptr<f111::Flight> flight;
  std::vector<std::unique_ptr<f111::Manoeuvre>> sequence;
  std::size_t next_in_sequence = 0;
  bool sequence_active = false;
  bool completed = false;
  bool manoeuvre_commanded = false;  // since the last pilot step or restore
  mutable std::string failure_text;  // f111sim_flight_failure's text, kept for the caller
};

// The in-memory snapshot restores everything bit for bit; the plain part
// is what a byte buffer carries (present when the flight was under the
// pilot or at rest).
struct f111sim_snapshot {
  struct Plain {
    f111::AircraftState state;
    f111::PilotInputs inputs;
    double time_s = 0.0;
  };
  std::optional<f111::FlightSnapshot> full;
  std::optional<Plain> plain;
  std::size_t next_in_sequence = 0;
  bool sequence_active = false;
  bool completed = false;
  bool manoeuvre_commanded = false;
};

namespace f111::c_api {

void set_last_error(std::string text);
void clear_last_error();

// An error the C API raises itself, with its code.
struct CallError {
  int code;
  std::string text;
};

[[noreturn]] inline void fail(int code, std::string text) {
  throw CallError{code, std::move(text)};
}

template <typename T>
T& require(T* handle, const char* function, const char* argument) {
  if (handle == nullptr) {
    fail(F111SIM_ERROR_INVALID_ARGUMENT, std::string(function) + ": " + argument +
                                             " is NULL (a valid handle or pointer is needed)");
  }
  return *handle;
}

// Runs body(); maps whatever it throws to a code and the last error.
template <typename Body>
int guarded(const char* function, Body&& body) noexcept {
  try {
    clear_last_error();
    return body();
  } catch (const CallError& error) {
    set_last_error(error.text);
    return error.code;
  } catch (const InputError& error) {
    set_last_error(std::string(function) + ": " + error.what());
    return F111SIM_ERROR_INPUT;
  } catch (const std::bad_alloc&) {
    set_last_error(std::string(function) + ": out of memory");
    return F111SIM_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& error) {
    set_last_error(std::string(function) + ": " + error.what());
    return F111SIM_ERROR_INTERNAL;
  } catch (...) {
    set_last_error(std::string(function) + ": an unknown exception");
    return F111SIM_ERROR_INTERNAL;
  }
}

}  // namespace f111::c_api
