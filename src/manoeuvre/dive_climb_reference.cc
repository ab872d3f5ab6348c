#include "f111/manoeuvre/dive_climb_reference.h"

#include <cmath>

#include "f111/manoeuvre/manoeuvre_design.h"

namespace f111 {
namespace {

// The filter's ωn before the first segment sets it (the reference is then
// at rest and ωn does not matter).
constexpr double kIdleNaturalFrequency_radps = 1.0;

// Below this change of γ a segment keeps the previous ωn (eqs. 43, 44
// divide by the change).
constexpr double kNegligibleGammaChange_rad = 1e-6;

DiveClimbSegment climb_segment(const DiveClimbPlan& plan) {
  return {plan.gamma_max_rad, DiveClimbSegment::Until::kAltitudeAbove, plan.altitude_max_m};
}

DiveClimbSegment dive_segment(const DiveClimbPlan& plan) {
  return {plan.gamma_min_rad, DiveClimbSegment::Until::kAltitudeBelow, plan.altitude_min_m};
}

}  // namespace

std::vector<DiveClimbSegment> dive_climb_segments(const DiveClimbPlan& plan) {
  const DiveClimbSegment level{0.0, DiveClimbSegment::Until::kEnd, 0.0};
  switch (plan.sequence) {
    case DiveClimbSequence::kDive:
      return {dive_segment(plan), level};
    case DiveClimbSequence::kClimb:
      return {climb_segment(plan), level};
    case DiveClimbSequence::kDiveClimb:
      return {dive_segment(plan), climb_segment(plan), level};
    case DiveClimbSequence::kClimbDive:
      break;
  }
  return {climb_segment(plan), dive_segment(plan), level};
}

DiveClimbReference::DiveClimbReference(const DiveClimbPlan& plan, double start_gamma_rad)
    : plan_(plan),
      segments_(dive_climb_segments(plan)),
      filter_(kIdleNaturalFrequency_radps),
      start_gamma_rad_(start_gamma_rad) {
  filter_.reset(start_gamma_rad);
}

void DiveClimbReference::enter_segment(int index, double tas_mps) {
  segment_ = index;
  const double target = segments_[static_cast<std::size_t>(index)].target_rad;
  const double from = filter_.output();
  if (std::abs(target - from) < kNegligibleGammaChange_rad) return;
  // Eq. 43 for an increase of γ (pull-up, a_n,max), eq. 44 for a decrease.
  const double limit_g = target > from ? plan_.normal_accel_max_g : plan_.normal_accel_min_g;
  filter_.set_natural_frequency(
      climb_angle_filter_frequency_radps(plan_.k_an, limit_g, tas_mps, target, from));
}

ReferenceSample DiveClimbReference::step(double time_s, double dt_s, double altitude_m,
                                         double tas_mps) {
  if (segment_ < 0 && time_s >= plan_.delay_s) enter_segment(0, tas_mps);
  if (segment_ >= 0) {
    const DiveClimbSegment& current = segments_[static_cast<std::size_t>(segment_)];
    // Eqs. 45, 46: start the next segment Δh_rec before the bound, the
    // altitude the arc back through level flight will still gain or lose.
    if (current.until == DiveClimbSegment::Until::kAltitudeAbove) {
      recovery_altitude_m_ =
          recovery_altitude_change_m(tas_mps, filter_.output(), plan_.normal_accel_min_g);
      if (altitude_m >= current.bound_altitude_m - recovery_altitude_m_) {
        enter_segment(segment_ + 1, tas_mps);
      }
    } else if (current.until == DiveClimbSegment::Until::kAltitudeBelow) {
      recovery_altitude_m_ =
          recovery_altitude_change_m(tas_mps, filter_.output(), plan_.normal_accel_max_g);
      if (altitude_m <= current.bound_altitude_m + recovery_altitude_m_) {
        enter_segment(segment_ + 1, tas_mps);
      }
    }
  }
  const double preliminary =
      segment_ < 0 ? start_gamma_rad_ : segments_[static_cast<std::size_t>(segment_)].target_rad;
  return filter_.step(preliminary, dt_s);  // eq. 42
}

}  // namespace f111
