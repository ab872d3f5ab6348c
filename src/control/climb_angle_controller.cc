#include "f111/control/climb_angle_controller.h"

#include "f111/common/units.h"

namespace f111 {

ClimbAngleController::ClimbAngleController(const ClimbAngleGains& gains)
    : gains_(gains),
      integrator_(integrator_limits_for_output(gains.integral_per_deg_s, kStickLonFullAft,
                                               kStickLonFullForward)),
      filter_(kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping) {}

double ClimbAngleController::step(const ClimbAngleControllerInput& input, double dt_s,
                                  const StickLonBounds& bounds) {
  require_time_step(dt_s, "climb angle controller");
  const double error_deg = rad_to_deg(input.climb_angle_ref_rad - input.climb_angle_rad);
  const double integral_deg_s = integrator_.update(error_deg, dt_s);
  unfiltered_demand_ = gains_.proportional_per_deg * error_deg +
                       gains_.integral_per_deg_s * integral_deg_s +
                       gains_.climb_rate_per_degps * rad_to_deg(input.climb_angle_rate_radps);
  // eq. 18: the output depends on the two previous demands only.
  return limit_stick_lon(filter_.step(unfiltered_demand_, dt_s), bounds);
}

void ClimbAngleController::reset(double initial_stick_lon) {
  integrator_.reset(
      gains_.integral_per_deg_s == 0.0 ? 0.0 : initial_stick_lon / gains_.integral_per_deg_s);
  filter_.reset(initial_stick_lon);
  unfiltered_demand_ = initial_stick_lon;
}

}  // namespace f111
