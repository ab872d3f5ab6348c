#include "f111/control/velocity_controller.h"

#include "f111/fcs/pilot_inputs.h"

namespace f111 {

VelocityController::VelocityController(const VelocityGains& gains, double initial_lever,
                                       double upper_limit)
    : gains_(gains),
      profile_(initial_lever, upper_limit),
      integrator_(integrator_limits_for_output(gains.integral_per_m, kThrottleLeverMin,
                                               profile_.upper_limit())) {
  reset(initial_lever);
}

double VelocityController::step(const VelocityControllerInput& input, double dt_s) {
  require_time_step(dt_s, "velocity controller");
  const double ref_rate_mps2 =
      reference_rate_.update(input.tas_ref_mps, input.tas_ref_rate_mps2, dt_s);
  const double error_mps = input.tas_ref_mps - input.tas_mps;
  const double unintegrated_demand =
      gains_.proportional_per_mps * error_mps +
      gains_.derivative_per_mps2 * (ref_rate_mps2 - input.tas_dot_mps2) + input.lever_feedforward;
  const double held_demand = unintegrated_demand + gains_.integral_per_m * integrator_.value();
  if (integration_would_deepen_saturation(held_demand, gains_.integral_per_m * error_mps,
                                          kThrottleLeverMin, profile_.upper_limit())) {
    demand_ = held_demand;
  } else {
    demand_ = unintegrated_demand + gains_.integral_per_m * integrator_.update(error_mps, dt_s);
  }
  return profile_.step(demand_, dt_s);
}

void VelocityController::reset(double lever) {
  profile_.reset(lever);
  reference_rate_.reset();
  integrator_.reset(gains_.integral_per_m == 0.0 ? 0.0 : lever / gains_.integral_per_m);
  demand_ = lever;
}

}  // namespace f111
