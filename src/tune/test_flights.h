#pragma once

// The tuner's test flights (docs/tuning.md): each loop's manoeuvres flown
// from the trim at a condition with a candidate set of gains, through the
// library's Flight, and the time histories the metrics read.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "f111/control/gain_schedule.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"
#include "f111/tune/tune.h"

namespace f111::tune_detail {

// One sample of a test flight, SI and degrees as the metrics use them.
struct Trace {
  std::vector<double> t_s, phi_deg, phi_ref_deg, an_g, an_ref_g, tas_mps, tas_ref_mps, h_ft,
      h_ref_ft, alpha_deg, alpha_ref_deg, gamma_deg, gamma_ref_deg, stick_lat, throttle, stick_lon;
};

struct TestFlight {
  Trace trace;
  bool completed = false;
};

// The schedule of fifteen constant gains with the tuned structure.
std::shared_ptr<const GainSchedule> constant_schedule(
    const std::array<double, kScheduledGainCount>& gains, const GainScheduleStructure& structure);

// Flies `spec` from the trim with the gains, in still air or in moderate
// Dryden turbulence (MIL-F-8785C, fixed seed).
TestFlight fly_test(const std::shared_ptr<const AircraftModel>& model, const TrimSummary& trim,
                    const ManoeuvreSpec& spec, const std::shared_ptr<const GainSchedule>& gains,
                    bool turbulent);

// The same with the pilot's controls held at the trim's but one, stepped by
// `step` at t = 1 s and held for `duration_s` (Fig. 12's open-loop test).
enum class StepInput { kStickLat, kThrottle, kStickLon };
TestFlight fly_open_loop_step(const std::shared_ptr<const AircraftModel>& model,
                              const TrimSummary& trim, StepInput input, double step,
                              double duration_s);

// The highest level-turn load factor of {4, 3.5, 3, 2.5, 2, 1.5} the aircraft
// trims in at the condition (a steady turn at that N converges); nothing if
// not even 1.5.
std::optional<double> feasible_turn_load_factor(const AircraftModel& model,
                                                const TrimCondition& level);

}  // namespace f111::tune_detail
