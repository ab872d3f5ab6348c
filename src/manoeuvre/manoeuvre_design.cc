#include "f111/manoeuvre/manoeuvre_design.h"

#include <cmath>
#include <numbers>
#include <string>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

constexpr const char* kSource = "manoeuvre design";

// Eq. 32's quadrature: ωn t from 0 to this bound, where the remaining
// integrand φ_ss (1 + x) e^(-x) is below 1e-15 of φ_ss.
constexpr double kRollOutIntegrationBound = 40.0;
constexpr int kRollOutIntervals = 4000;  // even, for Simpson's rule

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) throw InputError({kSource, field, std::to_string(value), allowed, ""});
}

bool finite_positive(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

double level_turn_bank_rad(double normal_accel_g) {
  require(std::isfinite(normal_accel_g) && normal_accel_g >= 1.0, "normal_accel_g", normal_accel_g,
          ">= 1 g");
  return std::acos(1.0 / normal_accel_g);  // eq. 28
}

double level_turn_normal_accel_g(double bank_rad) { return 1.0 / std::cos(bank_rad); }

double coordinated_turn_rate_radps(double bank_rad, double tas_mps) {
  require(finite_positive(tas_mps), "tas_mps", tas_mps, "> 0 m/s");
  return kGravity_mps2 / tas_mps * std::tan(bank_rad);
}

double roll_out_heading_change_rad(double bank_ss_rad, double tas_mps,
                                   double natural_frequency_radps) {
  require(finite_positive(tas_mps), "tas_mps", tas_mps, "> 0 m/s");
  require(finite_positive(natural_frequency_radps), "natural_frequency_radps",
          natural_frequency_radps, "> 0 rad/s");
  require(std::isfinite(bank_ss_rad) && std::abs(bank_ss_rad) < 0.5 * std::numbers::pi,
          "bank_ss_rad", bank_ss_rad, "|bank| < 90°");
  // In x = ωn t the integral is (g / (V ωn)) ∫ tan(φ_ss (1 + x) e^-x) dx.
  const auto integrand = [bank_ss_rad](double x) {
    return std::tan(bank_ss_rad * (1.0 + x) * std::exp(-x));
  };
  const double h = kRollOutIntegrationBound / kRollOutIntervals;
  double sum = integrand(0.0) + integrand(kRollOutIntegrationBound);
  for (int i = 1; i < kRollOutIntervals; ++i) {
    sum += (i % 2 == 1 ? 4.0 : 2.0) * integrand(i * h);
  }
  const double integral = sum * h / 3.0;
  return kGravity_mps2 / (tas_mps * natural_frequency_radps) * integral;  // eq. 32
}

double heading_bank_augmentation_rad(double heading_error_rad) {
  // Eq. 35: 0.1 rd arctan(Δψ in deg) degrees of bank, i.e. 0.1 arctan(..) rad.
  return kHeadingAugmentationGain * std::atan(rad_to_deg(heading_error_rad));
}

double alpha_turn_bank_rad(double trim_alpha_rad, double alpha_ref_rad) {
  require(finite_positive(trim_alpha_rad), "trim_alpha_rad", trim_alpha_rad,
          "> 0 (eq. 36 divides by the trim angle of attack)");
  if (!(alpha_ref_rad > trim_alpha_rad)) return 0.0;
  return std::acos(trim_alpha_rad / alpha_ref_rad);  // eq. 36
}

double altitude_filter_frequency_for_normal_accel_radps(double k_an, double normal_accel_limit_g,
                                                        double altitude_change_m) {
  const double square = k_an * (normal_accel_limit_g - 1.0) * kGravity_mps2 / altitude_change_m;
  require(finite_positive(square), "normal_accel_limit_g", normal_accel_limit_g,
          "a_n,max > 1 for a climb, a_n,min < 1 for a descent, with K_an > 0");
  return std::sqrt(square);  // eq. 38
}

double altitude_filter_frequency_for_thrust_radps(double k_t, double thrust_max_N,
                                                  double thrust_trim_N, double tas_mps,
                                                  double mass_kg, double altitude_change_m) {
  require(finite_positive(k_t), "k_t", k_t, "> 0");
  require(finite_positive(thrust_max_N - thrust_trim_N), "thrust_max_N", thrust_max_N,
          "more than the trim thrust (no excess thrust for a constant-speed climb)");
  require(finite_positive(tas_mps), "tas_mps", tas_mps, "> 0 m/s");
  require(finite_positive(mass_kg), "mass_kg", mass_kg, "> 0 kg");
  require(finite_positive(altitude_change_m), "altitude_change_m", altitude_change_m,
          "> 0 m (a climb)");
  return k_t * (thrust_max_N - thrust_trim_N) * std::numbers::e * tas_mps /
         (mass_kg * kGravity_mps2 * altitude_change_m);  // eq. 39
}

double thrust_factor(double altitude_ft) {
  if (altitude_ft < kThrustFactorLowTop_ft) return kThrustFactorLow;  // eq. 41
  if (altitude_ft < kThrustFactorMiddleTop_ft) return kThrustFactorMiddle;
  return kThrustFactorHigh;
}

double climb_angle_filter_frequency_radps(double k_an, double normal_accel_limit_g, double tas_mps,
                                          double gamma_target_rad, double gamma_start_rad) {
  require(finite_positive(tas_mps), "tas_mps", tas_mps, "> 0 m/s");
  const double wn = k_an * (normal_accel_limit_g - 1.0) * kGravity_mps2 /
                    (std::exp(-1.0) * tas_mps * (gamma_target_rad - gamma_start_rad));
  require(finite_positive(wn), "normal_accel_limit_g", normal_accel_limit_g,
          "a_n,max > 1 for an increase of γ, a_n,min < 1 for a decrease, with K_an > 0");
  return wn;  // eqs. 43, 44
}

double recovery_altitude_change_m(double tas_mps, double gamma_rad, double normal_accel_limit_g) {
  require(finite_positive(tas_mps), "tas_mps", tas_mps, "> 0 m/s");
  const double excess_g = std::abs(normal_accel_limit_g - 1.0);
  require(finite_positive(excess_g), "normal_accel_limit_g", normal_accel_limit_g, "not 1 g");
  return tas_mps * tas_mps * (1.0 - std::cos(gamma_rad)) / (excess_g * kGravity_mps2);
}

}  // namespace f111
