#include "f111/control/second_order_filter.h"

#include <cmath>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

constexpr const char* kSource = "second-order filter";

void validate(double natural_frequency_radps, double damping) {
  if (!(natural_frequency_radps > 0.0) || !std::isfinite(natural_frequency_radps)) {
    throw InputError({kSource, "natural_frequency_radps", std::to_string(natural_frequency_radps),
                      "a finite frequency > 0 rad/s", ""});
  }
  if (!(damping > 0.0 && damping < 1.0)) {
    throw InputError({kSource, "damping", std::to_string(damping),
                      "0 < damping < 1 (an underdamped filter)", ""});
  }
}

// Φ = exp(A T) for A = [0 1; -ωn² -2ζωn], the state being (y, ẏ), in
// closed form for the underdamped poles -σ ± jωd.
std::array<double, 4> transition_matrix(double wn, double zeta, double dt_s) {
  const double sigma = zeta * wn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double decay = std::exp(-sigma * dt_s);
  const double c = std::cos(wd * dt_s);
  const double s = std::sin(wd * dt_s);
  return {decay * (c + sigma / wd * s), decay * s / wd,  //
          -decay * wn * wn * s / wd, decay * (c - sigma / wd * s)};
}

// Γ = ∫ exp(Aτ) dτ B. The filter has unit DC gain, so its steady state for
// a held unit input is (1, 0) and Γ = (I - Φ)(1, 0)ᵀ.
std::array<double, 2> input_matrix(const std::array<double, 4>& phi) {
  return {1.0 - phi[0], -phi[2]};
}

}  // namespace

SecondOrderDifferenceCoefficients zoh_second_order_coefficients(double natural_frequency_radps,
                                                                double damping, double dt_s) {
  validate(natural_frequency_radps, damping);
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError({kSource, "dt_s", std::to_string(dt_s), "a finite step > 0 s", ""});
  }
  const std::array<double, 4> phi = transition_matrix(natural_frequency_radps, damping, dt_s);
  const std::array<double, 2> gamma = input_matrix(phi);
  // y(z)/u(z) = C adj(zI - Φ) Γ / det(zI - Φ) with C = (1, 0).
  return {phi[0] + phi[3], phi[0] * phi[3] - phi[1] * phi[2], gamma[0],
          phi[1] * gamma[1] - phi[3] * gamma[0]};
}

SecondOrderLowPass::SecondOrderLowPass(double natural_frequency_radps, double damping)
    : natural_frequency_radps_(natural_frequency_radps), damping_(damping) {
  validate(natural_frequency_radps, damping);
}

void SecondOrderLowPass::update_transition(double dt_s) {
  phi_ = transition_matrix(natural_frequency_radps_, damping_, dt_s);
  gamma_ = input_matrix(phi_);
  transition_dt_s_ = dt_s;
}

double SecondOrderLowPass::step(double input, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError({kSource, "dt_s", std::to_string(dt_s), "a finite step > 0 s", ""});
  }
  if (dt_s != transition_dt_s_) {
    update_transition(dt_s);
  }
  const double output = state_[0];
  const std::array<double, 2> x = state_;
  state_[0] = phi_[0] * x[0] + phi_[1] * x[1] + gamma_[0] * input;
  state_[1] = phi_[2] * x[0] + phi_[3] * x[1] + gamma_[1] * input;
  return output;
}

void SecondOrderLowPass::reset(double output) { state_ = {output, 0.0}; }

}  // namespace f111
