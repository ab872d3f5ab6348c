// f111sim tune's core (issue 26): options checked, Fig. 12's reaction
// curves read with Table 5's Ziegler–Nichols rule, a tuned bank loop that
// removes Table 6's roll-in overshoot on this plant, and the fitted
// schedule's grid.

#include "f111/tune/tune.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "f111/common/error.h"
#include "support/model_fixture.h"

namespace f111 {

namespace {

TuneOptions one_condition(double sweep_deg, double mach, double altitude_ft) {
  TuneOptions o;
  o.sweeps_deg = {sweep_deg};
  o.machs = {mach};
  o.altitudes_ft = {altitude_ft};
  o.turbulence_activity_limit = 0.0;
  return o;
}

const LoopResult& loop_of(const ConditionResult& r, TunedLoop loop) {
  for (const LoopResult& l : r.loops) {
    if (l.loop == loop) return l;
  }
  FAIL("no such loop");
  return r.loops.front();
}

}  // namespace

TEST_CASE("tune options are checked with the reason", "[tune]") {
  std::string why;
  TuneOptions o;
  REQUIRE(o.IsValid(&why));
  CHECK(o.conditions().size() == 112);
  o.machs = {0.8, 0.6};
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why.find("machs[1] = 0.6") != std::string::npos);
  o = TuneOptions{};
  o.sweeps_deg = {10.0};
  CHECK_FALSE(o.IsValid(&why));
  o = TuneOptions{};
  o.shard_index = 3;
  o.shard_count = 3;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why.find("shard 4/3") != std::string::npos);
  o = TuneOptions{};
  o.turbulence_activity_limit = std::nan("");
  CHECK_FALSE(o.IsValid(&why));
  CHECK_THROWS_AS(tune_gains(test::shipped_database("windtunnel"), o), InputError);
}

TEST_CASE("each tuned loop's gains are three distinct schedule entries", "[tune]") {
  std::vector<std::size_t> all;
  for (const TunedLoop loop : kTunedLoops) {
    for (const std::size_t i : tuned_gain_indices(loop)) {
      CHECK(std::string(scheduled_gain_names()[i]).rfind(to_string(loop), 0) == 0);
      all.push_back(i);
    }
  }
  std::sort(all.begin(), all.end());
  CHECK(std::adjacent_find(all.begin(), all.end()) == all.end());
}

TEST_CASE("tuning the Appendix E condition removes Table 6's bank overshoot", "[tune]") {
  TuneOptions o = one_condition(26.0, 0.7, 400.0);
  o.max_evaluations = 30;
  const ConditionResult r =
      tune_condition(test::shipped_database("windtunnel"), o, o.conditions().front());
  REQUIRE(r.trimmed);
  CHECK(r.dynamic_pressure_Pa == Approx(34226.0).epsilon(1e-3));
  const LoopResult& bank = loop_of(r, TunedLoop::kBank);
  // Table 6's values at the condition (Kφi = −0.004 / M).
  CHECK(bank.table6[0] == -0.025);
  CHECK(bank.table6[1] == Approx(-0.004 / 0.7));
  // Fig. 12 on lateral stick: right stick (negative) rolls right (positive
  // φ), so Z-N's proportional gain is negative like Table 6's.
  REQUIRE(bank.reaction.valid);
  CHECK(bank.reaction.max_slope_per_s > 0.0);
  CHECK(bank.reaction.lag_s > 0.0);
  CHECK(bank.reaction.ziegler_nichols[0] < 0.0);
  CHECK(std::isnan(bank.reaction.gain));  // bank is an integrating response
  // Table 6 overshoots the captures by degrees on this plant (docs/tuning.md);
  // the tuned loop by under half a degree more than the free band.
  CHECK(bank.before.overshoot > 1.0);
  CHECK(bank.after.overshoot < 0.75);
  CHECK(bank.after.cost < 0.5 * bank.before.cost);
  CHECK_FALSE(bank.after.failed);
  // Each loop is never left costlier than the gains it started from.
  for (const LoopResult& l : r.loops) {
    CHECK(l.after.cost <= l.start.cost);
    CHECK(l.evaluations > 0);
    CHECK(l.evaluations <= o.max_evaluations);
  }
  // The velocity loop's reaction curve is a self-regulating response.
  const LoopResult& speed = loop_of(r, TunedLoop::kVelocity);
  REQUIRE(speed.reaction.valid);
  CHECK(speed.reaction.gain > 0.0);
  CHECK(speed.reaction.ziegler_nichols[0] > 0.0);
  // Table 6's speed loop keeps under 10° of phase margin here (docs/tuning.md,
  // "Margins"); the tuned one is held near the options' 30° by the margin
  // penalty (1 per 5° short), which the search trades against tracking: it
  // may stop up to one penalty scale short.
  INFO("velocity loop phase margin: Table 6 " << speed.before.phase_margin_deg << " deg, tuned "
                                              << speed.after.phase_margin_deg << " deg");
  CHECK(speed.before.phase_margin_deg < 10.0);
  CHECK(speed.after.phase_margin_deg >= o.min_phase_margin_deg - 5.0);
  // All five loops, the α and γ loops on their own step tests: a pull on
  // the stick raises α (a self-regulating response, negative gain per
  // stick) and tilts γ (integrating).
  REQUIRE(r.loops.size() == kTunedLoops.size());
  const LoopResult& alpha = loop_of(r, TunedLoop::kAlpha);
  REQUIRE(alpha.reaction.valid);
  CHECK(alpha.reaction.gain < 0.0);
  CHECK(alpha.after.tracking_error <= alpha.before.tracking_error);
  CHECK(std::isnan(alpha.after.gain_margin_db));  // not analysed (loop_margins.h)
  const LoopResult& climb = loop_of(r, TunedLoop::kClimbAngle);
  REQUIRE(climb.reaction.valid);
  CHECK(std::isnan(climb.reaction.gain));
  CHECK(climb.after.cost < climb.before.cost);
  CHECK_FALSE(climb.after.failed);
}

TEST_CASE("the fitted schedule fills untrimmed nodes and smooths across the grid", "[tune]") {
  TuneOptions o = one_condition(26.0, 0.6, 400.0);
  o.machs = {0.6, 0.7, 0.8};
  o.smoothing = 0.0;
  std::vector<ConditionResult> results;
  for (const TuneCondition& c : o.conditions()) {
    ConditionResult r;
    r.condition = c;
    r.trimmed = c.mach != 0.8;
    r.gains.fill(c.mach);
    results.push_back(r);
  }
  const GainSchedule s = fit_gain_schedule(o, results);
  REQUIRE(s.IsValid(nullptr));
  CHECK(s.form == GainScheduleForm::kGrid);
  CHECK(s.plant == "windtunnel");
  CHECK(s.structure.turn_stick_feedforward);
  // One-value axes are left out: the tables are over Mach alone.
  REQUIRE(s.gains[0].dimensions() == 1);
  CHECK(s.gains[0].axes()[0].kind == AxisKind::kMach);
  const auto data = s.gains[0].data();
  CHECK(data[0] == 0.6);
  CHECK(data[1] == 0.7);
  CHECK(data[2] == 0.7);  // M 0.8 did not trim: its nearest trimmed node's gains
  o.smoothing = 0.5;
  const GainSchedule smoothed = fit_gain_schedule(o, results);
  CHECK(smoothed.gains[3].data()[0] == Approx(0.5 * 0.6 + 0.5 * 0.7));
  CHECK(smoothed.gains[3].data()[1] == Approx(0.5 * 0.7 + 0.5 * 0.5 * (0.6 + 0.7)));
  for (ConditionResult& r : results) r.trimmed = false;
  CHECK_THROWS_AS(fit_gain_schedule(o, results), InputError);
}

}  // namespace f111

namespace f111 {

namespace {

// The shipped wind-tunnel database with the roll power of the ailerons and
// spoilers (Clδa, Dlδs) cut by 40 %: a plant Table 6 was never tuned on.
std::shared_ptr<const AircraftDatabase> weak_roll_database() {
  const AircraftDatabase& shipped = *test::shipped_database("windtunnel");
  TableSet aero(shipped.aerodynamics().source());
  aero.set_variant("windtunnel_weak_roll");
  aero.set_description(shipped.aerodynamics().description());
  aero.set_provenance(shipped.aerodynamics().provenance());
  aero.set_metadata_json(shipped.aerodynamics().metadata_json());
  for (const auto& [name, table] : shipped.aerodynamics().tables()) {
    if (name == "Cldeltaa" || name == "Dldeltas") {
      std::vector<double> data(table.data().begin(), table.data().end());
      for (double& x : data) x *= 0.6;
      aero.add(Table(name, table.units(), table.axes(), std::move(data), table.description()));
    } else {
      aero.add(table);
    }
  }
  return std::make_shared<const AircraftDatabase>(std::move(aero), shipped.propulsion(),
                                                  shipped.mass_properties());
}

}  // namespace

TEST_CASE("tuning a plant with 40 % less roll power meets the bank targets Table 6 misses",
          "[tune]") {
  // Λ 45°, M 0.6, 10 000 ft: a mid-envelope condition of the held-out kind.
  // 80 evaluations: at the default 40 the held bank keeps a 0.56° standard
  // deviation on this plant (docs/tuning.md).
  TuneOptions o = one_condition(45.0, 0.6, 10000.0);
  o.max_evaluations = 80;
  const ConditionResult r = tune_condition(weak_roll_database(), o, o.conditions().front());
  REQUIRE(r.trimmed);
  const LoopResult& bank = loop_of(r, TunedLoop::kBank);
  INFO("Table 6 overshoot " << bank.before.overshoot << " deg, tuned " << bank.after.overshoot
                            << " deg; held std " << bank.after.held_std << " deg");
  CHECK(bank.before.overshoot > 2.0);  // issue 26's bank target, missed by Table 6
  CHECK(bank.after.overshoot <= 2.0);
  CHECK(bank.after.held_std <= 0.5);  // no limit cycle in the held bank
  CHECK_FALSE(bank.after.failed);
  // Tuned for this plant, not the shipped one: the gains differ.
  const ConditionResult shipped =
      tune_condition(test::shipped_database("windtunnel"), o, o.conditions().front());
  CHECK(bank.tuned != loop_of(shipped, TunedLoop::kBank).tuned);
}

}  // namespace f111
