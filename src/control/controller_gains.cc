#include "f111/control/controller_gains.h"

#include <cmath>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

constexpr const char* kSource = "controller gain schedule";

// The wing sweep range of the aircraft (§2.2; Appendix E's trim prompt).
constexpr double kMinSweep_deg = 16.0;
constexpr double kMaxSweep_deg = 72.5;

// Table 6, climb angle controller. Kγp = -0.113 M.
constexpr double kClimbProportionalPerMach = -0.113;
// Branch criterion Λ < 35° and M > 0.49 + 0.01 Λ.
constexpr double kClimbBranchMaxSweep_deg = 35.0;
constexpr double kClimbBranchMachOffset = 0.49;
constexpr double kClimbBranchMachPerSweep_deg = 0.01;
// Kγi = -5.65 M² / (87.0 - 0.75 Λ + M² h)  (high-speed branch)
//     = -5.65 M² / (58.8 + M² h)           (otherwise), h in kft.
constexpr double kClimbIntegralNumerator = -5.65;
constexpr double kClimbIntegralHighSpeedBase = 87.0;
constexpr double kClimbIntegralHighSpeedPerSweep_deg = -0.75;
constexpr double kClimbIntegralLowSpeedBase = 58.8;
// Kγd = 0.0493 - 0.00042 Λ + 0.000565 M² h  (high-speed branch)
//     = 0.0331 + 0.000565 M² h              (otherwise).
constexpr double kClimbRateHighSpeedBase = 0.0493;
constexpr double kClimbRateHighSpeedPerSweep_deg = -0.00042;
constexpr double kClimbRateLowSpeedBase = 0.0331;
constexpr double kClimbRatePerMachSquaredKft = 0.000565;

constexpr double kFeetPerKft = 1000.0;

std::string text(double value) { return std::to_string(value); }

void validate(const GainScheduleCondition& c) {
  if (!(c.sweep_deg >= kMinSweep_deg && c.sweep_deg <= kMaxSweep_deg)) {
    throw InputError({kSource, "sweep_deg", text(c.sweep_deg), "16 to 72.5 deg", ""});
  }
  if (!(c.mach > 0.0) || !std::isfinite(c.mach)) {
    throw InputError({kSource, "mach", text(c.mach), "a finite Mach number > 0", ""});
  }
  if (!std::isfinite(c.altitude_ft)) {
    throw InputError({kSource, "altitude_ft", text(c.altitude_ft), "a finite altitude", ""});
  }
  if (!(c.dynamic_pressure_Pa > 0.0) || !std::isfinite(c.dynamic_pressure_Pa)) {
    throw InputError({kSource, "dynamic_pressure_Pa", text(c.dynamic_pressure_Pa),
                      "a finite dynamic pressure > 0 Pa", ""});
  }
}

// Both scheduled altitude gains scale by q̄/q̂ below the threshold and are
// held above it (Table 6).
double altitude_gain_scale(const GainScheduleCondition& c) {
  const double threshold_Pa = altitude_gain_threshold_Pa(c.sweep_deg);
  return c.dynamic_pressure_Pa > threshold_Pa ? 1.0 : c.dynamic_pressure_Pa / threshold_Pa;
}

AltitudeGains scheduled_altitude_gains(const GainScheduleCondition& c) {
  const double scale = altitude_gain_scale(c);
  return {kTable6AltitudeProportional_per_m * scale, kTable6AltitudeDerivative_per_mps,
          kTable6AltitudeClimbAngle_per_deg * scale};
}

ClimbAngleGains scheduled_climb_angle_gains(const GainScheduleCondition& c) {
  const double mach_squared_kft = c.mach * c.mach * c.altitude_ft / kFeetPerKft;
  const bool high_speed = climb_angle_high_speed_branch(c.sweep_deg, c.mach);
  const double integral_denominator =
      high_speed ? kClimbIntegralHighSpeedBase + kClimbIntegralHighSpeedPerSweep_deg * c.sweep_deg
                 : kClimbIntegralLowSpeedBase;
  const double rate_base =
      high_speed ? kClimbRateHighSpeedBase + kClimbRateHighSpeedPerSweep_deg * c.sweep_deg
                 : kClimbRateLowSpeedBase;
  return {kClimbProportionalPerMach * c.mach,
          kClimbIntegralNumerator * c.mach * c.mach / (integral_denominator + mach_squared_kft),
          rate_base + kClimbRatePerMachSquaredKft * mach_squared_kft};
}

BankGains scheduled_bank_gains(const GainScheduleCondition& c) {
  return {kTable6BankProportional_per_deg, kTable6BankIntegralMach_per_deg_s / c.mach,
          kTable6BankDerivative_per_degps};
}

void put(double& gain, const std::optional<double>& override_value, const char* field) {
  if (!override_value) {
    return;
  }
  if (!std::isfinite(*override_value)) {
    throw InputError(
        {"controller gain overrides", field, text(*override_value), "a finite gain", ""});
  }
  gain = *override_value;
}

}  // namespace

double altitude_gain_threshold_Pa(double sweep_deg) {
  return kAltitudeGainThreshold_Pa_per_deg * sweep_deg;
}

bool climb_angle_high_speed_branch(double sweep_deg, double mach) {
  return sweep_deg < kClimbBranchMaxSweep_deg &&
         mach > kClimbBranchMachOffset + kClimbBranchMachPerSweep_deg * sweep_deg;
}

ControllerGains schedule_controller_gains(const GainScheduleCondition& condition) {
  validate(condition);
  ControllerGains gains;
  gains.alpha = kTable6AlphaGains;
  gains.altitude = scheduled_altitude_gains(condition);
  gains.climb_angle = scheduled_climb_angle_gains(condition);
  gains.bank = scheduled_bank_gains(condition);
  gains.velocity = kTable6VelocityGains;
  return gains;
}

ControllerGains schedule_controller_gains(double sweep_deg, double mach, double altitude_ft,
                                          double dynamic_pressure_Pa) {
  return schedule_controller_gains(
      GainScheduleCondition{sweep_deg, mach, altitude_ft, dynamic_pressure_Pa});
}

ControllerGains apply_gain_overrides(const ControllerGains& scheduled,
                                     const ControllerGainOverrides& o) {
  ControllerGains g = scheduled;
  put(g.alpha.proportional_per_deg, o.alpha.proportional_per_deg, "alpha.proportional_per_deg");
  put(g.alpha.integral_per_deg_s, o.alpha.integral_per_deg_s, "alpha.integral_per_deg_s");
  put(g.alpha.alpha_rate_per_degps, o.alpha.alpha_rate_per_degps, "alpha.alpha_rate_per_degps");
  put(g.altitude.proportional_per_m, o.altitude.proportional_per_m, "altitude.proportional_per_m");
  put(g.altitude.derivative_per_mps, o.altitude.derivative_per_mps, "altitude.derivative_per_mps");
  put(g.altitude.climb_angle_per_deg, o.altitude.climb_angle_per_deg,
      "altitude.climb_angle_per_deg");
  g.altitude.turn_stick_feedforward =
      g.altitude.turn_stick_feedforward || o.altitude.turn_stick_feedforward;
  put(g.climb_angle.proportional_per_deg, o.climb_angle.proportional_per_deg,
      "climb_angle.proportional_per_deg");
  put(g.climb_angle.integral_per_deg_s, o.climb_angle.integral_per_deg_s,
      "climb_angle.integral_per_deg_s");
  put(g.climb_angle.climb_rate_per_degps, o.climb_angle.climb_rate_per_degps,
      "climb_angle.climb_rate_per_degps");
  put(g.bank.proportional_per_deg, o.bank.proportional_per_deg, "bank.proportional_per_deg");
  put(g.bank.integral_per_deg_s, o.bank.integral_per_deg_s, "bank.integral_per_deg_s");
  put(g.bank.derivative_per_degps, o.bank.derivative_per_degps, "bank.derivative_per_degps");
  g.bank.integrate_near_reference_only =
      g.bank.integrate_near_reference_only || o.bank.integrate_near_reference_only;
  put(g.velocity.proportional_per_mps, o.velocity.proportional_per_mps,
      "velocity.proportional_per_mps");
  put(g.velocity.integral_per_m, o.velocity.integral_per_m, "velocity.integral_per_m");
  put(g.velocity.derivative_per_mps2, o.velocity.derivative_per_mps2,
      "velocity.derivative_per_mps2");
  return g;
}

}  // namespace f111
