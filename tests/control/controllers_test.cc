// The five state-variable controllers' arithmetic, sample by sample:
// gains, signs, units, limiters, integrator limits, anti-windup, reset.
// Expected values are hand calculations from the block diagrams of
// Figs. 7-11 and the gains given.

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/alpha_controller.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/bank_controller.h"
#include "f111/control/climb_angle_controller.h"
#include "f111/control/controller_gains.h"
#include "f111/control/velocity_controller.h"
#include "f111/fcs/gearing.h"

namespace f111 {

namespace {

constexpr double kDt_s = 0.1;  // a round step for hand arithmetic
constexpr AlphaGains kAlpha = {-0.306, -1.358, 0.086};

}  // namespace

TEST_CASE("alpha controller: PI on the error plus α̇ feedback", "[control][alpha]") {
  AlphaController controller(kAlpha);
  const AlphaControllerInput one_degree_low{deg_to_rad(3.0), deg_to_rad(2.0), 0.0};
  // I = 0.1 deg s: -0.306 - 1.358 * 0.1 = -0.4418 (aft stick to raise α).
  CHECK(controller.step(one_degree_low, kDt_s) == Approx(-0.4418));
  CHECK(controller.step(one_degree_low, kDt_s) == Approx(-0.306 - 0.2716));
  // α̇ of 1 deg/s adds +0.086 (forward, damping).
  controller.reset();
  const AlphaControllerInput rising{deg_to_rad(2.0), deg_to_rad(2.0), deg_to_rad(1.0)};
  CHECK(controller.step(rising, kDt_s) == Approx(0.086));
}

TEST_CASE("alpha controller: stick limiter and integrator limits", "[control][alpha]") {
  AlphaController controller(kAlpha);
  const AlphaControllerInput far_low{deg_to_rad(15.0), deg_to_rad(2.0), 0.0};
  for (int k = 0; k < 100; ++k) {
    CHECK(controller.step(far_low, kDt_s) == -1.0);
  }
  // The integrator stopped at -1/Kαi = 0.736377 deg s: Kαi I = -1 exactly.
  CHECK(controller.integrator_deg_s() == Approx(1.0 / 1.358));
  // Error gone: the integral alone holds full aft stick, no further.
  const AlphaControllerInput on_target{deg_to_rad(2.0), deg_to_rad(2.0), 0.0};
  CHECK(controller.step(on_target, kDt_s) == Approx(-1.0));
  // The other way the limit is 0.64/Kαi = -0.471281 deg s.
  const AlphaControllerInput far_high{deg_to_rad(-10.0), deg_to_rad(2.0), 0.0};
  for (int k = 0; k < 100; ++k) {
    controller.step(far_high, kDt_s);
  }
  CHECK(controller.integrator_deg_s() == Approx(-0.64 / 1.358));
  CHECK(controller.step(on_target, kDt_s) == Approx(0.64));
  // A narrower band from the normal-acceleration limits.
  CHECK(controller.step(on_target, kDt_s, StickLonBounds{-0.3, 0.2}) == Approx(0.2));
}

TEST_CASE("alpha controller: reset preloads for a bumpless start", "[control][alpha]") {
  AlphaController controller(kAlpha);
  controller.reset(-0.25);
  const AlphaControllerInput on_target{deg_to_rad(5.0), deg_to_rad(5.0), 0.0};
  for (int k = 0; k < 10; ++k) {
    CHECK(controller.step(on_target, kDt_s) == Approx(-0.25));
  }
  controller.reset();
  CHECK(controller.integrator_deg_s() == 0.0);
  CHECK_THROWS_AS(controller.step(on_target, 0.0), InputError);
}

TEST_CASE("altitude controller: PD, climb-angle feedback, bank factor", "[control][altitude]") {
  const AltitudeGains gains{-0.004, -0.0104, 0.012};
  AltitudeController controller(gains);
  AltitudeControllerInput input;
  input.altitude_ref_m = 1100.0;
  input.altitude_m = 1000.0;
  input.climb_rate_ref_mps = 0.0;
  // 100 m low: -0.004 * 100 = -0.4.
  CHECK(controller.step(input, kDt_s) == Approx(-0.4));
  // Climbing at 10 m/s with γ = 2°: -0.4 + 0.104 + 0.024 = -0.272.
  input.climb_rate_mps = 10.0;
  input.climb_angle_rad = deg_to_rad(2.0);
  CHECK(controller.step(input, kDt_s) == Approx(-0.272));
  // A 60° reference bank doubles it; the factor is 4 from 75.52° on.
  input.bank_ref_rad = deg_to_rad(60.0);
  CHECK(controller.step(input, kDt_s) == Approx(-0.544));
  CHECK(altitude_bank_compensation(deg_to_rad(75.0)) == Approx(1.0 / std::cos(deg_to_rad(75.0))));
  CHECK(altitude_bank_compensation(deg_to_rad(76.0)) == 4.0);
  CHECK(altitude_bank_compensation(deg_to_rad(-89.0)) == 4.0);
  CHECK(altitude_bank_compensation(deg_to_rad(120.0)) == 4.0);
  // Limiter.
  input.bank_ref_rad = 0.0;
  input.altitude_ref_m = 1500.0;
  CHECK(controller.step(input, kDt_s) == -1.0);
}

TEST_CASE("altitude controller: the optional turn stick feed-forward is eq. 20's turn stick",
          "[control][altitude]") {
  // 60° bank, level, 200 m/s: load factor 2 g, 1.5 g above cos φ. Eq. 20:
  // δlon = -1.5 (4 + g·57.2958/V) / (pitch-rate demand per stick).
  const double v = 200.0;
  const double expected = -1.5 * (4.0 + 9.807 * 57.29577951 / v) / kPitchRateDemandPerStick_degps;
  CHECK(turn_stick_feedforward(deg_to_rad(60.0), 0.0, v) == Approx(expected).epsilon(1e-6));
  CHECK(turn_stick_feedforward(0.0, deg_to_rad(10.0), v) == Approx(0.0).margin(1e-12));
  // Capped as the bank compensation: 4 g beyond 75.52°.
  CHECK(turn_stick_feedforward(deg_to_rad(85.0), 0.0, v) ==
        Approx(-(4.0 - std::cos(deg_to_rad(85.0))) * (4.0 + 9.807 * 57.29577951 / v) /
               kPitchRateDemandPerStick_degps)
            .epsilon(1e-6));
  // In the controller: added to the PD law only when switched on.
  AltitudeGains gains{-0.004, -0.0104, 0.012};
  AltitudeControllerInput input;
  input.altitude_ref_m = 1000.0;
  input.altitude_m = 1000.0;
  input.climb_rate_ref_mps = 0.0;
  input.bank_ref_rad = deg_to_rad(60.0);
  input.tas_mps = v;
  AltitudeController plain(gains);
  CHECK(plain.step(input, kDt_s) == 0.0);
  gains.turn_stick_feedforward = true;
  AltitudeController with_feedforward(gains);
  CHECK(with_feedforward.step(input, kDt_s) == Approx(expected).epsilon(1e-6));
  input.tas_mps = 0.0;
  CHECK_THROWS_AS(with_feedforward.step(input, kDt_s), InputError);
}

TEST_CASE("gain overrides: the turn stick feed-forward switch", "[control][altitude]") {
  const ControllerGains scheduled = schedule_controller_gains(26.0, 0.7, 400.0, 35000.0);
  CHECK_FALSE(scheduled.altitude.turn_stick_feedforward);
  ControllerGainOverrides overrides;
  overrides.altitude.turn_stick_feedforward = true;
  const ControllerGains g = apply_gain_overrides(scheduled, overrides);
  CHECK(g.altitude.turn_stick_feedforward);
  CHECK(g.altitude.proportional_per_m == scheduled.altitude.proportional_per_m);
}

TEST_CASE("altitude controller: a reference without a rate is differenced", "[control][altitude]") {
  AltitudeController controller({0.0, -0.0104, 0.0});
  AltitudeControllerInput input;
  input.altitude_ref_m = 1000.0;
  input.altitude_m = 1000.0;
  CHECK(controller.step(input, kDt_s) == 0.0);  // first sample: no kick
  // The reference rises 1 m in 0.1 s: 10 m/s * -0.0104.
  input.altitude_ref_m += 1.0;
  CHECK(controller.step(input, kDt_s) == Approx(-0.104));
  controller.reset();
  input.altitude_ref_m += 10.0;
  CHECK(controller.step(input, kDt_s) == 0.0);
}

TEST_CASE("climb angle controller: PI + γ̇ through the Butterworth", "[control][climb]") {
  // Integral off so that the pre-filter demand is constant: the output is
  // then that demand times the filter's continuous step response,
  // 1 - e^(-σt)(cos ωd t + (σ/ωd) sin ωd t), σ = ωd = π√2.
  ClimbAngleController controller({-0.0791, 0.0, 0.0331});
  const ClimbAngleControllerInput input{deg_to_rad(1.0), 0.0, deg_to_rad(0.5)};
  const double demand = -0.0791 + 0.0331 * 0.5;
  const double sigma = std::sqrt(2.0) * M_PI;
  for (int k = 0; k < 120; ++k) {
    const double t = k / 60.0;
    const double response =
        1.0 - std::exp(-sigma * t) * (std::cos(sigma * t) + std::sin(sigma * t));
    REQUIRE(controller.step(input, 1.0 / 60.0) == Approx(demand * response).margin(1e-12));
  }
  CHECK(controller.unfiltered_demand() == Approx(demand));
}

TEST_CASE("climb angle controller: integrator limits and bumpless reset", "[control][climb]") {
  // No proportional or rate term: a 1° error ramps the demand at Kγi per
  // second, the stick stays inside its travel until the integral term alone
  // reaches -1, and the integrator stops at the report's limit -1/Kγi.
  const ClimbAngleGains integral_only{0.0, -0.046927, 0.0};
  ClimbAngleController ramping(integral_only);
  const ClimbAngleControllerInput one_degree_low{deg_to_rad(1.0), 0.0, 0.0};
  for (int k = 0; k < 60 * 60; ++k) {
    ramping.step(one_degree_low, 1.0 / 60.0);
  }
  CHECK(ramping.integrator_deg_s() == Approx(1.0 / 0.046927));
  CHECK(ramping.step(one_degree_low, 1.0 / 60.0) == Approx(-1.0));

  const ClimbAngleGains gains{-0.0791, -0.046927, 0.033211};
  ClimbAngleController controller(gains);
  controller.reset(0.1);
  const ClimbAngleControllerInput level{0.0, 0.0, 0.0};
  for (int k = 0; k < 60; ++k) {
    REQUIRE(controller.step(level, 1.0 / 60.0) == Approx(0.1).margin(1e-14));
  }
}

TEST_CASE("climb angle controller: conditional integration on a saturated stick",
          "[control][climb][windup]") {
  // A 30° error demands -0.0791 * 30 = -2.4 stick: the filtered stick
  // passes full aft within about 0.3 s (the Butterworth step response is
  // 42 % at 0.2 s) and the integrator is then held, instead of winding up
  // to -1/Kγi = 21.3 deg s over the next 0.7 s.
  const ClimbAngleGains gains{-0.0791, -0.046927, 0.033211};
  ClimbAngleController controller(gains);
  const ClimbAngleControllerInput far_low{deg_to_rad(30.0), 0.0, 0.0};
  for (int k = 0; k < 60; ++k) {
    controller.step(far_low, 1.0 / 60.0);
  }
  const double held = controller.integrator_deg_s();
  CHECK(held > 0.0);
  CHECK(held < 30.0 * 0.3);
  for (int k = 0; k < 6000; ++k) {
    REQUIRE(controller.step(far_low, 1.0 / 60.0) == -1.0);
  }
  CHECK(controller.integrator_deg_s() == held);
  // Against a narrower eq. 25 band the hold starts at that band's edge.
  ClimbAngleController banded(gains);
  const StickLonBounds band{-0.3, 0.64};
  for (int k = 0; k < 600; ++k) {
    REQUIRE(banded.step(far_low, 1.0 / 60.0, band) >= -0.3);
  }
  CHECK(banded.integrator_deg_s() < held);
  // An error of the other sign (unwinding) is integrated at once.
  const ClimbAngleControllerInput far_high{deg_to_rad(-30.0), 0.0, 0.0};
  const double before = banded.integrator_deg_s();
  banded.step(far_high, 1.0 / 60.0, band);
  CHECK(banded.integrator_deg_s() == Approx(before - 30.0 / 60.0));
}

TEST_CASE("bank controller: PID with lateral stick positive left", "[control][bank]") {
  const BankGains gains{-0.025, -0.0057143, -0.01};
  BankController controller(gains);
  BankControllerInput input;
  input.bank_ref_rad = deg_to_rad(10.0);
  input.bank_ref_rate_radps = 0.0;
  // 10° right of the aircraft: -0.25 - 0.0057143 * 1 = -0.2557143 (right stick).
  CHECK(controller.step(input, kDt_s) == Approx(-0.25 - 0.0057143));
  // Rolling right at 20 °/s: the error rate -20 °/s adds +0.2.
  input.bank_rate_radps = deg_to_rad(20.0);
  CHECK(controller.step(input, kDt_s) == Approx(-0.25 - 0.0114286 + 0.2));
  // Limiter at -1.
  input.bank_ref_rad = deg_to_rad(90.0);
  input.bank_rate_radps = 0.0;
  CHECK(controller.step(input, kDt_s) == -1.0);
}

TEST_CASE("bank controller: no integration while saturated deeper", "[control][bank]") {
  const BankGains gains{-0.025, -0.0057143, -0.01};
  BankController controller(gains);
  BankControllerInput input;
  input.bank_ref_rad = deg_to_rad(80.0);
  input.bank_ref_rate_radps = 0.0;
  for (int k = 0; k < 50; ++k) {
    CHECK(controller.step(input, kDt_s) == -1.0);
  }
  CHECK(controller.integrator_deg_s() == 0.0);
  // Inside the linear range it integrates again: 20° error, -0.5 - ...
  input.bank_rad = deg_to_rad(60.0);
  CHECK(controller.step(input, kDt_s) == Approx(-0.5 - 0.0057143 * 2.0));
  CHECK(controller.integrator_deg_s() == Approx(2.0));
  // The integrator limit keeps the integral term within ±1: ±175 deg s.
  CHECK(integrator_limits_for_output(-0.0057143, -1.0, 1.0).upper == Approx(1.0 / 0.0057143));
}

TEST_CASE("bank controller: integrator held outside the band when switched on", "[control][bank]") {
  BankGains gains{-0.025, -0.0057143, -0.01};
  gains.integrate_near_reference_only = true;
  BankController controller(gains);
  controller.reset(0.1);  // preloaded: I = 0.1 / Kφi = -17.5 deg s
  const double preload_deg_s = 0.1 / -0.0057143;
  BankControllerInput input;
  input.bank_ref_rate_radps = 0.0;
  // 10° of error, stick unsaturated (-0.25 + 0.1): held at the preload.
  input.bank_ref_rad = deg_to_rad(10.0);
  for (int k = 0; k < 30; ++k) {
    CHECK(controller.step(input, kDt_s) == Approx(-0.25 + 0.1));
  }
  CHECK(controller.integrator_deg_s() == Approx(preload_deg_s));
  // Just outside the band (-2.5°), either sign: still held.
  input.bank_ref_rad = 0.0;
  input.bank_rad = deg_to_rad(2.5);
  CHECK(controller.step(input, kDt_s) == Approx(0.0625 + 0.1));
  CHECK(controller.integrator_deg_s() == Approx(preload_deg_s));
  // Inside the band (1.5°) it integrates: I = -17.5 + 1.5/60 deg s.
  input.bank_rad = deg_to_rad(-1.5);
  const double integrated = preload_deg_s + 1.5 * kDt_s;
  CHECK(controller.step(input, kDt_s) == Approx(-0.0375 - 0.0057143 * integrated));
  CHECK(controller.integrator_deg_s() == Approx(integrated));
  // Switched off (the schedule's default), the same 10° error integrates.
  BankController report_pid(BankGains{-0.025, -0.0057143, -0.01});
  input.bank_ref_rad = deg_to_rad(10.0);
  input.bank_rad = 0.0;
  report_pid.step(input, kDt_s);
  CHECK(report_pid.integrator_deg_s() == Approx(10.0 * kDt_s));
  CHECK(kBankIntegrationBand_deg == 2.0);
}

TEST_CASE("gain overrides: the bank integrator band switch", "[control][bank]") {
  ControllerGains scheduled;
  scheduled.bank = {-0.025, -0.0057143, -0.01};
  CHECK_FALSE(apply_gain_overrides(scheduled, {}).bank.integrate_near_reference_only);
  ControllerGainOverrides overrides;
  overrides.bank.integrate_near_reference_only = true;
  const ControllerGains switched = apply_gain_overrides(scheduled, overrides);
  CHECK(switched.bank.integrate_near_reference_only);
  CHECK(switched.bank.integral_per_deg_s == -0.0057143);
}

TEST_CASE("velocity controller: bumpless PID through the throttle profile", "[control][velocity]") {
  VelocityController controller({0.5, 0.2, 0.0001}, 3.08215);
  VelocityControllerInput input{237.74, 237.74, 0.0, 0.0};
  for (int k = 0; k < 10; ++k) {
    CHECK(controller.step(input, 1.0 / 60.0) == Approx(3.08215));
  }
  // 2 m/s slow and decelerating 0.5 m/s²: 3.08215 + 0.5 * 2 + 0.2 * 2 * 0.1
  // + 0.0001 * 0.5 = 4.12220 demanded; the lever may move 3 in 0.1 s.
  input.tas_mps = 235.74;
  input.tas_dot_mps2 = -0.5;
  CHECK(controller.step(input, kDt_s) == Approx(4.12220));
  CHECK(controller.demand() == Approx(4.12220));
  // 3.98 m/s slow: 0.5 * 3.98 + 0.2 * (15.41075 + 0.2 + 0.398) = 5.19175,
  // in the dry/afterburner gap within 0.2 of its bottom: resolved to 5.
  input.tas_mps = 233.74 + 0.02;
  input.tas_dot_mps2 = 0.0;
  const double lever = controller.step(input, kDt_s);
  CHECK(controller.demand() > 5.0);
  CHECK(controller.demand() < 5.2);
  CHECK(lever == 5.0);
}

TEST_CASE("velocity controller: upper limit, rate limit and anti-windup", "[control][velocity]") {
  VelocityController controller({0.5, 0.2, 0.0}, 3.0, kThrottleLeverMilitary);
  VelocityControllerInput input{250.0, 230.0, 0.0, 0.0};
  // 20 m/s slow: demand 13, capped at military 5, at 30 per second.
  CHECK(controller.step(input, 1.0 / 60.0) == Approx(3.5));
  for (int k = 0; k < 600; ++k) {
    controller.step(input, 1.0 / 60.0);
  }
  CHECK(controller.lever() == 5.0);
  // Demand beyond the limit and the error pushing further: the integrator
  // stays at its preload 3 / 0.2 = 15 m.
  CHECK(controller.integrator_m() == Approx(15.0));
  // Speed reached: the demand is straight back at the preload, not wound up.
  input.tas_mps = 250.0;
  controller.step(input, 1.0 / 60.0);
  CHECK(controller.demand() == Approx(3.0));
  // Restarting above the limit: the lever runs down to it at 30 per second.
  controller.reset(7.0);
  CHECK(controller.step(input, 1.0 / 60.0) == Approx(6.5));
  CHECK(controller.integrator_m() == Approx(5.0 / 0.2));
  CHECK_THROWS_AS(VelocityController({0.5, 0.2, 0.0}, 0.5), InputError);
}

}  // namespace f111
