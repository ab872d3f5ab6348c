#include "f111/manoeuvre/reference_filters.h"

#include <cmath>
#include <string>

#include "f111/common/error.h"

namespace f111 {
namespace {

constexpr const char* kSource = "manoeuvre reference filter";

void require_positive(double value, const char* field, const char* allowed) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError({kSource, field, std::to_string(value), allowed, ""});
  }
}

void require_frequency(double frequency_radps) {
  require_positive(frequency_radps, "natural_frequency_radps", "a finite frequency > 0 rad/s");
}

void require_step(double dt_s) { require_positive(dt_s, "dt_s", "a finite step > 0 s"); }

// Φ = exp(A T) for A = [0 1; -ωn² -2ωn] (state y, ẏ): the double pole -ωn.
std::array<double, 4> critically_damped_transition(double wn, double dt_s) {
  const double p = std::exp(-wn * dt_s);
  return {p * (1.0 + wn * dt_s), p * dt_s, -p * wn * wn * dt_s, p * (1.0 - wn * dt_s)};
}

// b = (1 - p)²/2: unit DC gain with the zero at z = -1.
double matched_zero_gain(double wn, double dt_s) {
  const double one_minus_p = -std::expm1(-wn * dt_s);
  return 0.5 * one_minus_p * one_minus_p;
}

}  // namespace

FirstOrderCoefficients first_order_lag_coefficients(double corner_radps, double dt_s) {
  require_frequency(corner_radps);
  require_step(dt_s);
  const double a = std::exp(-corner_radps * dt_s);
  return {a, -std::expm1(-corner_radps * dt_s)};
}

SecondOrderDifferenceCoefficients critically_damped_coefficients(double natural_frequency_radps,
                                                                 double dt_s) {
  require_frequency(natural_frequency_radps);
  require_step(dt_s);
  const double p = std::exp(-natural_frequency_radps * dt_s);
  const double b = matched_zero_gain(natural_frequency_radps, dt_s);
  return {2.0 * p, p * p, b, b};
}

FirstOrderLag::FirstOrderLag(double corner_radps) : corner_radps_(corner_radps) {
  require_frequency(corner_radps);
}

double FirstOrderLag::step(double input, double dt_s) {
  const FirstOrderCoefficients c = first_order_lag_coefficients(corner_radps_, dt_s);
  input_ = input;
  output_ = c.a * output_ + c.b * input;  // eqs. 23, 27
  return output_;
}

void FirstOrderLag::reset(double output) {
  output_ = output;
  input_ = output;
}

CriticallyDampedFilter::CriticallyDampedFilter(double natural_frequency_radps)
    : natural_frequency_radps_(natural_frequency_radps) {
  require_frequency(natural_frequency_radps);
}

void CriticallyDampedFilter::set_natural_frequency(double natural_frequency_radps) {
  require_frequency(natural_frequency_radps);
  natural_frequency_radps_ = natural_frequency_radps;
  matrices_dt_s_ = 0.0;
}

void CriticallyDampedFilter::update_matrices(double dt_s) {
  phi_ = critically_damped_transition(natural_frequency_radps_, dt_s);
  const double b = matched_zero_gain(natural_frequency_radps_, dt_s);
  // C adj(zI - Φ) Γ = Γ0 z + (Φ01 Γ1 - Φ11 Γ0) must be b (z + 1).
  gamma_ = {b, b * (1.0 + phi_[3]) / phi_[1]};
  // At rest x = Φ x + Γ y with x0 = y: x1 = (1 - Φ00 - b) y / Φ01.
  rest_bias_ = (1.0 - phi_[0] - b) / phi_[1];
  matrices_dt_s_ = dt_s;
}

ReferenceSample CriticallyDampedFilter::step(double input, double dt_s) {
  require_step(dt_s);
  if (dt_s != matrices_dt_s_) update_matrices(dt_s);
  const ReferenceSample current{output_, rate_};
  const double x0 = output_;
  const double x1 = rate_ + rest_bias_ * output_;
  output_ = phi_[0] * x0 + phi_[1] * x1 + gamma_[0] * input;
  const double next_x1 = phi_[2] * x0 + phi_[3] * x1 + gamma_[1] * input;
  rate_ = next_x1 - rest_bias_ * output_;
  return current;
}

void CriticallyDampedFilter::reset(double output) {
  output_ = output;
  rate_ = 0.0;
}

double critically_damped_step_response(double natural_frequency_radps, double time_s) {
  if (time_s <= 0.0) return 0.0;
  const double x = natural_frequency_radps * time_s;
  return 1.0 - (1.0 + x) * std::exp(-x);
}

double critically_damped_step_rate(double natural_frequency_radps, double time_s) {
  if (time_s <= 0.0) return 0.0;
  const double wn = natural_frequency_radps;
  return wn * wn * time_s * std::exp(-wn * time_s);
}

double critically_damped_step_acceleration(double natural_frequency_radps, double time_s) {
  if (time_s < 0.0) return 0.0;
  const double wn = natural_frequency_radps;
  return wn * wn * (1.0 - wn * time_s) * std::exp(-wn * time_s);
}

}  // namespace f111
