// The altitude and velocity controllers' laws that are not the report's
// (issue 26, docs/tuning.md): the turn feed-forward's lead and the climb
// feed-forward, each checked against eq. 20 computed by hand, and each zero
// when off; the climb-angle reference; the velocity controller's lever
// feed-forward.

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/units.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/normal_accel_control.h"
#include "f111/control/velocity_controller.h"

namespace f111 {

namespace {

constexpr double kDt_s = 1.0 / 60.0;
constexpr double kTas_mps = 237.7;

// Eq. 20 by hand: δlon = −((a_n − cos γ cos φ)/75)(4 + g rd/V).
double eq20(double an_g, double gamma_rad, double bank_rad, double tas_mps) {
  return -((an_g - std::cos(gamma_rad) * std::cos(bank_rad)) / 75.0) *
         (4.0 + 9.807 * 57.29577951308232 / tas_mps);
}

AltitudeControllerInput level(double bank_ref_rad) {
  AltitudeControllerInput in;
  in.altitude_ref_m = 1000.0;
  in.altitude_m = 1000.0;
  in.climb_rate_ref_mps = 0.0;
  in.bank_ref_rad = bank_ref_rad;
  in.tas_mps = kTas_mps;
  return in;
}

}  // namespace

TEST_CASE("the turn feed-forward leads the reference bank by t_lead", "[control][altitude]") {
  AltitudeGains gains{0.0, 0.0, 0.0};
  gains.turn_stick_feedforward = true;
  gains.turn_feedforward_lead_s = 0.6;
  AltitudeController led(gains);
  gains.turn_feedforward_lead_s = 0.0;
  AltitudeController unled(gains);
  // φ_ref ramps at 20°/s from 30°: the lead reads 0.6 s ahead, 12° more.
  const double rate_radps = deg_to_rad(20.0);
  double bank = deg_to_rad(30.0);
  // The first sample after a reset has no rate: no lead.
  CHECK(led.step(level(bank), kDt_s) == Approx(unled.step(level(bank), kDt_s)).epsilon(1e-12));
  for (int k = 0; k < 5; ++k) {
    bank += rate_radps * kDt_s;
    const double stick = led.step(level(bank), kDt_s);
    const double ahead = bank + 0.6 * rate_radps;
    CHECK(stick == Approx(eq20(1.0 / std::cos(ahead), 0.0, ahead, kTas_mps)).epsilon(1e-9));
    CHECK(unled.step(level(bank), kDt_s) ==
          Approx(eq20(1.0 / std::cos(bank), 0.0, bank, kTas_mps)).epsilon(1e-9));
  }
  // A held reference: the lead adds nothing.
  led.step(level(bank), kDt_s);
  CHECK(led.step(level(bank), kDt_s) ==
        Approx(eq20(1.0 / std::cos(bank), 0.0, bank, kTas_mps)).epsilon(1e-9));
}

TEST_CASE("the climb feed-forward pulls for the reference's acceleration", "[control][altitude]") {
  AltitudeGains gains{0.0, 0.0, 0.0};
  AltitudeController off(gains);
  gains.climb_feedforward = true;
  AltitudeController on(gains);
  // ḣ_ref rises by 0.5 m/s a step: ḧ_ref = 30 m/s², about 3.06 g of pull.
  AltitudeControllerInput in = level(0.0);
  in.climb_angle_rad = deg_to_rad(5.0);
  CHECK(on.step(in, kDt_s) == 0.0);  // first sample: no acceleration known
  for (int k = 1; k <= 3; ++k) {
    in.climb_rate_ref_mps = 0.5 * k;
    const double accel_g = (0.5 / kDt_s) / 9.807;
    const double level_g = std::cos(in.climb_angle_rad);
    CHECK(on.step(in, kDt_s) ==
          Approx(eq20(level_g + accel_g, in.climb_angle_rad, 0.0, kTas_mps)).epsilon(1e-9));
    CHECK(off.step(in, kDt_s) == 0.0);
  }
  // A constant climb rate asks no acceleration.
  on.step(in, kDt_s);
  CHECK(on.step(in, kDt_s) == Approx(0.0).margin(1e-15));
  // Pushing over: a falling ḣ_ref gives forward stick.
  in.climb_rate_ref_mps = *in.climb_rate_ref_mps - 0.2;
  CHECK(on.step(in, kDt_s) > 0.0);
  on.reset();
  CHECK(on.step(in, kDt_s) == 0.0);
}

TEST_CASE("the reference climb angle is asin(climb rate / V), clamped", "[control][altitude]") {
  CHECK(reference_climb_angle_rad(0.0, kTas_mps) == 0.0);
  CHECK(reference_climb_angle_rad(20.0, 200.0) == Approx(std::asin(0.1)).epsilon(1e-15));
  CHECK(reference_climb_angle_rad(-20.0, 200.0) == Approx(-std::asin(0.1)).epsilon(1e-15));
  CHECK(reference_climb_angle_rad(500.0, 200.0) == Approx(std::asin(1.0)).epsilon(1e-15));
  CHECK(reference_climb_angle_rad(-500.0, 200.0) == Approx(-std::asin(1.0)).epsilon(1e-15));
  CHECK(reference_climb_angle_rad(10.0, 0.0) == 0.0);
}

TEST_CASE("the climb-angle reference removes the altitude error a steady climb needs",
          "[control][altitude]") {
  // Table 6's high-q̄ gains: the report's Khγ γ asks for stick in a steady
  // climb at the reference's rate, which only an altitude error of
  // Khγ γ / Khp can cancel; on γ − γ_ref it asks for none.
  AltitudeGains gains{kTable6AltitudeProportional_per_m, kTable6AltitudeDerivative_per_mps,
                      kTable6AltitudeClimbAngle_per_deg};
  AltitudeController report(gains);
  gains.climb_angle_reference = true;
  AltitudeController referenced(gains);
  const double gamma_rad = deg_to_rad(10.0);
  AltitudeControllerInput in = level(0.0);
  in.climb_angle_rad = gamma_rad;
  in.climb_rate_ref_mps = kTas_mps * std::sin(gamma_rad);
  in.climb_rate_mps = *in.climb_rate_ref_mps;
  CHECK(referenced.step(in, kDt_s) == Approx(0.0).margin(1e-15));
  CHECK(report.step(in, kDt_s) == Approx(kTable6AltitudeClimbAngle_per_deg * 10.0).epsilon(1e-12));
  // The error that balances the report's γ term: about 9.1 ft per degree.
  const double balancing_error_m =
      -kTable6AltitudeClimbAngle_per_deg * 10.0 / kTable6AltitudeProportional_per_m;
  in.altitude_ref_m += balancing_error_m;
  CHECK(report.step(in, kDt_s) == Approx(0.0).margin(1e-12));
  CHECK(m_to_ft(balancing_error_m) / 10.0 == Approx(9.84).margin(0.01));
  // Still a damping term: γ above the reference's pushes.
  in.altitude_ref_m -= balancing_error_m;
  in.climb_angle_rad = gamma_rad + deg_to_rad(1.0);
  CHECK(referenced.step(in, kDt_s) ==
        Approx(kTable6AltitudeClimbAngle_per_deg * 1.0).epsilon(1e-9));
}

TEST_CASE("the velocity controller adds the lever feed-forward to its demand",
          "[control][velocity]") {
  const VelocityGains gains{0.5, 0.2, 1.0};
  VelocityController plain(gains, 3.0);
  VelocityController fed(gains, 3.0);
  VelocityControllerInput in{240.0, 239.0, 0.1, 0.0};
  plain.step(in, kDt_s);
  VelocityControllerInput with = in;
  with.lever_feedforward = 0.75;
  fed.step(with, kDt_s);
  CHECK(fed.demand() == Approx(plain.demand() + 0.75).epsilon(1e-14));
  // A feed-forward that drives the demand past idle holds the integrator
  // (anti-windup sees the whole demand); without it the integrator runs.
  VelocityControllerInput fast{239.9, 240.0, 0.0, 0.0};
  VelocityController integrating(gains, 3.0);
  const double start = integrating.integrator_m();
  integrating.step(fast, kDt_s);
  CHECK(integrating.integrator_m() < start);
  fast.lever_feedforward = -5.0;
  VelocityController held(gains, 3.0);
  held.step(fast, kDt_s);
  CHECK(held.integrator_m() == start);
  CHECK(held.demand() < kThrottleLeverMin);
}

}  // namespace f111
