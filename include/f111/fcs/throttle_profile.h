#pragma once

#include <array>

#include "f111/fcs/pilot_inputs.h"

// The throttle profile (§2.2.5, §3.2.5): every throttle lever demand, from
// the velocity controller or a scripted input, is turned into the lever
// position u1 the engine lag (C46) receives, in three steps:
//  1. clamp to [1, upper limit] (15, or a user limit such as 5 = military);
//  2. resolve a demand between two afterburner zones into one of them, the
//     lower if it exceeds the lower zone's top by 0.2 or less, else the
//     upper (7.2 -> 7, 7.3 -> 8: the report's 20 %/80 % rule);
//  3. limit the lever rate to 30 per second (the report's "full scale in
//     0.5 s"; strictly 1 to 15 takes 14/30 s).
// The report does not fix the order of steps 2 and 3; resolving first means
// the rate limit acts on a valid target, and only the lever's travel towards
// it crosses a gap.

namespace f111 {

// Lever rate limit: full travel in about half a second (§2.2.5).
inline constexpr double kThrottleRateLimit_perS = 30.0;

// Tops of the zones below each gap between lever zones. The valid zones are
// [1,5] (dry), [6,7], [8,9], [10,11], [12,13], [14,15] (five afterburner
// rings); the gaps are the open intervals (u, u + 1) for u listed here.
inline constexpr std::array<double, 5> kAfterburnerGapLowerEdges = {5.0, 7.0, 9.0, 11.0, 13.0};

// A demand this far or less above the lower zone's top goes down (20 % of
// the unit gap), anything further goes up.
inline constexpr double kAfterburnerGapResolveDown = 0.2;

// Slack on that comparison: 7.2 - 7 is 0.2000000000000002 in binary floating
// point, and 7.2 must resolve to 7.
inline constexpr double kAfterburnerGapTolerance = 1e-9;

// Step 2 alone: a lever position in a gap moved to its zone; others as is.
double resolve_afterburner_gap(double lever);

// The upper limit actually used: a user limit inside a gap is lowered to the
// top of the zone below it, so that step 2 can never resolve above it.
// Throws InputError unless 1 <= upper_limit <= 15.
double effective_throttle_upper_limit(double upper_limit);

// One step of the profile as a pure function: the output after dt_s given
// the previous output. Throws InputError for a bad limit or dt_s <= 0 and
// ComputationError for a non-finite demand.
double throttle_profile_step(double demand, double previous_output, double dt_s,
                             double upper_limit = kThrottleLeverMax);

// The profile with its one state, the last output u1.
class ThrottleProfile {
 public:
  // Throws InputError unless initial_lever is in [1, 15] and the limit valid.
  explicit ThrottleProfile(double initial_lever, double upper_limit = kThrottleLeverMax);

  // Takes the demand for the coming step of length dt_s and returns u1.
  double step(double demand, double dt_s);

  // Restarts from a lever position (e.g. the trimmed throttle).
  void reset(double lever);

  double output() const { return output_; }
  double upper_limit() const { return upper_limit_; }

 private:
  double upper_limit_;
  double output_;
};

}  // namespace f111
