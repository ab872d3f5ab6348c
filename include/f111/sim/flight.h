#pragma once

// The simulation loop (report §6.1): trim, then fly a sequence of
// manoeuvres at the simulation rate with RK4, each starting from the state
// the previous one ended in and with the controller gains rescheduled at
// its start (§3.3). Samples go to an observer at the output rate; a flight
// that leaves the model's domain stops with the reason, the time and the
// state, and everything recorded up to then is kept.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/units.h"
#include "f111/control/controller_gains.h"
#include "f111/database/table.h"
#include "f111/io/sample.h"
#include "f111/manoeuvre/manoeuvre.h"
#include "f111/trim/trim.h"

namespace f111 {

struct FlightOptions {
  double simulation_rate_hz = 60.0;
  double output_rate_hz = 10.0;  // simulation_rate_hz / output_rate_hz must be whole
  bool IsValid(std::string* why) const;
};

struct FlightPlan {
  std::shared_ptr<const AircraftDatabase> database;
  AircraftConfig aircraft;
  TrimCondition trim;
  ControllerGainOverrides gain_overrides;
  std::vector<std::unique_ptr<Manoeuvre>> manoeuvres;
  FlightOptions options;
};

struct ManoeuvreRecord {
  int index = 0;  // 1-based
  std::string type;
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  ControllerGains gains;  // as scheduled at the start, with overrides
  Sample end;             // the state the manoeuvre ended in
};

// How a flight stands. Everything but kFlying ends it; each end other
// than a completed plan is reported as a FlightFailure, not thrown.
enum class FlightStatus {
  kFlying,
  kCompleted,          // the plan's manoeuvres are all flown
  kTrimFailed,         // no equilibrium for the initial condition
  kManoeuvreRejected,  // a manoeuvre could not be designed at its start condition
  kGroundContact,      // the altitude reached zero
  kDiverged,           // the state stopped being numbers or left the model's domain
  kLeftDatabase,       // α left the aerodynamic tables
  kFuelExhausted,      // the mass reached the empty mass
  kInterrupted,        // the host asked the flight to stop
};

// "flying", "completed", "trim_failed", "manoeuvre_rejected",
// "ground_contact", "diverged", "left_database", "fuel_exhausted",
// "interrupted".
const char* to_string(FlightStatus status);

struct FlightFailure {
  FlightStatus status = FlightStatus::kDiverged;
  std::string reason;
  double time_s = 0.0;
  int manoeuvre = 0;
  Sample state;
};

struct FlightSummary {
  bool ok() const { return !failure.has_value(); }
  std::optional<FlightFailure> failure;
  TrimSummary trim;
  std::vector<ManoeuvreRecord> manoeuvres;
  std::vector<OutOfRangeCount> out_of_range_lookups;
  long steps = 0;
  double wall_time_s = 0.0;

  std::string BriefReport() const;
  // The trim, each manoeuvre's flight-condition block and the brief report,
  // in the console units.
  std::string FullReport(UnitSystem units = UnitSystem::kSI) const;
};

// Receives the flight as it is flown; every method has a default that does
// nothing.
class FlightObserver {
 public:
  virtual ~FlightObserver() = default;
  virtual void on_trim(const TrimSummary& /*trim*/) {}
  virtual void on_manoeuvre_start(const ManoeuvreRecord& /*record*/) {}
  virtual void on_sample(const Sample& /*sample*/) {}
  virtual void on_progress(double /*time_s*/, const ManoeuvreRecord& /*current*/) {}
  virtual void on_manoeuvre_end(const ManoeuvreRecord& /*record*/) {}
  virtual void on_failure(const FlightFailure& /*failure*/) {}
  // Polled once a step: true ends the flight with FlightStatus::kInterrupted
  // (e.g. a signal handler's flag), the outputs so far kept.
  virtual bool stop_requested() { return false; }
};

// Flies the plan. Throws InputError only for invalid options or plan; a
// trim that cannot be found or a flight that diverges is reported in the
// summary (failure) rather than thrown.
FlightSummary fly(FlightPlan& plan, FlightObserver& observer);

// The report's end-of-manoeuvre flight-condition block for a sample, in the
// console units (§UNITS: British prints thrust lbf, velocity kn, Xe/Ye nmi).
std::string flight_condition_report(const Sample& sample, UnitSystem units = UnitSystem::kSI);

}  // namespace f111
