// The climb-angle stick filter, eqs. 17-18.

#include "f111/control/second_order_filter.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"

namespace f111 {

namespace {

constexpr double kReportStep_s = 1.0 / 60.0;

// Unit-step response of ωn²/(s² + 2ζωn s + ωn²), from the textbook closed
// form: 1 - e^(-σt) (cos ωd t + (σ/ωd) sin ωd t).
double continuous_step_response(double wn, double zeta, double t) {
  const double sigma = zeta * wn;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return 1.0 - std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
}

}  // namespace

TEST_CASE("at 60 Hz the exact discretisation gives eq. 18's printed coefficients",
          "[control][filter]") {
  const SecondOrderDifferenceCoefficients c = zoh_second_order_coefficients(
      kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping, kReportStep_s);
  // Printed: 1.8522, -0.8623, 0.005217, 0.004966; each to its last digit.
  CHECK(std::abs(c.a1 - 1.8522) <= 0.5e-4);
  CHECK(std::abs(c.a2 - 0.8623) <= 0.5e-4);
  CHECK(std::abs(c.b1 - 0.005217) <= 0.5e-6);
  CHECK(std::abs(c.b2 - 0.004966) <= 0.5e-6);
  // Unit DC gain: (b1 + b2) / (1 - a1 + a2) = 1.
  CHECK((c.b1 + c.b2) / (1.0 - c.a1 + c.a2) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("the filter's step response equals the continuous one at the samples",
          "[control][filter]") {
  SecondOrderLowPass filter(kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping);
  for (int k = 0; k <= 180; ++k) {
    const double y = filter.step(1.0, kReportStep_s);
    const double expected = continuous_step_response(kClimbAngleFilterNaturalFrequency_radps,
                                                     kClimbAngleFilterDamping, k * kReportStep_s);
    REQUIRE(y == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("the filter runs eq. 18's difference equation", "[control][filter]") {
  const SecondOrderDifferenceCoefficients c = zoh_second_order_coefficients(
      kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping, kReportStep_s);
  SecondOrderLowPass filter(kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping);
  double y1 = 0.0, y2 = 0.0, u1 = 0.0, u2 = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double u = std::sin(0.05 * k) + (k % 37 == 0 ? 0.5 : 0.0);
    const double expected = c.a1 * y1 - c.a2 * y2 + c.b1 * u1 + c.b2 * u2;
    REQUIRE(filter.step(u, kReportStep_s) == Approx(expected).margin(1e-12));
    y2 = y1;
    y1 = expected;
    u2 = u1;
    u1 = u;
  }
}

TEST_CASE("the filter is exact for any step length and resets at rest", "[control][filter]") {
  SecondOrderLowPass filter(kClimbAngleFilterNaturalFrequency_radps, kClimbAngleFilterDamping);
  // Mixed step lengths: still the continuous response at the sample times.
  double t = 0.0;
  for (const double dt : {0.01, 0.03, 0.005, 0.1, 0.02, 0.02, 0.25}) {
    const double y = filter.step(1.0, dt);
    CHECK(y == Approx(continuous_step_response(kClimbAngleFilterNaturalFrequency_radps,
                                               kClimbAngleFilterDamping, t))
                   .margin(1e-12));
    t += dt;
  }
  filter.reset(0.3);
  for (int k = 0; k < 120; ++k) {
    REQUIRE(filter.step(0.3, kReportStep_s) == Approx(0.3).margin(1e-15));
  }
  CHECK_THROWS_AS(SecondOrderLowPass(6.0, 1.0), InputError);
  CHECK_THROWS_AS(filter.step(1.0, 0.0), InputError);
}

}  // namespace f111
