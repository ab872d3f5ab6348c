#include "f111/control/altitude_controller.h"

#include <algorithm>
#include <cmath>

#include "f111/common/units.h"
#include "f111/control/normal_accel_control.h"

namespace f111 {

double altitude_bank_compensation(double bank_ref_rad) {
  const double c = std::cos(bank_ref_rad);
  return c > 1.0 / kAltitudeBankCompensationMax ? 1.0 / c : kAltitudeBankCompensationMax;
}

double turn_stick_feedforward(double bank_ref_rad, double climb_angle_rad, double tas_mps) {
  const double load_factor_g = std::cos(climb_angle_rad) * altitude_bank_compensation(bank_ref_rad);
  // Eq. 20 about the same bank: zero when φ_ref = 0, whatever γ.
  return steady_state_stick_lon(load_factor_g, climb_angle_rad, bank_ref_rad, tas_mps);
}

double reference_climb_angle_rad(double climb_rate_ref_mps, double tas_mps) {
  if (!(tas_mps > 0.0)) return 0.0;
  return std::asin(std::clamp(climb_rate_ref_mps / tas_mps, -1.0, 1.0));
}

AltitudeController::AltitudeController(const AltitudeGains& gains) : gains_(gains) {}

double AltitudeController::step(const AltitudeControllerInput& input, double dt_s,
                                const StickLonBounds& bounds) {
  require_time_step(dt_s, "altitude controller");
  const double climb_rate_ref_mps =
      reference_rate_.update(input.altitude_ref_m, input.climb_rate_ref_mps, dt_s);
  const double error_m = input.altitude_ref_m - input.altitude_m;
  const double error_rate_mps = climb_rate_ref_mps - input.climb_rate_mps;
  const double climb_angle_term_rad =
      gains_.climb_angle_reference
          ? input.climb_angle_rad - reference_climb_angle_rad(climb_rate_ref_mps, input.tas_mps)
          : input.climb_angle_rad;
  const double preliminary = gains_.proportional_per_m * error_m +
                             gains_.derivative_per_mps * error_rate_mps +
                             gains_.climb_angle_per_deg * rad_to_deg(climb_angle_term_rad);
  double stick = altitude_bank_compensation(input.bank_ref_rad) * preliminary;
  if (gains_.climb_feedforward) {
    stick += climb_stick_feedforward(climb_rate_ref_mps, input, dt_s);
  }
  if (gains_.turn_stick_feedforward) {
    stick += turn_stick_feedforward(led_bank_ref_rad(input.bank_ref_rad, dt_s),
                                    input.climb_angle_rad, input.tas_mps);
  }
  return limit_stick_lon(stick, bounds);
}

double AltitudeController::climb_stick_feedforward(double climb_rate_ref_mps,
                                                   const AltitudeControllerInput& input,
                                                   double dt_s) {
  const double accel_mps2 = previous_climb_rate_ref_mps_
                                ? (climb_rate_ref_mps - *previous_climb_rate_ref_mps_) / dt_s
                                : 0.0;
  previous_climb_rate_ref_mps_ = climb_rate_ref_mps;
  // Eq. 20 is linear in a_n: the stick for cos γ cos φ + Δn less the
  // stick for cos γ cos φ (which is zero) is the increment for Δn.
  const double level_g = std::cos(input.climb_angle_rad) * std::cos(input.bank_ref_rad);
  return steady_state_stick_lon(level_g + accel_mps2 / kGravity_mps2, input.climb_angle_rad,
                                input.bank_ref_rad, input.tas_mps);
}

double AltitudeController::led_bank_ref_rad(double bank_ref_rad, double dt_s) {
  const double rate_radps =
      previous_bank_ref_rad_ ? (bank_ref_rad - *previous_bank_ref_rad_) / dt_s : 0.0;
  previous_bank_ref_rad_ = bank_ref_rad;
  return bank_ref_rad + gains_.turn_feedforward_lead_s * rate_radps;
}

void AltitudeController::reset() {
  reference_rate_.reset();
  previous_bank_ref_rad_.reset();
  previous_climb_rate_ref_mps_.reset();
}

}  // namespace f111
