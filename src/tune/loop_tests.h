#pragma once

// Each tuned loop's test manoeuvres and how their flights are scored
// (docs/tuning.md, "Costs").

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "f111/tune/loop_margins.h"
#include "f111/tune/tune.h"
#include "test_flights.h"

namespace f111::tune_detail {

// What a condition offers the tests: its trim and the highest steady
// level-turn load factor it trims in.
struct TestCondition {
  std::shared_ptr<const AircraftModel> model;
  TrimSummary trim;
  std::optional<double> max_turn_g;
  // The loops' plants about the trim and about the steep bank capture's
  // steady turn (when it trims): the margins' (loop_margins.h).
  std::vector<LoopPlant> plants;
  // The steep turn's plants about the cell around the node (half-way to
  // its grid neighbours, and its mass ±15 %), for the bank loop.
  std::vector<LoopPlant> cell_plants;
};

// The bank angle of the loop tests' steep (or, if not steep, gentle)
// capture at the condition.
double bank_test_angle(const TestCondition& c, bool steep);

// The loop's metrics and cost with `gains` (all fifteen). The turbulence
// bound is the options' activity limit times `table6_activity` (no bound
// when either is 0); the margins are the options' minima.
LoopMetrics score_loop(const TestCondition& c, TunedLoop loop,
                       const std::array<double, kScheduledGainCount>& gains,
                       const TuneOptions& options, double table6_activity);

// The loop's control activity in moderate turbulence with `gains`: RMS
// rate of its control over a held test (lateral stick per s, lever per s,
// longitudinal stick per s).
double turbulence_activity(const TestCondition& c, TunedLoop loop,
                           const std::array<double, kScheduledGainCount>& gains,
                           const GainScheduleStructure& structure);

// Fig. 12 for the loop's control at the amplitude its manoeuvres use.
ReactionCurve reaction_curve(const TestCondition& c, TunedLoop loop);

}  // namespace f111::tune_detail
