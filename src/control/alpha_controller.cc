#include "f111/control/alpha_controller.h"

#include "f111/common/units.h"

namespace f111 {

AlphaController::AlphaController(const AlphaGains& gains)
    : gains_(gains),
      integrator_(integrator_limits_for_output(gains.integral_per_deg_s, kStickLonFullAft,
                                               kStickLonFullForward)) {}

double AlphaController::step(const AlphaControllerInput& input, double dt_s,
                             const StickLonBounds& bounds) {
  require_time_step(dt_s, "alpha controller");
  const double error_deg = rad_to_deg(input.alpha_ref_rad - input.alpha_rad);
  const double integral_deg_s = integrator_.update(error_deg, dt_s);
  const double demand = gains_.proportional_per_deg * error_deg +
                        gains_.integral_per_deg_s * integral_deg_s +
                        gains_.alpha_rate_per_degps * rad_to_deg(input.alpha_dot_radps);
  return limit_stick_lon(demand, bounds);
}

void AlphaController::reset(double initial_stick_lon) {
  integrator_.reset(
      gains_.integral_per_deg_s == 0.0 ? 0.0 : initial_stick_lon / gains_.integral_per_deg_s);
}

}  // namespace f111
