// The reference filters against the report's printed 60 Hz difference
// equations (eqs. 23, 27, 30, 34) and against their continuous forms.

#include "f111/manoeuvre/reference_filters.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "f111/common/error.h"

namespace f111 {
namespace {

constexpr double kDt60_s = 1.0 / 60.0;

// Half a unit in the last printed digit.
Approx printed(double value, double last_digit) { return Approx(value).margin(0.5 * last_digit); }

TEST_CASE("eq. 23: the speed reference filter's printed 60 Hz coefficients", "[manoeuvre]") {
  const FirstOrderCoefficients c =
      first_order_lag_coefficients(kSpeedReferenceCorner_radps, kDt60_s);
  CHECK(c.a == printed(0.9917, 1e-4));
  CHECK(c.b == printed(0.0083, 1e-4));
  CHECK(c.a + c.b == Approx(1.0).margin(1e-15));
}

TEST_CASE("eq. 27: the α reference filter's printed 60 Hz coefficients", "[manoeuvre]") {
  const FirstOrderCoefficients c =
      first_order_lag_coefficients(kAlphaReferenceCorner_radps, kDt60_s);
  CHECK(c.a == printed(0.9672, 1e-4));
  CHECK(c.b == printed(0.0328, 1e-4));
}

TEST_CASE("eqs. 30 and 34: the bank and heading filters' printed 60 Hz coefficients",
          "[manoeuvre]") {
  const SecondOrderDifferenceCoefficients c =
      critically_damped_coefficients(kTurnReferenceNaturalFrequency_radps, kDt60_s);
  CHECK(c.a1 == printed(1.9506, 1e-4));
  CHECK(c.a2 == printed(0.9512, 1e-4));
  CHECK(c.b1 == printed(0.0003048, 1e-7));
  CHECK(c.b2 == printed(0.0003048, 1e-7));
  // Unit DC gain: (b1 + b2) / (1 - a1 + a2) = 1.
  CHECK((c.b1 + c.b2) / (1.0 - c.a1 + c.a2) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("eq. 30 is not the zero-order-hold discretisation", "[manoeuvre]") {
  // ZOH of ωn²/(s + ωn)² with x = (y, ẏ): Γ = (I - Φ)(1, 0)ᵀ, b1 = Γ0,
  // b2 = Φ01 Γ1 - Φ11 Γ0, written out from Φ = p [1 + x, T; -ωn² T, 1 - x].
  const double wn = kTurnReferenceNaturalFrequency_radps;
  const double T = kDt60_s;
  const double p = std::exp(-wn * T);
  const double b1_zoh = 1.0 - p * (1.0 + wn * T);
  const double b2_zoh = p * T * (p * wn * wn * T) - p * (1.0 - wn * T) * b1_zoh;
  CHECK(b1_zoh == printed(0.0003073, 1e-7));
  CHECK(b2_zoh == printed(0.0003023, 1e-7));
  // The report's equal split is their mean.
  CHECK(0.5 * (b1_zoh + b2_zoh) == printed(0.0003048, 1e-7));
}

TEST_CASE("the critically damped filter runs eq. 30's difference equation", "[manoeuvre]") {
  const double wn = kTurnReferenceNaturalFrequency_radps;
  const double p = std::exp(-wn * kDt60_s);
  const double a1 = 2.0 * p;
  const double a2 = p * p;
  const double b = 0.5 * (1.0 - p) * (1.0 - p);
  CriticallyDampedFilter filter(wn);
  filter.reset(0.0);
  std::vector<double> u;
  for (int k = 0; k < 600; ++k) u.push_back(std::sin(0.05 * k) + (k > 100 ? 2.0 : 0.0));
  double y1 = 0.0, y2 = 0.0, u1 = 0.0, u2 = 0.0;  // y(k-1), y(k-2), u(k-1), u(k-2)
  for (int k = 0; k < 600; ++k) {
    const double expected = a1 * y1 - a2 * y2 + b * (u1 + u2);
    const double y = filter.step(u[static_cast<std::size_t>(k)], kDt60_s).value;
    REQUIRE(y == Approx(expected).margin(1e-12));
    y2 = y1;
    y1 = y;
    u2 = u1;
    u1 = u[static_cast<std::size_t>(k)];
  }
}

TEST_CASE("first-order lag: the step response is exactly 1 - exp(-ω t)", "[manoeuvre]") {
  for (double dt : {1.0 / 60.0, 1.0 / 200.0, 0.05}) {
    FirstOrderLag lag(kAlphaReferenceCorner_radps);
    lag.reset(0.0);
    for (int k = 1; k <= 200; ++k) {
      const double y = lag.step(1.0, dt);
      REQUIRE(y == Approx(1.0 - std::exp(-kAlphaReferenceCorner_radps * k * dt)).margin(1e-12));
    }
    CHECK(lag.rate() == Approx(kAlphaReferenceCorner_radps * (1.0 - lag.output())));
  }
}

TEST_CASE("critically damped step: 95 % at ωn t = 4.74, rate within 0.1 % of the closed form",
          "[manoeuvre]") {
  // 1 - (1 + x) e^-x = 0.95 at x = 4.7439.
  for (double wn : {1.5, 0.1771, 1.156}) {
    for (double dt : {1.0 / 60.0, 1.0 / 240.0}) {
      CriticallyDampedFilter filter(wn);
      filter.reset(0.0);
      double t95 = -1.0;
      double worst_rate_error = 0.0;
      const double peak_rate = wn / std::exp(1.0);  // ωn e^-1 at t = 1/ωn
      for (int k = 0; k * dt < 12.0 / wn; ++k) {
        const ReferenceSample s = filter.step(1.0, dt);
        const double t = k * dt;
        // The equal split of the numerator keeps the step response on the
        // continuous one (within 4e-5 at 60 Hz and ωn 1.5).
        const double t_eff = t;
        REQUIRE(s.value == Approx(critically_damped_step_response(wn, t_eff)).margin(1e-4));
        worst_rate_error =
            std::max(worst_rate_error,
                     std::abs(s.rate - critically_damped_step_rate(wn, t_eff)) / peak_rate);
        if (t95 < 0.0 && s.value >= 0.95) t95 = t;
      }
      INFO("wn " << wn << " dt " << dt);
      CHECK(wn * t95 == Approx(4.7439).margin(wn * 1.5 * dt));
      CHECK(worst_rate_error < 1e-3);
    }
  }
}

TEST_CASE("critically damped filter: rest is exact through changes of ωn and step", "[manoeuvre]") {
  CriticallyDampedFilter filter(1.5);
  filter.reset(1500.0);
  for (int k = 0; k < 100; ++k) REQUIRE(filter.step(1500.0, kDt60_s).value == Approx(1500.0));
  filter.set_natural_frequency(0.2);
  for (int k = 0; k < 100; ++k) {
    const ReferenceSample s = filter.step(1500.0, k % 2 ? 0.01 : 0.02);
    REQUIRE(s.value == Approx(1500.0).epsilon(1e-13));
    REQUIRE(std::abs(s.rate) < 1e-9);
  }
}

TEST_CASE("critically damped filter: a change of ωn in flight keeps output and rate",
          "[manoeuvre]") {
  CriticallyDampedFilter filter(1.0);
  filter.reset(0.0);
  ReferenceSample before;
  for (int k = 0; k < 60; ++k) before = filter.step(1.0, kDt60_s);
  filter.set_natural_frequency(3.0);
  const ReferenceSample after = filter.step(1.0, kDt60_s);
  // One step on: the output moves by about rate·dt and the rate by about
  // its acceleration·dt under the new ωn (bounded by ωn² dt).
  CHECK(after.value - before.value == Approx(before.rate * kDt60_s).margin(1e-4));
  CHECK(std::abs(after.rate - before.rate) < 9.0 * kDt60_s);
}

TEST_CASE("reference filters reject bad frequencies and steps", "[manoeuvre]") {
  CHECK_THROWS_AS(FirstOrderLag(0.0), InputError);
  CHECK_THROWS_AS(CriticallyDampedFilter(-1.0), InputError);
  CHECK_THROWS_AS(first_order_lag_coefficients(1.0, 0.0), InputError);
  CriticallyDampedFilter filter(1.0);
  CHECK_THROWS_AS(filter.step(1.0, 0.0), InputError);
}

}  // namespace
}  // namespace f111
