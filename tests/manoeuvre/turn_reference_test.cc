// The turn references flown by an ideal aircraft whose bank follows the
// reference exactly and whose track turns at (g/V) tan φ: the report's
// heading prediction (eq. 32) and closure (eq. 35) then have closed-form
// consequences.

#include "f111/manoeuvre/turn_reference.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/manoeuvre/manoeuvre_design.h"

namespace f111 {
namespace {

constexpr double kDt_s = 1.0 / 60.0;

struct IdealTurn {
  double final_heading_change_deg = 0.0;
  double roll_out_start_s = -1.0;
  double heading_change_at_roll_out_deg = 0.0;
  double max_bank_deg = 0.0;
  double mean_bank_mid_turn_deg = 0.0;  // over the middle of the steady turn
  double final_heading_ref_deg = 0.0;
};

// The ideal aircraft banks to the reference at once, or (with
// roll_lag_radps > 0) through a critically damped lag of that ωn, a stand-in
// for the real aircraft's roll and g onset.
IdealTurn fly_ideal(const TurnReferenceSpec& spec, double tas_mps, double begin_s,
                    double duration_s, double roll_lag_radps = 0.0) {
  CriticallyDampedFilter roll(roll_lag_radps > 0.0 ? roll_lag_radps : 1.0);
  roll.reset(0.0);
  const double psi0 = deg_to_rad(350.0) - 2.0 * std::numbers::pi;  // wraps past north
  TurnReference reference(spec, 0.0, psi0);
  reference.begin(begin_s);
  double psi = psi0;
  double bank = 0.0;
  IdealTurn result;
  double bank_sum = 0.0;
  int bank_samples = 0;
  for (int k = 0; k * kDt_s < duration_s; ++k) {
    const double t = k * kDt_s;
    const double wrapped = std::remainder(psi, 2.0 * std::numbers::pi);
    const TurnReferenceOutput out = reference.step(t, kDt_s, {wrapped, bank, tas_mps});
    if (out.rolling_out && result.roll_out_start_s < 0.0) {
      result.roll_out_start_s = t;
      result.heading_change_at_roll_out_deg = rad_to_deg(spec.direction * (psi - psi0));
    }
    if (!out.rolling_out && t > begin_s + 6.0) {
      bank_sum += rad_to_deg(std::abs(bank));
      ++bank_samples;
    }
    if (out.heading_rad) {
      result.final_heading_ref_deg = rad_to_deg(
          spec.direction * std::remainder(*out.heading_rad - psi0, 2.0 * std::numbers::pi));
    }
    bank = roll_lag_radps > 0.0 ? roll.step(out.bank_rad, kDt_s).value : out.bank_rad;
    result.max_bank_deg = std::max(result.max_bank_deg, rad_to_deg(std::abs(bank)));
    psi += coordinated_turn_rate_radps(bank, tas_mps) * kDt_s;
  }
  result.final_heading_change_deg = rad_to_deg(spec.direction * (psi - psi0));
  result.mean_bank_mid_turn_deg = bank_samples ? bank_sum / bank_samples : 0.0;
  return result;
}

TEST_CASE("duration-ended turn: the bank reference is eq. 29's step up and step down",
          "[manoeuvre]") {
  TurnReferenceSpec spec;
  spec.direction = -1.0;
  spec.bank_ss_rad = level_turn_bank_rad(3.0);
  spec.bank_duration_s = 18.0;
  TurnReference reference(spec, 0.0, 0.0);
  reference.begin(2.0);
  const double wn = 1.5;
  for (int k = 0; k * kDt_s < 30.0; ++k) {
    const double t = k * kDt_s;
    const TurnReferenceOutput out = reference.step(t, kDt_s, {0.0, 0.0, 237.7});
    // The square wave switches on the first sample at or after 2 s and 20 s,
    // and eq. 30 answers one sample later.
    const double t_on = 2.0 + kDt_s;
    const double t_off = 20.0 + kDt_s;
    auto s = [wn](double tau) {
      return tau <= 0.0 ? 0.0 : 1.0 - (1.0 + wn * tau) * std::exp(-wn * tau);
    };
    const double expected = -spec.bank_ss_rad * (s(t - t_on + kDt_s) - s(t - t_off + kDt_s));
    REQUIRE(out.bank_rad == Approx(expected).margin(2e-4));
    CHECK_FALSE(out.heading_rad);
    CHECK(out.bank_rate_radps.has_value());
  }
}

TEST_CASE("heading-ended 4 g turn: the roll-out starts ψ_rec short and eq. 35 ends on the heading",
          "[manoeuvre]") {
  for (HeadingIntegrand integrand :
       {HeadingIntegrand::kFilteredBank, HeadingIntegrand::kPreliminaryBank,
        HeadingIntegrand::kAircraftBank}) {
    for (double direction : {1.0, -1.0}) {
      TurnReferenceSpec spec;
      spec.direction = direction;
      spec.bank_ss_rad = level_turn_bank_rad(4.0);
      spec.heading_change_rad = deg_to_rad(90.0);
      spec.integrand = integrand;
      const double v = 271.0;
      const IdealTurn turn = fly_ideal(spec, v, 3.0, 40.0);
      INFO("integrand " << static_cast<int>(integrand) << " direction " << direction);
      CHECK(turn.final_heading_change_deg == Approx(90.0).margin(0.3));
      CHECK(turn.final_heading_ref_deg == Approx(90.0).margin(1e-6));
      // The trigger of eq. 31, ψ(t) >= ψ̂ - ψ_rec, on the aircraft's heading.
      const double psi_rec_deg = rad_to_deg(roll_out_heading_change_rad(spec.bank_ss_rad, v, 1.5));
      const double step_deg = rad_to_deg(coordinated_turn_rate_radps(deg_to_rad(84.0), v)) * kDt_s;
      CHECK(turn.heading_change_at_roll_out_deg >= 90.0 - psi_rec_deg);
      CHECK(turn.heading_change_at_roll_out_deg < 90.0 - psi_rec_deg + step_deg);
      CHECK(turn.max_bank_deg < rad_to_deg(spec.bank_ss_rad) + 9.0);
    }
  }
}

TEST_CASE("eq. 31's integrand decides the steady bank of a lagging aircraft", "[manoeuvre]") {
  // An aircraft whose bank lags the reference like eq. 29's own filter.
  TurnReferenceSpec spec;
  spec.direction = 1.0;
  spec.bank_ss_rad = level_turn_bank_rad(4.0);
  spec.heading_change_rad = deg_to_rad(90.0);
  const double bank_ss_deg = rad_to_deg(spec.bank_ss_rad);
  spec.integrand = HeadingIntegrand::kFilteredBank;
  const IdealTurn filtered = fly_ideal(spec, 271.0, 3.0, 80.0, 1.5);
  spec.integrand = HeadingIntegrand::kPreliminaryBank;
  const IdealTurn preliminary = fly_ideal(spec, 271.0, 3.0, 80.0, 1.5);
  spec.integrand = HeadingIntegrand::kAircraftBank;
  const IdealTurn aircraft = fly_ideal(spec, 271.0, 3.0, 80.0, 1.5);
  WARN("lagging aircraft, 4 g: mean steady bank / max bank / end heading: filtered "
       << filtered.mean_bank_mid_turn_deg << " / " << filtered.max_bank_deg << " / "
       << filtered.final_heading_change_deg << ", preliminary "
       << preliminary.mean_bank_mid_turn_deg << " / " << preliminary.max_bank_deg << " / "
       << preliminary.final_heading_change_deg << ", aircraft " << aircraft.mean_bank_mid_turn_deg
       << " / " << aircraft.max_bank_deg << " / " << aircraft.final_heading_change_deg);
  // Eq. 29 then eq. 33 on the integral of the bank reference delays ψ_ref
  // as much as the aircraft's heading: the turn is flown at φ_ss.
  CHECK(filtered.mean_bank_mid_turn_deg == Approx(bank_ss_deg).margin(1.5));
  CHECK(filtered.max_bank_deg < bank_ss_deg + 3.0);
  // The square wave's ramp leads the aircraft: eq. 35 over-banks it.
  CHECK(preliminary.max_bank_deg > bank_ss_deg + 3.0);
  // The aircraft's own bank, filtered, lags the aircraft: it under-banks.
  CHECK(aircraft.mean_bank_mid_turn_deg < bank_ss_deg - 5.0);
  for (const IdealTurn* t : {&filtered, &preliminary, &aircraft}) {
    CHECK(t->final_heading_change_deg == Approx(90.0).margin(0.5));
  }
}

TEST_CASE("hook turn: 90° one way, then 270° back, then wings level", "[manoeuvre]") {
  const double v = 203.35;
  const double bank = level_turn_bank_rad(2.0);
  HookTurnReference reference(-1.0, bank, 0.0, 0.0, 10.0);
  double psi = 0.0;
  double phi = 0.0;
  int stage = 0;
  double heading_at_reversal = 0.0;
  double heading_at_level = 0.0;
  for (int k = 0; k * kDt_s < 140.0; ++k) {
    const double t = k * kDt_s;
    const ReferenceSample out =
        reference.step(t, kDt_s, std::remainder(psi, 2.0 * std::numbers::pi));
    if (reference.stage() != stage) {
      stage = reference.stage();
      if (stage == 2) heading_at_reversal = rad_to_deg(psi);
      if (stage == 3) heading_at_level = rad_to_deg(psi);
    }
    phi = out.value;
    psi += coordinated_turn_rate_radps(phi, v) * kDt_s;
  }
  CHECK(stage == 3);
  const double step_deg = rad_to_deg(coordinated_turn_rate_radps(bank, v)) * kDt_s;
  CHECK(heading_at_reversal == Approx(-90.0).margin(step_deg));
  CHECK(heading_at_level == Approx(180.0).margin(step_deg));
  // No anticipation: the roll-out adds eq. 32's ψ_rec beyond the reversal.
  const double psi_rec = rad_to_deg(roll_out_heading_change_rad(bank, v, 1.5));
  CHECK(rad_to_deg(psi) == Approx(180.0 + psi_rec).margin(0.1));
}

TEST_CASE("heading tracker unwraps across north", "[manoeuvre]") {
  HeadingTracker tracker;
  tracker.reset(deg_to_rad(350.0));
  tracker.update(deg_to_rad(355.0));
  tracker.update(deg_to_rad(2.0));
  CHECK(rad_to_deg(tracker.change_rad()) == Approx(12.0));
  tracker.update(deg_to_rad(-20.0));
  CHECK(rad_to_deg(tracker.change_rad()) == Approx(-10.0));
}

TEST_CASE("turn reference rejects bad specs", "[manoeuvre]") {
  TurnReferenceSpec spec;
  spec.bank_ss_rad = 0.5;
  CHECK_THROWS_AS(TurnReference(spec, 0.0, 0.0), InputError);  // no termination
  spec.bank_duration_s = 10.0;
  spec.heading_change_rad = 1.0;
  CHECK_THROWS_AS(TurnReference(spec, 0.0, 0.0), InputError);  // two
  spec.heading_change_rad.reset();
  spec.bank_ss_rad = 2.0;
  CHECK_THROWS_AS(TurnReference(spec, 0.0, 0.0), InputError);
}

}  // namespace
}  // namespace f111
