#pragma once

// A manoeuvre generator (report §4, §5): given the aircraft's state at each
// simulation step it produces the pilot's controls for the coming step
// (through the state controllers of §3, per Table 7) and the references it
// is tracking, for the outputs. The run loop (sim component) owns the
// sequencing: it creates a generator from its spec, calls start() once with
// the state the previous manoeuvre ended in, then step() every dt until the
// manoeuvre's duration is flown.

#include <limits>
#include <memory>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/control/controller_gains.h"
#include "f111/fcs/fcs_types.h"

namespace f111 {

// The references of one step; a reference the manoeuvre does not use is NaN.
struct ManoeuvreReferences {
  static constexpr double kUnused = std::numeric_limits<double>::quiet_NaN();
  double tas_mps = kUnused;
  double alpha_rad = kUnused;
  double altitude_m = kUnused;
  double gamma_rad = kUnused;
  double phi_rad = kUnused;
  double normal_accel_g = kUnused;
  double heading_rad = kUnused;
  double xe_m = kUnused;  // ground-track references (general Cartesian form, §5.3)
  double ye_m = kUnused;
};

// What a generator sees at each step: the model, the current state and
// everything evaluated at it (α̇, γ̇, an, ... in outputs.airframe and
// rates), the step and the time since the manoeuvre started.
struct ManoeuvreContext {
  const AircraftModel& model;
  const AircraftState& state;
  const AircraftDerivative& derivative;  // evaluate(model, state, last inputs)
  double time_s = 0.0;                   // since the start of this manoeuvre
  double dt_s = 1.0 / 60.0;
};

// What a manoeuvre starts from: the trim of the run for the first, the
// end of the previous one otherwise. "Trim" values in the report's
// manoeuvre equations are these start values (V0, h0, α0, ψ0, δT0 ...).
struct ManoeuvreStart {
  const AircraftModel& model;
  const AircraftState& state;
  const AircraftDerivative& derivative;
  PilotInputs inputs;     // the controls in force at the start
  ControllerGains gains;  // scheduled at the start (§3.3) with overrides applied
  double dt_s = 1.0 / 60.0;
};

struct ManoeuvreCommand {
  PilotInputs inputs;  // stick, pedal, throttle lever after the throttle profile
  ManoeuvreReferences references;
};

// Which controls a manoeuvre flies (Table 7). A control it does not fly is
// held at its start value; a host of the flight loop may hold the aircraft
// instead (sim's UnflownAxes).
struct ManoeuvreAxes {
  bool longitudinal = true;  // stick_lon: every generator flies it
  bool lateral = true;       // stick_lat (and pedal) through the bank controller
  bool throttle = true;      // the lever: the velocity controller or a scripted profile
};

class Manoeuvre {
 public:
  virtual ~Manoeuvre() = default;
  // Short name as in scenario files, e.g. "level_turn".
  virtual std::string type() const = 0;
  // The duration t_d of the manoeuvre, s.
  virtual double duration_s() const = 0;
  // Called once before the first step. Resets every controller and filter.
  virtual void start(const ManoeuvreStart& start) = 0;
  // The controls for [t, t + dt) and the references at t.
  virtual ManoeuvreCommand step(const ManoeuvreContext& context) = 0;
  // The controls the manoeuvre flies; meaningful after start().
  virtual ManoeuvreAxes flown_axes() const = 0;
  // A deep copy with every controller, filter and reference state, for a
  // flight's snapshots.
  virtual std::unique_ptr<Manoeuvre> clone() const = 0;
};

}  // namespace f111
