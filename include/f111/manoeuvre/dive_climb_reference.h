#pragma once

// The climb-angle reference of the dive and climb (report §4.8, eqs.
// 42–46): a sequence of steps in γ̃_ref (to γ_max, γ_min or level) through a
// critically damped filter whose ωn is set for each segment by eq. 43 or 44,
// each segment after the first started when the altitude comes within
// Δh_rec (eqs. 45, 46) of the bound the previous one is flying to.

#include <vector>

#include "f111/manoeuvre/reference_filters.h"
#include "f111/manoeuvre/specs.h"

namespace f111 {

struct DiveClimbPlan {
  DiveClimbSequence sequence = DiveClimbSequence::kClimbDive;
  double gamma_min_rad = 0.0;  // dive angle (< 0), if the sequence dives
  double gamma_max_rad = 0.0;  // climb angle (> 0), if it climbs
  double altitude_min_m = 0.0;
  double altitude_max_m = 0.0;
  double normal_accel_max_g = 4.0;
  double normal_accel_min_g = 0.0;
  double k_an = kDefaultNormalAccelFactor;
  double delay_s = 0.0;  // the first segment starts here
};

// One segment: fly to `target_rad`; the next begins once the altitude is
// past `switch_altitude_m` less (climb) or plus (dive) Δh_rec.
struct DiveClimbSegment {
  double target_rad = 0.0;
  enum class Until { kAltitudeAbove, kAltitudeBelow, kEnd } until = Until::kEnd;
  double bound_altitude_m = 0.0;  // h_max or h_min
};

// The segments of a plan, e.g. climb_dive: γ_max until h_max, γ_min until
// h_min, level.
std::vector<DiveClimbSegment> dive_climb_segments(const DiveClimbPlan& plan);

class DiveClimbReference {
 public:
  // The reference starts at rest at the aircraft's γ.
  DiveClimbReference(const DiveClimbPlan& plan, double start_gamma_rad);

  // γ_ref and its rate at time_s; the segment switch evaluated first.
  ReferenceSample step(double time_s, double dt_s, double altitude_m, double tas_mps);

  // -1 before the first segment, then the index into segments().
  int segment_index() const { return segment_; }
  const std::vector<DiveClimbSegment>& segments() const { return segments_; }
  double natural_frequency_radps() const { return filter_.natural_frequency_radps(); }
  // Δh_rec of the last switch test (m).
  double recovery_altitude_m() const { return recovery_altitude_m_; }

 private:
  void enter_segment(int index, double tas_mps);

  DiveClimbPlan plan_;
  std::vector<DiveClimbSegment> segments_;
  CriticallyDampedFilter filter_;
  double start_gamma_rad_;
  int segment_ = -1;
  double recovery_altitude_m_ = 0.0;
};

}  // namespace f111
