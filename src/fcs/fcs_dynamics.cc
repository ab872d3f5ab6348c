#include "f111/fcs/fcs_dynamics.h"

#include <cmath>

#include "f111/common/units.h"
#include "f111/fcs/pilot_inputs.h"

namespace f111 {

namespace {

// First-order lag 1/(s/a + 1) realised as x' = -a x + u with output a x:
// the stick lag circuits G2 and G8 (eqs 2 and 8, C10 and C25), a = 2 rad/s.
constexpr double kStickLagPole_radps = 2.0;

// One critically damped notch stage of the structural filters G3, G9 and of
// the lateral acceleration network G12 (eqs 3, 9, 14):
//   x_rate' = -2w x_rate - w^2 x_pos + input,  x_pos' = x_rate,
//   output  = input - (2w - 0.1w) x_rate,
// so that output/input = ((s/w)^2 + 0.1 (s/w) + 1) / (s/w + 1)^2, a notch
// with zero damping 0.05 at the pole frequency w (docs/fcs.md).
struct NotchStage {
  double two_omega;      // 2w
  double omega_squared;  // w^2
  double zero_shift;     // 1.9w: moves the double pole to the notch zeros
};

// Pitch structural notch G3: w = 50 and 85 rad/s (C11-C14, C15).
constexpr NotchStage kPitchNotch50{100.0, 2500.0, 95.0};
constexpr NotchStage kPitchNotch85{170.0, 7225.0, 161.5};
// Roll structural notch G9: w = 45 and 78 rad/s (C26-C29, C31).
constexpr NotchStage kRollNotch45{90.0, 2025.0, 85.5};
constexpr NotchStage kRollNotch78{156.0, 6084.0, 148.2};
// Lateral acceleration notch of G12: w = 60 rad/s (C40-C42; "114" in C42).
constexpr NotchStage kLateralAccelNotch60{120.0, 3600.0, 114.0};

double notch_rate_derivative(const NotchStage& stage, double input, double rate_state,
                             double position_state) {
  return -stage.two_omega * rate_state - stage.omega_squared * position_state + input;
}

double notch_output(const NotchStage& stage, double input, double rate_state) {
  return input - stage.zero_shift * rate_state;
}

// The damper servos G4, G10, G13 (eqs 4, 10, 15): 1/((s/52)^2 + 1.4 (s/52) + 1),
//   x_rate' = -72.8 x_rate - 2704 x_pos + input, x_pos' = x_rate, output 2704 x_pos.
constexpr double kDamperTwoZetaOmega_radps = 72.8;     // 2 * 0.7 * 52
constexpr double kDamperOmegaSquared_radps2 = 2704.0;  // 52^2

double damper_rate_derivative(double input, double rate_state, double position_state) {
  return -kDamperTwoZetaOmega_radps * rate_state - kDamperOmegaSquared_radps2 * position_state +
         input;
}

// Series trim actuator G5 = 3.6 / (s (s/18 + 1)) (eq. 5, C17-C18), driven by
// the damper output 2704 x21 and read out as 64.8 x23 = 3.6 * 18 x23.
constexpr double kSeriesTrimPole_radps = 18.0;

// Pitch inverse model G1 (eq. 1, C21-C24): the poles (s + 2)(s + 30) then
// (s + 60)(s + 75); the three feed terms place the numerator
// 4500 (3.75 s^2 + 24 s + 60) = 270000 ((s/4)^2 + 2 (0.8)(s/4) + 1).
constexpr double kPitchModelStage1Sum_radps = 32.0;         // 2 + 30
constexpr double kPitchModelStage1Product_radps2 = 60.0;    // 2 * 30
constexpr double kPitchModelStage2Sum_radps = 135.0;        // 60 + 75
constexpr double kPitchModelStage2Product_radps2 = 4500.0;  // 60 * 75, also the output scale
constexpr double kPitchModelDirectFeed = 3.75;              // 60 / 16
constexpr double kPitchModelRateFeed_radps = 96.0;          // 32 * 3.75 - 24
constexpr double kPitchModelStateFeed_radps2 = 165.0;       // 60 * 3.75 - 60

// C20: normal acceleration weighted 4 deg/s per g against pitch rate in
// deg/s ("a ratio of 4g to 1 deg/s", §2.2.2).
constexpr double kCompositeWeightPerG_degps = 4.0;

// Roll inverse model G7 = (s/5.5 + 1)^2 / ((s/2 + 1)(s/45 + 1)(s/130 + 1))
// (eq. 7, C35-C37): a chain of lags 130, 45, 2 rad/s whose couplings place
// the double zero at 5.5 rad/s; the output scale 386.8 is 2*45*130/5.5^2 =
// 386.78 rounded by the report (DC gain 1.00006).
constexpr double kRollModelPole1_radps = 130.0;
constexpr double kRollModelPole2_radps = 45.0;
constexpr double kRollModelPole3_radps = 2.0;
constexpr double kRollModelCoupling1_radps = 124.5;  // 130 - 5.5
constexpr double kRollModelCoupling2_radps = 39.5;   // 45 - 5.5
constexpr double kRollModelOutputScale = 386.8;

// Yaw-rate washout G11 = 1.59 s / (s + 1) as modelled (eq. 12, C38, C43),
// deg of rudder per deg/s of yaw rate at high frequency.
constexpr double kYawWashoutPole_radps = 1.0;
constexpr double kYawRateGain_deg_per_degps = 1.59;

// The first-order lag of G12, 1/(s/20 + 1), realised as x45 with output
// 20 x45 in g (C42, C43).
constexpr double kLateralAccelLagPole_radps = 20.0;

// Composite pitch rate at the accelerometer, deg/s (C20): the stability-axis
// incremental load factor (V/g)(q - alpha_dot) plus the pitch acceleration
// seen Xacc forward of the cg, both in g and weighted 4, plus rd q.
double composite_pitch_rate_feedback_degps(const FcsSensors& s, const FcsConfig& config) {
  const double load_factor_increment_g =
      s.tas_mps / kGravity_mps2 * (s.q_radps - s.alpha_dot_radps);
  const double accelerometer_offset_g = s.q_dot_radps2 * config.accelerometer_x_m / kGravity_mps2;
  return kCompositeWeightPerG_degps * (load_factor_increment_g + accelerometer_offset_g) +
         kDegPerRad * s.q_radps;
}

// Lateral specific force at the accelerometer, in g (C39): the body-axis
// side acceleration V (beta_dot - p sin(alpha) + r cos(alpha)) plus the
// angular-acceleration terms of the offset, less gravity's body-y component.
double lateral_acceleration_g(const FcsSensors& s, const SensedAngleTrig& trig,
                              const FcsConfig& config) {
  const double kinematic_mps2 =
      s.tas_mps * (s.beta_dot_radps - s.p_radps * trig.sin_alpha + s.r_radps * trig.cos_alpha);
  const double offset_mps2 =
      -config.accelerometer_z_m * s.p_dot_radps2 + config.accelerometer_x_m * s.r_dot_radps2;
  return (kinematic_mps2 + offset_mps2) / kGravity_mps2 - trig.cos_theta * trig.sin_phi;
}

}  // namespace

SensedAngleTrig sensed_angle_trig(const FcsSensors& sensors) {
  return {.sin_alpha = std::sin(sensors.alpha_rad),
          .cos_alpha = std::cos(sensors.alpha_rad),
          .sin_phi = std::sin(sensors.phi_rad),
          .cos_theta = std::cos(sensors.theta_rad)};
}

FcsSignals fcs_signals(const FcsState& x, const PilotInputs& inputs, const FcsSensors& sensors,
                       const FcsConfig& config) {
  return fcs_signals(x, inputs, sensors, sensed_angle_trig(sensors), config);
}

FcsSignals fcs_signals(const FcsState& x, const PilotInputs& inputs, const FcsSensors& sensors,
                       const SensedAngleTrig& trig, const FcsConfig& config) {
  const PilotInputs u = clamp_pilot_inputs(inputs);
  FcsSignals sig;
  sig.demands = gearing_of_clamped(u, config);

  sig.qfb_degps = composite_pitch_rate_feedback_degps(sensors, config);
  sig.pitch_demand_lagged_degps = kStickLagPole_radps * x.x15;
  sig.pitch_model_output_degps = kPitchModelStage2Product_radps2 * x.x28;
  // Both demand and feedback enter negatively, as printed in C11, C13, C15.
  sig.pitch_error_degps = -(sig.pitch_demand_lagged_degps + sig.pitch_model_output_degps);
  sig.pitch_notch_output_degps =
      notch_output(kPitchNotch85, notch_output(kPitchNotch50, sig.pitch_error_degps, x.x16), x.x18);
  sig.pitch_damper_output_deg = kDamperOmegaSquared_radps2 * x.x21;
  sig.series_trim_output_deg = kSeriesTrimOutputScale_deg * x.x23;
  sig.elevator_demand_deg = sig.demands.elevator_demand_deg + sig.pitch_damper_output_deg +
                            sig.series_trim_output_deg;  // C19

  sig.roll_demand_lagged_degps = kStickLagPole_radps * x.x29;
  sig.roll_rate_feedback_degps = kRollModelOutputScale * x.x39;
  sig.roll_error_degps = -(sig.roll_demand_lagged_degps + sig.roll_rate_feedback_degps);
  sig.roll_notch_output_degps =
      notch_output(kRollNotch78, notch_output(kRollNotch45, sig.roll_error_degps, x.x30), x.x32);
  sig.roll_damper_output_deg = kDamperOmegaSquared_radps2 * x.x35;
  sig.aileron_demand_deg = sig.demands.aileron_demand_deg + sig.roll_damper_output_deg;  // C33
  sig.spoiler_demand_deg = sig.demands.spoiler_demand_deg;                               // C34

  sig.lateral_acceleration_g = lateral_acceleration_g(sensors, trig, config);
  sig.lateral_acceleration_filtered_g = kLateralAccelLagPole_radps * x.x45;
  sig.yaw_rate_washout_deg = kYawRateGain_deg_per_degps * (kDegPerRad * sensors.r_radps - x.x40);
  sig.yaw_damper_output_deg = kDamperOmegaSquared_radps2 * x.x48;
  sig.rudder_demand_deg = sig.demands.rudder_demand_deg + sig.yaw_damper_output_deg;  // C45

  sig.throttle_demand = u.throttle_lever;
  return sig;
}

FcsState fcs_derivatives(const FcsState& x, const PilotInputs& inputs, const FcsSensors& sensors,
                         const FcsConfig& config) {
  return fcs_derivatives_from_signals(x, fcs_signals(x, inputs, sensors, config), sensors, config);
}

FcsState fcs_derivatives_from_signals(const FcsState& x, const FcsSignals& sig,
                                      const FcsSensors& sensors, const FcsConfig& config) {
  FcsState d;

  d.x15 = -kStickLagPole_radps * x.x15 + sig.demands.pitch_rate_demand_degps;  // C10
  const double pitch_notch50_out = notch_output(kPitchNotch50, sig.pitch_error_degps, x.x16);
  d.x16 = notch_rate_derivative(kPitchNotch50, sig.pitch_error_degps, x.x16, x.x17);  // C11
  d.x17 = x.x16;                                                                      // C12
  d.x18 = notch_rate_derivative(kPitchNotch85, pitch_notch50_out, x.x18, x.x19);      // C13
  d.x19 = x.x18;                                                                      // C14
  d.x20 = damper_rate_derivative(config.pitch_gain * sig.pitch_notch_output_degps, x.x20,
                                 x.x21);                                 // C15
  d.x21 = x.x20;                                                         // C16
  d.x22 = -kSeriesTrimPole_radps * x.x22 + sig.pitch_damper_output_deg;  // C17
  d.x23 = x.x22;                                                         // C18
  d.x24 = -kActuatorBandwidth_radps * x.x24 + sig.elevator_demand_deg;   // C19
  d.x25 = -kPitchModelStage1Sum_radps * x.x25 - kPitchModelStage1Product_radps2 * x.x26 +
          sig.qfb_degps;  // C21
  d.x26 = x.x25;          // C22
  d.x27 = -kPitchModelStage2Sum_radps * x.x27 - kPitchModelStage2Product_radps2 * x.x28 -
          kPitchModelRateFeed_radps * x.x25 - kPitchModelStateFeed_radps2 * x.x26 +
          kPitchModelDirectFeed * sig.qfb_degps;  // C23
  d.x28 = x.x27;                                  // C24

  d.x29 = -kStickLagPole_radps * x.x29 + sig.demands.roll_rate_demand_degps;  // C25
  const double roll_notch45_out = notch_output(kRollNotch45, sig.roll_error_degps, x.x30);
  d.x30 = notch_rate_derivative(kRollNotch45, sig.roll_error_degps, x.x30, x.x31);  // C26
  d.x31 = x.x30;                                                                    // C27
  d.x32 = notch_rate_derivative(kRollNotch78, roll_notch45_out, x.x32, x.x33);      // C28
  d.x33 = x.x32;                                                                    // C29
  d.x34 = damper_rate_derivative(config.roll_gain * sig.roll_notch_output_degps, x.x34,
                                 x.x35);                               // C31
  d.x35 = x.x34;                                                       // C32
  d.x36 = -kActuatorBandwidth_radps * x.x36 + sig.aileron_demand_deg;  // C33
  d.x50 = -kActuatorBandwidth_radps * x.x50 + sig.spoiler_demand_deg;  // C34
  const double roll_rate_degps = kDegPerRad * sensors.p_radps;
  d.x37 = -kRollModelPole1_radps * x.x37 + roll_rate_degps;  // C35
  d.x38 =
      -kRollModelPole2_radps * x.x38 - kRollModelCoupling1_radps * x.x37 + roll_rate_degps;  // C36
  d.x39 = -kRollModelPole3_radps * x.x39 - kRollModelCoupling2_radps * x.x38 -
          kRollModelCoupling1_radps * x.x37 + roll_rate_degps;  // C37

  d.x40 = -kYawWashoutPole_radps * x.x40 + kDegPerRad * sensors.r_radps;  // C38
  d.x43 = notch_rate_derivative(kLateralAccelNotch60, sig.lateral_acceleration_g, x.x43,
                                x.x44);  // C40
  d.x44 = x.x43;                         // C41
  d.x45 = -kLateralAccelLagPole_radps * x.x45 +
          notch_output(kLateralAccelNotch60, sig.lateral_acceleration_g, x.x43);  // C42
  d.x47 = damper_rate_derivative(sig.yaw_rate_washout_deg + sig.lateral_acceleration_filtered_g,
                                 x.x47, x.x48);                       // C43
  d.x48 = x.x47;                                                      // C44
  d.x49 = -kActuatorBandwidth_radps * x.x49 + sig.rudder_demand_deg;  // C45

  d.x51 = (-x.x51 + sig.throttle_demand) / config.engine_time_constant_s;  // C46
  return d;
}

SurfaceDeflections surfaces(const FcsState& x) {
  SurfaceDeflections deflections;
  deflections.elevator_rad = deg_to_rad(kActuatorOutputScale_deg * x.x24);  // D1
  deflections.aileron_rad = deg_to_rad(kActuatorOutputScale_deg * x.x36);   // D2
  deflections.rudder_rad = deg_to_rad(kActuatorOutputScale_deg * x.x49);    // D3
  deflections.spoiler_rad = deg_to_rad(kActuatorOutputScale_deg * x.x50);   // D4
  return deflections;
}

FcsState fcs_trim_state(double elevator_rad, double lagged_throttle) {
  const double elevator_deg = rad_to_deg(elevator_rad);
  FcsState state;
  state.x24 = elevator_deg / kActuatorOutputScale_deg;
  state.x23 = elevator_deg / kSeriesTrimOutputScale_deg;  // C19: -20 x24 + 64.8 x23 = 0
  state.x51 = lagged_throttle;
  return state;
}

namespace {

// DC value of a notch stage's position state: x_pos = input / w^2 (x_rate = 0),
// and its output equals its input.
double notch_position_at_rest(const NotchStage& stage, double input) {
  return input / stage.omega_squared;
}

// G7 at rest (C35-C37): the chain of lags driven by the roll rate in deg/s.
struct RollModelAtRest {
  double x37, x38, x39;
};
RollModelAtRest roll_model_at_rest(double roll_rate_degps) {
  RollModelAtRest m{};
  m.x37 = roll_rate_degps / kRollModelPole1_radps;
  m.x38 = (roll_rate_degps - kRollModelCoupling1_radps * m.x37) / kRollModelPole2_radps;
  m.x39 =
      (roll_rate_degps - kRollModelCoupling2_radps * m.x38 - kRollModelCoupling1_radps * m.x37) /
      kRollModelPole3_radps;
  return m;
}

void pitch_channel_at_rest(const PilotDemands& d, const FcsSensors& s, const FcsConfig& config,
                           double elevator_deg, FcsSteadyState& out) {
  FcsState& x = out.state;
  const double qfb_degps = composite_pitch_rate_feedback_degps(s, config);  // C20, at rest
  x.x15 = d.pitch_rate_demand_degps / kStickLagPole_radps;                  // C10
  x.x26 = qfb_degps / kPitchModelStage1Product_radps2;                      // C21-C22
  x.x28 = (kPitchModelDirectFeed * qfb_degps - kPitchModelStateFeed_radps2 * x.x26) /
          kPitchModelStage2Product_radps2;  // C23-C24
  out.pitch_error_degps = -(kStickLagPole_radps * x.x15 + kPitchModelStage2Product_radps2 * x.x28);
  const double error = out.pitch_error_degps;
  x.x17 = notch_position_at_rest(kPitchNotch50, error);                // C11-C12
  x.x19 = notch_position_at_rest(kPitchNotch85, error);                // C13-C14
  x.x21 = config.pitch_gain * error / kDamperOmegaSquared_radps2;      // C15-C16
  x.x22 = kDamperOmegaSquared_radps2 * x.x21 / kSeriesTrimPole_radps;  // C17
  x.x24 = elevator_deg / kActuatorOutputScale_deg;
  // C19 at rest: the series trim carries what the stick and damper do not.
  x.x23 = (elevator_deg - d.elevator_demand_deg - kDamperOmegaSquared_radps2 * x.x21) /
          kSeriesTrimOutputScale_deg;
}

void roll_channel_at_rest(const PilotDemands& d, const FcsSensors& s, const FcsConfig& config,
                          FcsState& x) {
  x.x29 = d.roll_rate_demand_degps / kStickLagPole_radps;  // C25
  const RollModelAtRest model = roll_model_at_rest(kDegPerRad * s.p_radps);
  x.x37 = model.x37;
  x.x38 = model.x38;
  x.x39 = model.x39;
  const double error = -(kStickLagPole_radps * x.x29 + kRollModelOutputScale * x.x39);
  x.x31 = notch_position_at_rest(kRollNotch45, error);                                   // C26-C27
  x.x33 = notch_position_at_rest(kRollNotch78, error);                                   // C28-C29
  x.x35 = config.roll_gain * error / kDamperOmegaSquared_radps2;                         // C31-C32
  const double aileron_deg = d.aileron_demand_deg + kDamperOmegaSquared_radps2 * x.x35;  // C33
  x.x36 = aileron_deg / kActuatorOutputScale_deg;
  x.x50 = d.spoiler_demand_deg / kActuatorOutputScale_deg;  // C34
}

void yaw_channel_at_rest(const PilotDemands& d, const FcsSensors& s, const FcsConfig& config,
                         FcsState& x) {
  x.x40 = kDegPerRad * s.r_radps;  // C38: the washout passes no steady yaw rate
  const double lateral_g = lateral_acceleration_g(s, sensed_angle_trig(s), config);  // C39, at rest
  x.x44 = notch_position_at_rest(kLateralAccelNotch60, lateral_g);                   // C40-C41
  x.x45 = lateral_g / kLateralAccelLagPole_radps;                                    // C42
  x.x48 = lateral_g / kDamperOmegaSquared_radps2;                                    // C43-C44
  const double rudder_deg = d.rudder_demand_deg + kDamperOmegaSquared_radps2 * x.x48;  // C45
  x.x49 = rudder_deg / kActuatorOutputScale_deg;
}

}  // namespace

FcsSteadyState fcs_steady_state(const PilotDemands& demands, const FcsSensors& steady,
                                const FcsConfig& config, double elevator_rad,
                                double lagged_throttle) {
  FcsSteadyState out;
  pitch_channel_at_rest(demands, steady, config, rad_to_deg(elevator_rad), out);
  roll_channel_at_rest(demands, steady, config, out.state);
  yaw_channel_at_rest(demands, steady, config, out.state);
  out.state.x51 = lagged_throttle;  // C46
  out.surfaces = surfaces(out.state);
  return out;
}

}  // namespace f111
