// The preliminary reference shapes at the report's example parameters,
// against corner times worked out by hand.

#include "f111/manoeuvre/reference_profiles.h"

#include <catch2/catch.hpp>

#include "f111/common/error.h"

namespace f111 {
namespace {

TEST_CASE("Table 10 ramp doublet: corners of a 5.5° doublet at 3 °/s, held 4 s from 2 s",
          "[manoeuvre]") {
  const double alpha0 = 2.0;
  const PiecewiseLinear p = ramp_doublet_profile(2.0, alpha0, 5.5, 3.0, 4.0);
  // Down 5.5° takes 11/6 s; up 11° takes 11/3 s; back 5.5° takes 11/6 s.
  const double t1 = 2.0 + 11.0 / 6.0, t2 = t1 + 4.0, t3 = t2 + 11.0 / 3.0, t4 = t3 + 4.0,
               t5 = t4 + 11.0 / 6.0;
  CHECK(p.value(0.0) == Approx(alpha0));
  CHECK(p.value(2.0) == Approx(alpha0));
  CHECK(p.value(t1) == Approx(alpha0 - 5.5));
  CHECK(p.value(0.5 * (t1 + t2)) == Approx(alpha0 - 5.5));
  CHECK(p.value(0.5 * (t2 + t3)) == Approx(alpha0));
  CHECK(p.value(t3) == Approx(alpha0 + 5.5));
  CHECK(p.value(t5) == Approx(alpha0));
  CHECK(p.value(30.0) == Approx(alpha0));
  CHECK(p.rate(2.5) == Approx(-3.0));
  CHECK(p.rate(0.5 * (t2 + t3)) == Approx(3.0));
  CHECK(p.rate(0.5 * (t4 + t5)) == Approx(-3.0));
  CHECK(p.end_time_s() == Approx(t5));
}

TEST_CASE("a negative offset turns the doublet into pull-up then push-over", "[manoeuvre]") {
  const PiecewiseLinear p = ramp_doublet_profile(0.0, 1.0, -1.0, 2.0, 1.0);  // a_n,min = 0
  CHECK(p.value(0.5) == Approx(2.0));  // up first to 1 - (a_lim - 1) = 2 g
  CHECK(p.value(2.5) == Approx(0.0));  // then down to a_lim = 0 g
}

TEST_CASE("Table 11 pull-up: 4 g at 2 g/s from 5 s, held 7 s", "[manoeuvre]") {
  const PiecewiseLinear p = ramp_pulse_profile(5.0, 1.0, 3.0, 2.0, 7.0);
  CHECK(p.value(5.0) == Approx(1.0));
  CHECK(p.value(5.75) == Approx(2.5));
  CHECK(p.value(6.5) == Approx(4.0));  // the report's limiter is active from about 6 s ...
  CHECK(p.value(13.5) == Approx(4.0));
  CHECK(p.value(15.0) == Approx(1.0));  // ... to about 14 s
  CHECK(p.rate(14.0) == Approx(-2.0));
}

TEST_CASE("Table 9 triangle and Table 13 trapezoid", "[manoeuvre]") {
  const PiecewiseLinear v = trapezoid_profile(10.0, 247.6, 24.76, 17.0, 0.0, 17.0);
  CHECK(v.value(27.0) == Approx(272.36));
  CHECK(v.value(18.5) == Approx(247.6 + 12.38));
  CHECK(v.value(44.0) == Approx(247.6));
  const PiecewiseLinear a = trapezoid_profile(3.0, 3.3, 6.6, 1.0, 10.0, 2.0);
  CHECK(a.value(3.5) == Approx(6.6));
  CHECK(a.value(4.0) == Approx(9.9));
  CHECK(a.value(14.0) == Approx(9.9));
  CHECK(a.value(15.0) == Approx(6.6));
  CHECK(a.value(16.0) == Approx(3.3));
}

TEST_CASE("zero rise and fall make a step pulse, right-continuous", "[manoeuvre]") {
  const PiecewiseLinear p = trapezoid_profile(5.0, 3.0, 1.282, 0.0, 20.0, 0.0);
  CHECK(p.value(4.999) == Approx(3.0));
  CHECK(p.value(5.0) == Approx(4.282));
  CHECK(p.value(24.999) == Approx(4.282));
  CHECK(p.value(25.0) == Approx(3.0));
  CHECK(p.rate(10.0) == 0.0);
}

TEST_CASE("ramp and hold", "[manoeuvre]") {
  const PiecewiseLinear p = ramp_and_hold_profile(3.0, 4.0, 7.21, 3.0);
  CHECK(p.value(3.0) == Approx(4.0));
  CHECK(p.value(4.5) == Approx(4.0 + 3.605));
  CHECK(p.value(100.0) == Approx(11.21));
}

TEST_CASE("profiles reject bad corners and rates", "[manoeuvre]") {
  CHECK_THROWS_AS(PiecewiseLinear({}), InputError);
  CHECK_THROWS_AS(PiecewiseLinear({{1.0, 0.0}, {0.5, 1.0}}), InputError);
  CHECK_THROWS_AS(ramp_doublet_profile(0.0, 0.0, 1.0, 0.0, 1.0), InputError);
}

}  // namespace
}  // namespace f111
