// Normal-acceleration control, eqs. 20, 21, 25, 47, 67 (§3.2.6).

#include "f111/control/normal_accel_control.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {

namespace {

constexpr double kAppendixETas_mps = 237.74;
constexpr double kAppendixEAlpha_deg = 2.35325;

}  // namespace

TEST_CASE("eq. 20 stick per g at the Appendix E trim", "[control][normal_accel]") {
  // (4 + 9.807 * 57.29578 / 237.74) / 75 = (4 + 2.36353) / 75 = 0.0848467 per g.
  const double per_g = -steady_state_stick_lon(2.0, 0.0, 0.0, kAppendixETas_mps);
  CHECK(per_g == Approx(0.0848467).epsilon(1e-6));
  CHECK(steady_state_stick_lon(1.0, 0.0, 0.0, kAppendixETas_mps) == Approx(0.0).margin(1e-15));
  // A 3 g level turn: cos φ = 1/3, so 3 - 1/3 = 8/3 g incremental:
  // -(8/3) * 0.0848467 = -0.226258 (aft stick).
  const double bank_rad = std::acos(1.0 / 3.0);
  CHECK(steady_state_stick_lon(3.0, 0.0, bank_rad, kAppendixETas_mps) ==
        Approx(-0.226258).epsilon(1e-5));
  // 30° climb at 1 g: 1 - cos 30° = 0.133975 g less than level, so forward stick.
  CHECK(steady_state_stick_lon(1.0, deg_to_rad(30.0), 0.0, kAppendixETas_mps) ==
        Approx(-0.133975 * 0.0848467).epsilon(1e-5));
  CHECK_THROWS_AS(steady_state_stick_lon(1.0, 0.0, 0.0, 0.0), InputError);
}

TEST_CASE("eq. 21 α reference", "[control][normal_accel]") {
  const double trim_alpha_rad = deg_to_rad(kAppendixEAlpha_deg);
  // 3 g at the trim speed: 3 (2.35325 + 0.6) - 0.6 = 8.25975°.
  CHECK(rad_to_deg(alpha_reference_for_normal_accel(3.0, kAppendixETas_mps, kAppendixETas_mps,
                                                    trim_alpha_rad)) ==
        Approx(8.25975).epsilon(1e-9));
  // 1 g at trim speed returns the trim α whatever α_zl is.
  CHECK(alpha_reference_for_normal_accel(1.0, kAppendixETas_mps, kAppendixETas_mps, trim_alpha_rad,
                                         deg_to_rad(-2.0)) == Approx(trim_alpha_rad));
  // 10 % slower: (1/0.9)² = 1.234568 times the lift slope term.
  CHECK(rad_to_deg(alpha_reference_for_normal_accel(2.0, 0.9 * kAppendixETas_mps, kAppendixETas_mps,
                                                    trim_alpha_rad)) ==
        Approx(2.0 * 1.2345679 * 2.95325 - 0.6).epsilon(1e-6));
  // α_zl = 0 is eq. 24.
  CHECK(alpha_reference_for_normal_accel(2.0, kAppendixETas_mps, kAppendixETas_mps, trim_alpha_rad,
                                         0.0) == Approx(2.0 * trim_alpha_rad));
}

TEST_CASE("eqs. 25, 47 and 67 stick limits", "[control][normal_accel]") {
  const double per_g = 0.0848467;  // at 237.74 m/s, from eq. 20 above
  // Eq. 25, wings level at γ = 0: a 4 g / 0 g band is -3 and +1 g from level.
  const StickLonBounds level = normal_accel_stick_bounds(0.0, 4.0, 0.0, 0.0, kAppendixETas_mps);
  CHECK(level.lower == Approx(-3.0 * per_g).epsilon(1e-5));
  CHECK(level.upper == Approx(1.0 * per_g).epsilon(1e-5));
  CHECK(pull_up_stick_limit(4.0, 0.0, kAppendixETas_mps) == Approx(level.lower));
  // Eq. 47 in a 60° bank: cos φ = 0.5, so 4 g is 3.5 g above the datum.
  const StickLonBounds banked =
      normal_accel_stick_bounds(0.0, 4.0, 0.0, deg_to_rad(60.0), kAppendixETas_mps);
  CHECK(banked.lower == Approx(-3.5 * per_g).epsilon(1e-5));
  CHECK(banked.upper == Approx(0.5 * per_g).epsilon(1e-5));
  // Eq. 67: lower bound only.
  const StickLonBounds overall =
      normal_accel_upper_limit_bounds(4.0, 0.0, deg_to_rad(60.0), kAppendixETas_mps);
  CHECK(overall.lower == Approx(banked.lower));
  CHECK(overall.upper == kStickLonFullForward);
  // Limiting: a demand more aft than the 4 g stick is raised to it.
  CHECK(limit_stick_lon(-0.9, banked) == Approx(banked.lower));
  CHECK(limit_stick_lon(0.3, banked) == Approx(banked.upper));
  CHECK(limit_stick_lon(-0.1, banked) == -0.1);
  CHECK_THROWS_AS(normal_accel_stick_bounds(2.0, 1.0, 0.0, 0.0, kAppendixETas_mps), InputError);
}

TEST_CASE("the band's limits are eq. 47's stick at each limit, exactly",
          "[control][normal_accel]") {
  // The band shares cos γ cos φ and 4 + g rd / V between its two limits.
  for (const double gamma_deg : {-20.0, 0.0, 7.5, 31.0}) {
    for (const double bank_deg : {-70.0, 0.0, 12.0, 60.0}) {
      for (const double tas_mps : {90.0, kAppendixETas_mps, 310.0}) {
        const double gamma = deg_to_rad(gamma_deg);
        const double bank = deg_to_rad(bank_deg);
        const StickLonBounds band = normal_accel_stick_bounds(-0.5, 3.7, gamma, bank, tas_mps);
        CHECK(band.lower == banked_stick_limit(3.7, gamma, bank, tas_mps));
        CHECK(band.upper == banked_stick_limit(-0.5, gamma, bank, tas_mps));
        // From the cosines, as a manoeuvre forms it from the airframe's.
        const StickLonBounds from_cosines = normal_accel_stick_bounds(
            -0.5, 3.7, steady_stick_condition(std::cos(gamma), std::cos(bank), tas_mps));
        CHECK(from_cosines.lower == band.lower);
        CHECK(from_cosines.upper == band.upper);
      }
    }
  }
  CHECK_THROWS_AS(normal_accel_stick_bounds(0.0, 4.0, 0.0, 0.0, 0.0), InputError);
  CHECK_THROWS_AS(steady_stick_condition(1.0, 1.0, 0.0), InputError);
  CHECK_THROWS_AS(normal_accel_stick_bounds(2.0, 1.0, steady_stick_condition(1.0, 1.0, 200.0)),
                  InputError);
}

}  // namespace f111
