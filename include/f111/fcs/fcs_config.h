#pragma once

// Fixed and scheduled parameters of the flight control system.

namespace f111 {

// Accelerometer pack offset from the cg (Table 1): x forward, z down (body
// axes). Used by the composite pitch-rate feedback (C20) and the lateral
// acceleration feedback (C39).
inline constexpr double kAccelerometerX_m = 4.56;
inline constexpr double kAccelerometerZ_m = 0.0;

// Engine spool-up time constant tau_e (Table 1, eq. 16).
inline constexpr double kEngineTimeConstant_s = 2.0;

// Spoilers operate only with the wings forward of 45 deg leading-edge sweep
// (§2.1, §2.2.3): at 45 deg and beyond the spoiler demand is zero.
inline constexpr double kSpoilerSweepLimit_deg = 45.0;

// The largest-magnitude gains of Tables 3 and 4 (low dynamic pressure). They
// are only defaults: a flying model fills the gains from the schedule every
// evaluation (schedule_gains in gain_schedule.h).
inline constexpr double kPitchGainLowDynamicPressure = -1.25;
inline constexpr double kRollGainLowDynamicPressure = -0.5;

struct FcsConfig {
  double sweep_deg = 16.0;  // wing leading-edge sweep, fixed for a run
  double accelerometer_x_m = kAccelerometerX_m;
  double accelerometer_z_m = kAccelerometerZ_m;
  double engine_time_constant_s = kEngineTimeConstant_s;
  // Scheduled gains Gp (Table 3) and Gr (Table 4) for the instantaneous Mach
  // number and altitude; deg of surface per deg/s of rate error. Negative.
  double pitch_gain = kPitchGainLowDynamicPressure;
  double roll_gain = kRollGainLowDynamicPressure;
};

// True when the wings are swept forward of 45 deg and the spoilers work.
constexpr bool spoilers_active(const FcsConfig& config) {
  return config.sweep_deg < kSpoilerSweepLimit_deg;
}

}  // namespace f111
