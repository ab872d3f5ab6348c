#pragma once

// One FMU instance: the FMI 2.0 co-simulation state machine (§4.2.4) over
// a flight of the C API. fmu.cc holds the exported fmi2 functions, which
// only check their pointer arguments, catch everything and call in here.

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "f111sim.h"
#include "fmi2.h"
#include "fmu_model.h"

namespace f111::fmu {

// The standard's states (§4.2.4, figure 10) that this FMU can be in; it
// never computes asynchronously, so "stepInProgress", "stepCanceled" and
// "stepFailed" do not arise.
enum class Phase { kInstantiated, kInitialization, kStepComplete, kTerminated, kError, kFatal };

// Everything an importer sets: the parameters, the database name and the
// inputs (with whether the importer set each before the trim, which decides
// whether it keeps its value or takes the trim's).
struct Settings {
  std::array<double, kRealParameterCount> parameters{};
  std::string database = kDefaultDatabase;
  std::array<double, kInputCount> inputs{};
  std::array<bool, kInputCount> input_set{};
  bool same_trim(const Settings& other) const {
    return parameters == other.parameters && database == other.database;
  }
};

struct TrimFree {
  void operator()(f111sim_trim_result* trim) const { f111sim_trim_free(trim); }
};
struct FlightFree {
  void operator()(f111sim_flight* flight) const { f111sim_flight_free(flight); }
};
struct SnapshotFree {
  void operator()(f111sim_snapshot* snapshot) const { f111sim_snapshot_free(snapshot); }
};
struct DatabaseFree {
  void operator()(f111sim_database* database) const { f111sim_database_free(database); }
};
using SharedTrim = std::shared_ptr<f111sim_trim_result>;
using FlightPointer = std::unique_ptr<f111sim_flight, FlightFree>;
using SnapshotPointer = std::unique_ptr<f111sim_snapshot, SnapshotFree>;
using DatabasePointer = std::unique_ptr<f111sim_database, DatabaseFree>;

// A saved FMU state (fmi2GetFMUstate): the settings, the phase, and the
// flight as a snapshot of the trim it was flown from, or, after
// fmi2DeSerializeFMUstate, as the snapshot's bytes to restore on a flight
// trimmed again from the same settings (the trim is deterministic).
struct SavedState {
  Phase phase = Phase::kInstantiated;
  Settings settings;
  double start_time = 0.0;
  double stop_time = 0.0;
  bool stop_time_defined = false;
  bool ended = false;
  bool has_flight = false;
  SharedTrim trim;
  SnapshotPointer snapshot;
  std::vector<char> snapshot_bytes;
};

class Instance {
 public:
  Instance(std::string name, const fmi2CallbackFunctions& callbacks, std::string data_dir,
           bool logging_on);

  // Logs through the importer's logger: errors always (logStatusError),
  // the rest in the categories enabled by fmi2SetDebugLogging.
  void log(fmi2Status status, const char* category, const std::string& message) const;
  fmi2Status error(const std::string& message);  // logs, enters the error state
  void log_call(const char* function) const { log(fmi2OK, "logCalls", function); }

  fmi2Status set_debug_logging(bool on, size_t count, const fmi2String categories[]);
  fmi2Status setup_experiment(double start_time, bool stop_defined, double stop_time);
  fmi2Status enter_initialization();
  fmi2Status exit_initialization();
  fmi2Status terminate();
  fmi2Status reset();

  fmi2Status get_real(const fmi2ValueReference vr[], size_t n, fmi2Real value[]);
  fmi2Status get_integer(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]);
  fmi2Status get_string(const fmi2ValueReference vr[], size_t n, fmi2String value[]);
  fmi2Status set_real(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]);
  fmi2Status set_string(const fmi2ValueReference vr[], size_t n, const fmi2String value[]);
  // No Boolean variables, and no settable Integer ones.
  fmi2Status refuse_values(const char* function, size_t n);

  fmi2Status do_step(double current_time, double step_size);
  fmi2Status last_successful_time(fmi2Real* value) const;
  fmi2Status terminated(fmi2Boolean* value) const;

  fmi2Status get_state(fmi2FMUstate* state);
  fmi2Status set_state(const SavedState& state);
  fmi2Status serialized_size(const SavedState& state, size_t* size);
  fmi2Status serialize(const SavedState& state, fmi2Byte bytes[], size_t size);
  fmi2Status deserialize(const fmi2Byte bytes[], size_t size, fmi2FMUstate* state);

  Phase phase() const { return phase_; }
  const std::string& name() const { return name_; }
  // Refuses a call in a phase not listed (fmi2Error, logged).
  bool allowed(const char* function, std::initializer_list<Phase> phases);

 private:
  Settings start_settings() const;
  // Trims at the settings and starts the flight (unless it is already
  // trimmed at them), then gives the inputs the importer did not set the
  // trim's controls. False (logged, error state) when the trim fails.
  bool ensure_flight();
  bool start_flight(const SharedTrim& trim);
  void refresh_outputs();
  bool condition(f111sim_trim_condition& out);
  std::vector<char> snapshot_bytes(const SavedState& state);
  // The state's bytes; false (logged, error state) when its flight cannot
  // be written (it ended: only a flying aircraft's snapshot has bytes).
  bool encode(const SavedState& state, std::vector<char>& out, const char* function);

  std::string name_;
  fmi2CallbackLogger logger_ = nullptr;
  fmi2ComponentEnvironment environment_ = nullptr;
  std::string data_dir_;
  bool logging_on_ = false;
  std::set<std::string> categories_;  // empty with logging on: all

  Phase phase_ = Phase::kInstantiated;
  Settings settings_;
  double start_time_ = 0.0;
  double stop_time_ = 0.0;
  bool stop_time_defined_ = false;
  bool ended_ = false;  // the flight ended (ground contact, divergence, ...)

  DatabasePointer database_;
  std::string database_variant_;
  SharedTrim trim_;
  Settings trimmed_for_;
  FlightPointer flight_;
  double dt_s_ = 0.0;
  std::vector<double> columns_;
  int flight_status_ = F111SIM_FLYING;
};

}  // namespace f111::fmu
