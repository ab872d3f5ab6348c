#include "f111/control/bank_controller.h"

#include <cmath>

#include "f111/common/units.h"

namespace f111 {

BankController::BankController(const BankGains& gains)
    : gains_(gains),
      integrator_(integrator_limits_for_output(gains.integral_per_deg_s, -kStickLatLimit,
                                               kStickLatLimit)) {}

double BankController::step(const BankControllerInput& input, double dt_s) {
  require_time_step(dt_s, "bank controller");
  const double ref_rate_radps =
      reference_rate_.update(input.bank_ref_rad, input.bank_ref_rate_radps, dt_s);
  const double error_deg = rad_to_deg(input.bank_ref_rad - input.bank_rad);
  const double error_rate_degps = rad_to_deg(ref_rate_radps - input.bank_rate_radps);
  const double proportional_and_derivative =
      gains_.proportional_per_deg * error_deg + gains_.derivative_per_degps * error_rate_degps;
  const double held_demand =
      proportional_and_derivative + gains_.integral_per_deg_s * integrator_.value();
  if (integration_would_deepen_saturation(held_demand, gains_.integral_per_deg_s * error_deg,
                                          -kStickLatLimit, kStickLatLimit) ||
      outside_integration_band(error_deg)) {
    return limit_stick_lat(held_demand);
  }
  const double integral_deg_s = integrator_.update(error_deg, dt_s);
  return limit_stick_lat(proportional_and_derivative + gains_.integral_per_deg_s * integral_deg_s);
}

bool BankController::outside_integration_band(double error_deg) const {
  return gains_.integrate_near_reference_only && std::abs(error_deg) > kBankIntegrationBand_deg;
}

void BankController::reset(double initial_stick_lat) {
  reference_rate_.reset();
  integrator_.reset(
      gains_.integral_per_deg_s == 0.0 ? 0.0 : initial_stick_lat / gains_.integral_per_deg_s);
}

}  // namespace f111
