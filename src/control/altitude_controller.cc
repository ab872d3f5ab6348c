#include "f111/control/altitude_controller.h"

#include <cmath>

#include "f111/common/units.h"

namespace f111 {

double altitude_bank_compensation(double bank_ref_rad) {
  const double c = std::cos(bank_ref_rad);
  return c > 1.0 / kAltitudeBankCompensationMax ? 1.0 / c : kAltitudeBankCompensationMax;
}

AltitudeController::AltitudeController(const AltitudeGains& gains) : gains_(gains) {}

double AltitudeController::step(const AltitudeControllerInput& input, double dt_s,
                                const StickLonBounds& bounds) {
  require_time_step(dt_s, "altitude controller");
  const double climb_rate_ref_mps =
      reference_rate_.update(input.altitude_ref_m, input.climb_rate_ref_mps, dt_s);
  const double error_m = input.altitude_ref_m - input.altitude_m;
  const double error_rate_mps = climb_rate_ref_mps - input.climb_rate_mps;
  const double preliminary = gains_.proportional_per_m * error_m +
                             gains_.derivative_per_mps * error_rate_mps +
                             gains_.climb_angle_per_deg * rad_to_deg(input.climb_angle_rad);
  return limit_stick_lon(altitude_bank_compensation(input.bank_ref_rad) * preliminary, bounds);
}

void AltitudeController::reset() { reference_rate_.reset(); }

}  // namespace f111
