// The altitude controller's laws that are not the report's (issue 26,
// docs/tuning.md): the turn feed-forward's lead and the climb feed-forward,
// each checked against eq. 20 computed by hand, and each zero when off.

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/units.h"
#include "f111/control/altitude_controller.h"
#include "f111/control/normal_accel_control.h"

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

}  // namespace f111
