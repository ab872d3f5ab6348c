// Table 6 (§3.3): the default controller gains and their schedule, checked
// against hand calculations at the report's Appendix E condition and
// against the "effective range" column the OCR kept legible.

#include "f111/control/controller_gains.h"

#include <catch2/catch.hpp>
#include <limits>

#include "f111/common/error.h"

namespace f111 {

namespace {

// Appendix E: Λ = 26°, M = 0.7, 400 ft; q̄ = 0.7 p M² = 34226 Pa at the trim.
constexpr double kAppendixESweep_deg = 26.0;
constexpr double kAppendixEMach = 0.7;
constexpr double kAppendixEAltitude_ft = 400.0;
constexpr double kAppendixEDynamicPressure_Pa = 34225.8;

}  // namespace

TEST_CASE("Table 6 at the Appendix E condition", "[control][gains]") {
  const ControllerGains g = schedule_controller_gains(
      kAppendixESweep_deg, kAppendixEMach, kAppendixEAltitude_ft, kAppendixEDynamicPressure_Pa);
  // Unscheduled rows, as printed.
  CHECK(g.alpha.proportional_per_deg == -0.306);
  CHECK(g.alpha.integral_per_deg_s == -1.358);
  CHECK(g.alpha.alpha_rate_per_degps == 0.086);
  CHECK(g.altitude.derivative_per_mps == -0.0104);
  CHECK(g.bank.proportional_per_deg == -0.025);
  CHECK(g.bank.derivative_per_degps == -0.01);
  CHECK(g.velocity.proportional_per_mps == 0.5);
  CHECK(g.velocity.integral_per_m == 0.2);
  CHECK(g.velocity.derivative_per_mps2 == 0.0001);
  // q̂ = 522 * 26 = 13572 Pa < q̄: altitude gains at their high-q̄ values.
  CHECK(altitude_gain_threshold_Pa(kAppendixESweep_deg) == Approx(13572.0));
  CHECK(g.altitude.proportional_per_m == Approx(-0.004).epsilon(1e-12));
  CHECK(g.altitude.climb_angle_per_deg == Approx(0.012).epsilon(1e-12));
  // 0.7 < 0.49 + 0.26 = 0.75: the "otherwise" climb-angle branch. By hand:
  // Kγp = -0.113 * 0.7 = -0.0791;
  // Kγi = -5.65 * 0.49 / (58.8 + 0.49 * 0.4) = -2.7685 / 58.996 = -0.0469269;
  // Kγd = 0.0331 + 0.000565 * 0.196 = 0.03321074;
  // Kφi = -0.004 / 0.7 = -0.00571429.
  CHECK_FALSE(climb_angle_high_speed_branch(kAppendixESweep_deg, kAppendixEMach));
  CHECK(g.climb_angle.proportional_per_deg == Approx(-0.0791).epsilon(1e-12));
  CHECK(g.climb_angle.integral_per_deg_s == Approx(-0.0469269).epsilon(1e-5));
  CHECK(g.climb_angle.climb_rate_per_degps == Approx(0.03321074).epsilon(1e-7));
  CHECK(g.bank.integral_per_deg_s == Approx(-0.00571429).epsilon(1e-6));
}

TEST_CASE("Table 6 altitude gains scale by q̄/q̂ below the threshold", "[control][gains]") {
  // q̄ = 5000 Pa at Λ = 26°: ratio 5000 / 13572 = 0.368406.
  const ControllerGains low = schedule_controller_gains(26.0, 0.4, 30000.0, 5000.0);
  CHECK(low.altitude.proportional_per_m == Approx(-0.00147362).epsilon(1e-5));
  CHECK(low.altitude.climb_angle_per_deg == Approx(0.00442087).epsilon(1e-5));
  CHECK(low.altitude.derivative_per_mps == -0.0104);  // not scheduled
  // Continuous at the threshold; the printed ranges' lower ends
  // (-0.00155, 0.00465) are both the ratio 0.3875.
  const double threshold_Pa = altitude_gain_threshold_Pa(45.0);
  const ControllerGains at = schedule_controller_gains(45.0, 0.6, 10000.0, threshold_Pa);
  CHECK(at.altitude.proportional_per_m == Approx(-0.004));
  const ControllerGains edge = schedule_controller_gains(45.0, 0.6, 10000.0, 0.3875 * threshold_Pa);
  CHECK(edge.altitude.proportional_per_m == Approx(-0.00155));
  CHECK(edge.altitude.climb_angle_per_deg == Approx(0.00465));
}

TEST_CASE("Table 6 climb-angle branches", "[control][gains]") {
  // Λ = 16°: the high-speed branch needs M > 0.65.
  CHECK(climb_angle_high_speed_branch(16.0, 0.66));
  CHECK_FALSE(climb_angle_high_speed_branch(16.0, 0.65));
  CHECK_FALSE(climb_angle_high_speed_branch(35.0, 0.95));  // Λ < 35° is strict
  CHECK(climb_angle_high_speed_branch(34.9, 0.85));
  // Λ = 16°, M = 0.8, 10 kft, by hand: M²h = 6.4;
  // Kγi = -5.65 * 0.64 / (87 - 12 + 6.4) = -3.616 / 81.4 = -0.0444226;
  // Kγd = 0.0493 - 0.00672 + 0.000565 * 6.4 = 0.046196.
  const ControllerGains g = schedule_controller_gains(16.0, 0.8, 10000.0, 20000.0);
  CHECK(g.climb_angle.integral_per_deg_s == Approx(-0.0444226).epsilon(1e-5));
  CHECK(g.climb_angle.climb_rate_per_degps == Approx(0.046196).epsilon(1e-6));
  CHECK(g.climb_angle.proportional_per_deg == Approx(-0.0904));
}

TEST_CASE("Table 6 printed effective ranges are reproduced at the envelope ends",
          "[control][gains]") {
  constexpr double kAnyDynamicPressure_Pa = 50000.0;
  // Kγp = -0.113 M: -0.0452 at M 0.4, -0.113 at M 1.
  CHECK(schedule_controller_gains(45.0, 0.4, 0.0, kAnyDynamicPressure_Pa)
            .climb_angle.proportional_per_deg == Approx(-0.0452));
  CHECK(schedule_controller_gains(45.0, 1.0, 0.0, kAnyDynamicPressure_Pa)
            .climb_angle.proportional_per_deg == Approx(-0.113));
  // Kγi "otherwise" at M 1, sea level: -5.65 / 58.8 = -0.0961 (printed).
  CHECK(schedule_controller_gains(45.0, 1.0, 0.0, kAnyDynamicPressure_Pa)
            .climb_angle.integral_per_deg_s == Approx(-0.0961).epsilon(1e-3));
  // Kγd "otherwise": 0.0331 at h = 0, 0.0331 + 0.000565 * 50 = 0.06135 at
  // M 1, 50 kft (printed range 0.0331 to 0.06135).
  CHECK(schedule_controller_gains(45.0, 0.5, 0.0, kAnyDynamicPressure_Pa)
            .climb_angle.climb_rate_per_degps == Approx(0.0331));
  CHECK(schedule_controller_gains(45.0, 1.0, 50000.0, kAnyDynamicPressure_Pa)
            .climb_angle.climb_rate_per_degps == Approx(0.06135));
  // Kφi = -0.004 / M: -0.01 at M 0.4, -0.004 at M 1.
  CHECK(schedule_controller_gains(26.0, 0.4, 0.0, kAnyDynamicPressure_Pa).bank.integral_per_deg_s ==
        Approx(-0.01));
  CHECK(schedule_controller_gains(26.0, 1.0, 0.0, kAnyDynamicPressure_Pa).bank.integral_per_deg_s ==
        Approx(-0.004));
}

TEST_CASE("gain overrides replace only the gains given", "[control][gains]") {
  const ControllerGains scheduled = schedule_controller_gains(26.0, 0.7, 400.0, 34225.8);
  ControllerGainOverrides overrides;
  overrides.alpha.proportional_per_deg = -0.2;
  overrides.bank.derivative_per_degps = -0.02;
  overrides.velocity.integral_per_m = 0.1;
  const ControllerGains g = apply_gain_overrides(scheduled, overrides);
  CHECK(g.alpha.proportional_per_deg == -0.2);
  CHECK(g.alpha.integral_per_deg_s == scheduled.alpha.integral_per_deg_s);
  CHECK(g.bank.derivative_per_degps == -0.02);
  CHECK(g.bank.integral_per_deg_s == scheduled.bank.integral_per_deg_s);
  CHECK(g.velocity.integral_per_m == 0.1);
  CHECK(g.velocity.proportional_per_mps == 0.5);
  CHECK(g.climb_angle.integral_per_deg_s == scheduled.climb_angle.integral_per_deg_s);
  CHECK(g.altitude.proportional_per_m == scheduled.altitude.proportional_per_m);

  ControllerGainOverrides bad;
  bad.altitude.derivative_per_mps = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(apply_gain_overrides(scheduled, bad), InputError);
}

TEST_CASE("the schedule rejects conditions outside its domain", "[control][gains]") {
  CHECK_THROWS_AS(schedule_controller_gains(10.0, 0.7, 400.0, 30000.0), InputError);
  CHECK_THROWS_AS(schedule_controller_gains(80.0, 0.7, 400.0, 30000.0), InputError);
  CHECK_THROWS_AS(schedule_controller_gains(26.0, 0.0, 400.0, 30000.0), InputError);
  CHECK_THROWS_AS(schedule_controller_gains(26.0, 0.7, 400.0, -1.0), InputError);
  try {
    schedule_controller_gains(26.0, 0.7, 400.0, -1.0);
  } catch (const InputError& e) {
    CHECK(e.detail().field == "dynamic_pressure_Pa");
  }
}

}  // namespace f111
