#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "f111/fcs/fcs_config.h"
#include "f111/fcs/fcs_types.h"
#include "f111/fcs/gearing.h"

// State equations of the flight control system and engine (Appendix C,
// eqs C10-C46), the surface deflections they produce (D1-D4) and the FCS
// equilibrium used by the trim (report §2.4).
//
// Inside the FCS the report's scaling is kept: rates in deg/s, surface
// demands in deg, accelerations in g. Sensors arrive in SI units and radians
// and are converted where the report multiplies by rd; surfaces leave in
// radians. docs/fcs.md derives every equation from its transfer function.

namespace f111 {

// Every actuator is 1/(s/20 + 1) (eq. 6) realised as x' = -20 x + demand
// with the deflection 20 x in degrees (C19, C33, C34, C45, D1-D4).
inline constexpr double kActuatorBandwidth_radps = 20.0;
inline constexpr double kActuatorOutputScale_deg = 20.0;

// Output scale of the series trim actuator, 64.8 x23 deg (C19): the gain
// 3.6 of G5 (eq. 5) times its pole 18 rad/s.
inline constexpr double kSeriesTrimOutputScale_deg = 64.8;

// The intermediate signals of the three loops at one instant: the inputs to
// and outputs of each element of Figures 3 and 4, in report units.
struct FcsSignals {
  PilotDemands demands;  // u5..u10 after clamping and the spoiler sweep gate

  // Pitch command augmentation (Figure 3).
  double qfb_degps = 0.0;                  // composite pitch-rate feedback (C20)
  double pitch_demand_lagged_degps = 0.0;  // 2 x15, stick lag G2 output
  double pitch_model_output_degps = 0.0;   // 4500 x28, inverse model G1 output
  double pitch_error_degps = 0.0;          // e = -(2 x15 + 4500 x28), notch input
  double pitch_notch_output_degps = 0.0;   // structural notch G3 output
  double pitch_damper_output_deg = 0.0;    // 2704 x21, G4 output (input Gp * notch)
  double series_trim_output_deg = 0.0;     // 64.8 x23, G5 output
  double elevator_demand_deg = 0.0;        // u6 + damper + series trim, actuator input

  // Roll command augmentation (Figure 4, upper part).
  double roll_demand_lagged_degps = 0.0;  // 2 x29, lag G8 output
  double roll_rate_feedback_degps = 0.0;  // 386.8 x39, inverse model G7 output
  double roll_error_degps = 0.0;          // -(2 x29 + 386.8 x39), notch input
  double roll_notch_output_degps = 0.0;   // structural notch G9 output
  double roll_damper_output_deg = 0.0;    // 2704 x35, G10 output (input Gr * notch)
  double aileron_demand_deg = 0.0;        // u8 + damper, actuator input
  double spoiler_demand_deg = 0.0;        // u9, actuator input

  // Yaw damper (Figure 4, lower part).
  double lateral_acceleration_g = 0.0;           // a_yfb at the accelerometer (C39)
  double lateral_acceleration_filtered_g = 0.0;  // 20 x45, G12 output
  double yaw_rate_washout_deg = 0.0;             // 1.59 (rd r - x40), G11 output
  double yaw_damper_output_deg = 0.0;            // 2704 x48, G13 output
  double rudder_demand_deg = 0.0;                // u10 + damper, actuator input

  // Engine.
  double throttle_demand = 1.0;  // u1 after clamping, engine lag input (C46)
};

// The signals for a state, the pilot inputs (clamped first), the sensed
// aircraft motion and the configuration with its scheduled gains.
FcsSignals fcs_signals(const FcsState& state, const PilotInputs& inputs, const FcsSensors& sensors,
                       const FcsConfig& config);

// The sines and cosines of the sensed angles that the lateral acceleration
// (C39) reads.
struct SensedAngleTrig {
  double sin_alpha = 0.0;
  double cos_alpha = 1.0;
  double sin_phi = 0.0;
  double cos_theta = 1.0;
};

// std::sin and std::cos of sensors.alpha_rad, phi_rad and theta_rad.
SensedAngleTrig sensed_angle_trig(const FcsSensors& sensors);

// fcs_signals with the trigonometry given, for a caller that has it already
// (the airframe evaluation of the same instant computes the same sines and
// cosines). Equal to fcs_signals(state, inputs, sensors, config) when
// trig == sensed_angle_trig(sensors).
FcsSignals fcs_signals(const FcsState& state, const PilotInputs& inputs, const FcsSensors& sensors,
                       const SensedAngleTrig& trig, const FcsConfig& config);

// The time derivative of every FCS and engine state (C10-C46), returned in
// an FcsState whose field xN holds dxN/dt.
FcsState fcs_derivatives(const FcsState& state, const PilotInputs& inputs,
                         const FcsSensors& sensors, const FcsConfig& config);

// The same from signals already computed by fcs_signals for this state,
// inputs, sensors and config (saves evaluating them twice when a caller
// wants both).
FcsState fcs_derivatives_from_signals(const FcsState& state, const FcsSignals& signals,
                                      const FcsSensors& sensors, const FcsConfig& config);

// Surface deflections from the actuator states (D1-D4), radians.
SurfaceDeflections surfaces(const FcsState& state);

// The FCS equilibrium at 1 g with the stick neutral and no body rates
// (stage two of the trim, §2.4): the elevator actuator holds the trimmed
// elevator (x24), the series trim supplies its whole demand so that the
// right-hand side of C19 is zero (x23), the engine lag sits at the trimmed
// lever position (x51), and every other state is zero.
FcsState fcs_trim_state(double elevator_rad, double lagged_throttle);

// The FCS at rest in any steady flight (stage two of a general trim): every
// filter at its DC value for the held pilot demands and the sensed steady
// motion (`steady` with its derivative fields zero), the elevator actuator at
// `elevator_rad` carried by the series trim (C19), the engine lag at
// `lagged_throttle`. The pitch loop rests only when the stick's rate demand
// cancels the composite feedback (C20); pitch_error_degps is what is left
// (the trim drives it to zero).
struct FcsSteadyState {
  FcsState state;
  double pitch_error_degps = 0.0;  // -(u5 + qfb), zero at equilibrium
  SurfaceDeflections surfaces;     // D1-D4 of `state`
};
FcsSteadyState fcs_steady_state(const PilotDemands& demands, const FcsSensors& steady,
                                const FcsConfig& config, double elevator_rad,
                                double lagged_throttle);

// The FCS states in the report's order, for packing into vectors, printing
// and numerical linearisation.
struct FcsStateField {
  std::string_view name;  // "x15" ...
  double FcsState::*member;
};
inline constexpr std::size_t kFcsStateCount = 34;
inline constexpr std::array<FcsStateField, kFcsStateCount> kFcsStateFields = {{
    {"x15", &FcsState::x15}, {"x16", &FcsState::x16}, {"x17", &FcsState::x17},
    {"x18", &FcsState::x18}, {"x19", &FcsState::x19}, {"x20", &FcsState::x20},
    {"x21", &FcsState::x21}, {"x22", &FcsState::x22}, {"x23", &FcsState::x23},
    {"x24", &FcsState::x24}, {"x25", &FcsState::x25}, {"x26", &FcsState::x26},
    {"x27", &FcsState::x27}, {"x28", &FcsState::x28}, {"x29", &FcsState::x29},
    {"x30", &FcsState::x30}, {"x31", &FcsState::x31}, {"x32", &FcsState::x32},
    {"x33", &FcsState::x33}, {"x34", &FcsState::x34}, {"x35", &FcsState::x35},
    {"x36", &FcsState::x36}, {"x37", &FcsState::x37}, {"x38", &FcsState::x38},
    {"x39", &FcsState::x39}, {"x40", &FcsState::x40}, {"x43", &FcsState::x43},
    {"x44", &FcsState::x44}, {"x45", &FcsState::x45}, {"x47", &FcsState::x47},
    {"x48", &FcsState::x48}, {"x49", &FcsState::x49}, {"x50", &FcsState::x50},
    {"x51", &FcsState::x51},
}};

}  // namespace f111
