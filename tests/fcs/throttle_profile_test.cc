// The throttle profile of §2.2.5: clamp, afterburner-gap resolution, rate limit.

#include "f111/fcs/throttle_profile.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"

namespace f111 {

TEST_CASE("afterburner gaps resolve by the 20 %/80 % rule", "[fcs][throttle]") {
  CHECK(resolve_afterburner_gap(7.2) == 7.0);  // the report's examples
  CHECK(resolve_afterburner_gap(7.3) == 8.0);
  CHECK(resolve_afterburner_gap(5.1) == 5.0);
  CHECK(resolve_afterburner_gap(5.2) == 5.0);
  CHECK(resolve_afterburner_gap(5.3) == 6.0);
  CHECK(resolve_afterburner_gap(5.9) == 6.0);
  CHECK(resolve_afterburner_gap(9.15) == 9.0);
  CHECK(resolve_afterburner_gap(11.5) == 12.0);
  CHECK(resolve_afterburner_gap(13.2) == 13.0);
  CHECK(resolve_afterburner_gap(13.25) == 14.0);
  // Inside a valid zone or on its edge: unchanged.
  for (const double lever : {1.0, 3.7, 5.0, 6.0, 6.5, 7.0, 8.0, 10.4, 14.0, 14.9, 15.0}) {
    CHECK(resolve_afterburner_gap(lever) == lever);
  }
}

TEST_CASE("the profile clamps to the lever range and the user limit", "[fcs][throttle]") {
  constexpr double kLongStep = 10.0;  // long enough for the rate limit not to bind
  CHECK(throttle_profile_step(20.0, 1.0, kLongStep) == 15.0);
  CHECK(throttle_profile_step(-3.0, 8.0, kLongStep) == 1.0);
  CHECK(throttle_profile_step(9.0, 1.0, kLongStep, kThrottleLeverMilitary) == 5.0);
  CHECK(throttle_profile_step(14.5, 1.0, kLongStep, 13.0) == 13.0);
  CHECK(throttle_profile_step(7.3, 1.0, kLongStep) == 8.0);
  // A limit inside a gap acts as the top of the zone below it.
  CHECK(effective_throttle_upper_limit(5.5) == 5.0);
  CHECK(effective_throttle_upper_limit(12.7) == 12.7);
  CHECK(throttle_profile_step(5.5, 1.0, kLongStep, 5.5) == 5.0);
}

TEST_CASE("the profile rate-limits the lever to 30 per second", "[fcs][throttle]") {
  constexpr double kDt = 1.0 / 60.0;
  ThrottleProfile profile(1.0);
  double previous = profile.output();
  int steps = 0;
  while (profile.output() < 15.0 && steps < 100) {
    const double out = profile.step(15.0, kDt);
    CHECK(out - previous == Approx(0.5).epsilon(1e-12));  // 30 * 1/60 every step
    CHECK(out <= 15.0);                                   // never past the demand
    previous = out;
    ++steps;
  }
  // 14 lever units at 30 per second: 14/30 s, 28 steps of 1/60 s.
  CHECK(steps == 28);
  CHECK(steps * kDt == Approx(14.0 / 30.0));
  CHECK(profile.step(15.0, kDt) == 15.0);  // holds without overshoot

  // Down again at the same rate; a small change is reached in one step.
  CHECK(profile.step(1.0, kDt) == Approx(14.5));
  profile.reset(6.0);
  CHECK(profile.output() == 6.0);
  CHECK(profile.step(6.2, kDt) == Approx(6.2));
  CHECK(profile.step(6.2, 0.004) == Approx(6.2));  // no overshoot, no chatter
  CHECK(profile.step(7.0, 0.01) == Approx(6.5));   // 30 * 0.01
}

TEST_CASE("rate-limited travel towards a resolved target crosses the gap", "[fcs][throttle]") {
  constexpr double kDt = 1.0 / 60.0;
  ThrottleProfile profile(5.0);
  CHECK(profile.step(5.4, kDt) == Approx(5.5));  // target 6, half-way after one step
  CHECK(profile.step(5.4, kDt) == Approx(6.0));
  CHECK(profile.step(5.4, kDt) == Approx(6.0));
}

TEST_CASE("the profile with a military limit", "[fcs][throttle]") {
  ThrottleProfile profile(3.0, kThrottleLeverMilitary);
  CHECK(profile.upper_limit() == 5.0);
  for (int i = 0; i < 10; ++i) {
    profile.step(12.0, 1.0 / 60.0);
  }
  CHECK(profile.output() == 5.0);
}

TEST_CASE("the profile rejects bad settings", "[fcs][throttle]") {
  CHECK_THROWS_AS(ThrottleProfile(0.5), InputError);
  CHECK_THROWS_AS(ThrottleProfile(3.0, 16.0), InputError);
  CHECK_THROWS_AS(ThrottleProfile(3.0, 0.0), InputError);
  ThrottleProfile profile(3.0);
  CHECK_THROWS_AS(profile.step(4.0, 0.0), InputError);
  CHECK_THROWS_AS(profile.step(4.0, -0.1), InputError);
  CHECK_THROWS_AS(profile.step(std::nan(""), 0.01), ComputationError);
  CHECK_THROWS_AS(profile.reset(15.5), InputError);
  try {
    ThrottleProfile bad(3.0, 17.0);
    FAIL("no exception");
  } catch (const InputError& error) {
    CHECK(error.detail().field == "upper_limit");
    CHECK(error.detail().allowed.find("1 to 15") != std::string::npos);
  }
}

TEST_CASE("the profile steps as throttle_profile_step with its raw limit", "[fcs][throttle]") {
  // ThrottleProfile resolves its limit once; the free function every step.
  for (const double limit : {15.0, 13.0, 11.5, 7.3, 6.0, 5.9, 2.0}) {
    ThrottleProfile profile(3.0, limit);
    double free_output = 3.0;
    for (int k = 0; k < 400; ++k) {
      const double demand = 8.0 + 7.5 * std::sin(0.05 * k) + (k % 7 == 0 ? 3.0 : 0.0);
      free_output = throttle_profile_step(demand, free_output, 1.0 / 60.0, limit);
      REQUIRE(profile.step(demand, 1.0 / 60.0) == free_output);
    }
  }
}

}  // namespace f111
