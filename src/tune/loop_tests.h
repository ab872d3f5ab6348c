#pragma once

// Each tuned loop's test manoeuvres and how their flights are scored
// (docs/tuning.md, "Costs").

#include <array>
#include <memory>
#include <optional>

#include "f111/tune/tune.h"
#include "test_flights.h"

namespace f111::tune_detail {

// What a condition offers the tests: its trim and the highest steady
// level-turn load factor it trims in.
struct TestCondition {
  std::shared_ptr<const AircraftModel> model;
  TrimSummary trim;
  std::optional<double> max_turn_g;
};

// The loop's metrics and cost with `gains` (all fifteen). The turbulence
// bound is `activity_limit` times `table6_activity` (no bound when either
// is 0).
LoopMetrics score_loop(const TestCondition& c, TunedLoop loop,
                       const std::array<double, kScheduledGainCount>& gains,
                       const GainScheduleStructure& structure, double table6_activity,
                       double activity_limit);

// The loop's control activity in moderate turbulence with `gains`: RMS
// rate of its control over a held test (lateral stick per s, lever per s,
// longitudinal stick per s).
double turbulence_activity(const TestCondition& c, TunedLoop loop,
                           const std::array<double, kScheduledGainCount>& gains,
                           const GainScheduleStructure& structure);

// Fig. 12 for the loop's control at the amplitude its manoeuvres use.
ReactionCurve reaction_curve(const TestCondition& c, TunedLoop loop);

}  // namespace f111::tune_detail
