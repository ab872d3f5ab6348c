#pragma once

// Pieces shared by the generators (private to src/manoeuvre): the aircraft
// quantities the controllers read, the throttle channel (velocity
// controller, a held lever or a scripted lever profile), bumpless
// controller starts, and the common base of the generators.

#include <optional>
#include <string>
#include <vector>

#include "f111/common/units.h"
#include "f111/control/alpha_controller.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/bank_controller.h"
#include "f111/control/climb_angle_controller.h"
#include "f111/control/velocity_controller.h"
#include "f111/fcs/throttle_profile.h"
#include "f111/manoeuvre/manoeuvre.h"
#include "f111/manoeuvre/reference_profiles.h"
#include "f111/manoeuvre/specs.h"
#include "f111/manoeuvre/turn_reference.h"

namespace f111::manoeuvre_detail {

// The measurements of one instant, from the state and its derivative.
struct Measured {
  double alpha_rad = 0.0;
  double alpha_dot_radps = 0.0;
  double tas_mps = 0.0;
  double tas_dot_mps2 = 0.0;
  double altitude_m = 0.0;
  double climb_rate_mps = 0.0;
  double gamma_rad = 0.0;
  double gamma_dot_radps = 0.0;
  double bank_rad = 0.0;
  double bank_rate_radps = 0.0;
  double track_heading_rad = 0.0;
  double mach = 0.0;
  double drag_N = 0.0;  // the aerodynamic drag (A5)
  // cos γ and cos φ as the airframe's evaluation at the state computed them
  // (equal to std::cos of gamma_rad and bank_rad), for eq. 20's limits.
  double cos_gamma = 1.0;
  double cos_bank = 1.0;
};

Measured measure(const AircraftState& state, const AircraftDerivative& derivative);
inline Measured measure(const ManoeuvreContext& c) { return measure(c.state, c.derivative); }
inline Measured measure(const ManoeuvreStart& s) { return measure(s.state, s.derivative); }

// The engine's steady thrust against lever position at a manoeuvre's start
// altitude and Mach, over the lever's valid zones up to an upper limit, and
// its inverse: the lever increment a thrust increment needs
// (VelocityGains::climb_thrust_feedforward). A thrust between two zones maps
// into the gap between them, which the throttle profile resolves.
class ThrustLeverMap {
 public:
  ThrustLeverMap(const ManoeuvreStart& start, double upper_limit);

  // The lever increment from the start's steady thrust to that thrust plus
  // `thrust_increment_N`, the target clamped to the thrust the map spans.
  double lever_increment(double thrust_increment_N) const;
  // The lever that gives `thrust_N`, clamped as above.
  double lever_for_thrust(double thrust_N) const;

 private:
  std::vector<double> levers_;     // ascending
  std::vector<double> thrusts_N_;  // strictly ascending
  double start_thrust_N_ = 0.0;    // the start's steady thrust, within the map
  double start_lever_ = 0.0;       // lever_for_thrust(start_thrust_N_)
};

// The thrust increment a climb at γ_ref asks for against the start's γ0 at
// a constant speed: m g (sin γ_ref − sin γ0), the weight's component along
// the path (A5).
double climb_thrust_increment_N(double mass_kg, double sin_gamma_ref, double sin_gamma_start);

class ThrottleChannel;

// The thrust feed-forwards (not the report's; docs/controllers.md): built at
// a manoeuvre's start, armed only when `enabled` (the gains' option) and the
// channel holds speed, and then arming the channel with the start
// condition's thrust map (levers up to `upper_limit`). The increment is the
// thrust the reference asks for beyond the start's plus the drag the
// aircraft has gained since the start (A5's D: a pull-up's or a turn's
// induced drag); inactive, it is 0.
class ThrustFeedforward {
 public:
  ThrustFeedforward() = default;
  ThrustFeedforward(const ManoeuvreStart& start, ThrottleChannel& channel, bool enabled,
                    double upper_limit);
  // A constant-speed climb or dive (climb_thrust_feedforward): the weight's
  // component along the reference path against the start's
  // (climb_thrust_increment_N).
  double climb_increment_N(double sin_gamma_ref, double drag_N) const;
  // Level flight (speed_change_thrust_feedforward, turn_thrust_feedforward):
  // m V̇_ref for the reference's acceleration (0 in a turn).
  double level_increment_N(double tas_ref_rate_mps2, double drag_N) const;

 private:
  bool active_ = false;
  double mass_kg_ = 0.0;
  double sin_gamma_start_ = 0.0;
  double drag_start_N_ = 0.0;
};

// The throttle lever of a manoeuvre: the velocity controller holding a
// speed reference, the start lever held, or a scripted demand through the
// throttle profile.
class ThrottleChannel {
 public:
  static ThrottleChannel speed_hold(const VelocityGains& gains, double start_lever,
                                    double upper_limit);
  static ThrottleChannel held(double start_lever);
  static ThrottleChannel scripted(PiecewiseLinear demand, double start_lever, double upper_limit);

  // The lever for [t, t + dt). tas_ref is read only when holding speed;
  // thrust_increment_N only when holding speed with a thrust feed-forward.
  double step(double time_s, double dt_s, double tas_ref_mps, std::optional<double> tas_ref_rate,
              const Measured& measured, double thrust_increment_N = 0.0);
  // Holding speed, the lever also moves by the map's increment for the
  // thrust increment step() is given (VelocityGains::
  // climb_thrust_feedforward). Ignored by a held or scripted lever.
  void add_thrust_feedforward(ThrustLeverMap map);
  bool holds_speed() const { return velocity_.has_value(); }
  // False when the lever is only held at its start position.
  bool flies_lever() const { return velocity_.has_value() || profile_.has_value(); }

 private:
  ThrottleChannel(double start_lever, PiecewiseLinear demand);

  double start_lever_;
  PiecewiseLinear demand_;
  std::optional<VelocityController> velocity_;
  std::optional<ThrottleProfile> profile_;
  std::optional<ThrustLeverMap> thrust_feedforward_;
};

// The channel for a ThrottleSpec at a start lever.
ThrottleChannel make_throttle_channel(const ThrottleSpec& spec, const VelocityGains& gains,
                                      double start_lever);

// The throttle upper limit of a spec (15 when absent).
double throttle_upper_limit(const ThrottleSpec& spec);

// Bumpless starts: integrators preloaded so that the first command, with
// zero error and the measured rates, equals the start control.
void start_bumpless(AlphaController& controller, double start_stick_lon, const Measured& m);
void start_bumpless(BankController& controller, double start_stick_lat, const Measured& m,
                    double bank_ref_rate_radps);
void start_bumpless(ClimbAngleController& controller, double start_stick_lon);

// Controller inputs from the measurements.
AlphaControllerInput alpha_input(double alpha_ref_rad, const Measured& m);
AltitudeControllerInput altitude_input(double altitude_ref_m, std::optional<double> rate_ref_mps,
                                       double bank_ref_rad, const Measured& m);
BankControllerInput bank_input(double bank_ref_rad, std::optional<double> rate_ref_radps,
                               const Measured& m);
ClimbAngleControllerInput climb_angle_input(double gamma_ref_rad, const Measured& m);
TurnMeasurement turn_measurement(const Measured& m);

// +1 for a right turn, -1 for a left.
double direction_sign(TurnDirection direction);

// |φ_ss| of a turn given by bank or by normal acceleration (eq. 28).
double steady_bank_rad(TurnSpecification specification, const std::optional<double>& bank_deg,
                       const std::optional<double>& normal_accel_g);

// The level turn's reference (§4.5) for a spec with its turn fields
// (LevelTurnSpec, AltitudeChangeTurnSpec).
template <class TurnSpec>
TurnReferenceSpec level_turn_reference_spec(const TurnSpec& spec, HeadingIntegrand integrand) {
  TurnReferenceSpec turn;
  turn.direction = direction_sign(spec.direction);
  turn.bank_ss_rad = steady_bank_rad(spec.specification, spec.bank_deg, spec.normal_accel_g);
  if (spec.termination == TurnTermination::kHeadingChange) {
    turn.heading_change_rad = deg_to_rad(spec.heading_change_deg.value_or(0.0));
  } else {
    turn.bank_duration_s = spec.bank_duration_s;
  }
  turn.integrand = integrand;
  return turn;
}

// The axes of a generator from its optional channels.
inline ManoeuvreAxes axes_of(bool has_bank_channel,
                             const std::optional<ThrottleChannel>& throttle) {
  return {.longitudinal = true,
          .lateral = has_bank_channel,
          .throttle = throttle.has_value() && throttle->flies_lever()};
}

// What every generator keeps: its type and duration, the start controls,
// gains and measurements, and the step validity checks.
class GeneratorBase : public Manoeuvre {
 public:
  GeneratorBase(std::string_view type, double duration_s) : type_(type), duration_s_(duration_s) {}
  std::string type() const override { return type_; }
  double duration_s() const override { return duration_s_; }

 protected:
  // Records the start; throws InputError for a start without a positive
  // step or airspeed.
  void record_start(const ManoeuvreStart& start);
  // Throws ComputationError if step() is called before start().
  void require_started() const;

  const PilotInputs& start_inputs() const { return start_inputs_; }
  const ControllerGains& gains() const { return gains_; }
  const Measured& start_measured() const { return start_measured_; }

 private:
  std::string type_;
  double duration_s_;
  bool started_ = false;
  PilotInputs start_inputs_;
  ControllerGains gains_;
  Measured start_measured_;
};

}  // namespace f111::manoeuvre_detail
