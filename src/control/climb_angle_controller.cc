#include "f111/control/climb_angle_controller.h"

#include <algorithm>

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
  // eq. 18: this step's stick depends on the two previous demands only, so
  // it is known before the demand is formed.
  const StickLonBounds band = effective_stick_lon_bounds(bounds);
  const double stick = std::clamp(filter_.output(), band.lower, band.upper);
  // The report's integrator limits keep the integral within the physical
  // travel only; against the narrower eq. 25 band (§4.8) they let the
  // small Kγi integrate for seconds on the bound. Conditional integration
  // stops that (docs/controllers.md).
  if (!integration_would_deepen_saturation(filter_.output(), gains_.integral_per_deg_s * error_deg,
                                           band.lower, band.upper)) {
    integrator_.update(error_deg, dt_s);
  }
  unfiltered_demand_ = gains_.proportional_per_deg * error_deg +
                       gains_.integral_per_deg_s * integrator_.value() +
                       gains_.climb_rate_per_degps * rad_to_deg(input.climb_angle_rate_radps);
  filter_.step(unfiltered_demand_, dt_s);
  return stick;
}

void ClimbAngleController::reset(double initial_stick_lon) {
  integrator_.reset(
      gains_.integral_per_deg_s == 0.0 ? 0.0 : initial_stick_lon / gains_.integral_per_deg_s);
  filter_.reset(initial_stick_lon);
  unfiltered_demand_ = initial_stick_lon;
}

}  // namespace f111
