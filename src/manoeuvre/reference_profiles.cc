#include "f111/manoeuvre/reference_profiles.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/common/error.h"

namespace f111 {
namespace {

constexpr const char* kSource = "manoeuvre reference profile";

void require_rate(double rate_per_s) {
  if (!(rate_per_s > 0.0) || !std::isfinite(rate_per_s)) {
    throw InputError({kSource, "rate_per_s", std::to_string(rate_per_s), "a finite rate > 0", ""});
  }
}

}  // namespace

PiecewiseLinear::PiecewiseLinear(std::vector<ProfileCorner> corners)
    : corners_(std::move(corners)) {
  if (corners_.empty()) {
    throw InputError({kSource, "corners", "none", "at least one corner", ""});
  }
  for (std::size_t i = 0; i < corners_.size(); ++i) {
    const ProfileCorner& c = corners_[i];
    if (!std::isfinite(c.time_s) || !std::isfinite(c.value)) {
      throw InputError({kSource, "corners", std::to_string(i), "finite times and values", ""});
    }
    if (i > 0 && c.time_s < corners_[i - 1].time_s) {
      throw InputError({kSource, "corners", std::to_string(i), "non-decreasing times", ""});
    }
  }
}

namespace {

// The index of the segment [i, i + 1] holding t: the last i with
// corner i's time <= t (so the later of two coincident corners).
std::size_t segment_at(const std::vector<ProfileCorner>& corners, double time_s) {
  const auto after =
      std::upper_bound(corners.begin(), corners.end(), time_s,
                       [](double t, const ProfileCorner& corner) { return t < corner.time_s; });
  return static_cast<std::size_t>(after - corners.begin()) - 1;
}

}  // namespace

double PiecewiseLinear::value(double time_s) const {
  if (time_s < corners_.front().time_s) return corners_.front().value;
  const std::size_t i = segment_at(corners_, time_s);
  if (i + 1 >= corners_.size()) return corners_.back().value;
  const ProfileCorner& a = corners_[i];
  const ProfileCorner& b = corners_[i + 1];
  return a.value + (b.value - a.value) * (time_s - a.time_s) / (b.time_s - a.time_s);
}

double PiecewiseLinear::rate(double time_s) const {
  if (time_s < corners_.front().time_s) return 0.0;
  const std::size_t i = segment_at(corners_, time_s);
  if (i + 1 >= corners_.size()) return 0.0;
  const ProfileCorner& a = corners_[i];
  const ProfileCorner& b = corners_[i + 1];
  return (b.value - a.value) / (b.time_s - a.time_s);
}

PiecewiseLinear constant_profile(double value) { return PiecewiseLinear({{0.0, value}}); }

PiecewiseLinear trapezoid_profile(double start_s, double base, double offset, double rise_s,
                                  double hold_s, double fall_s) {
  const double top = base + offset;
  const double top_start = start_s + rise_s;
  const double top_end = top_start + hold_s;
  return PiecewiseLinear(
      {{start_s, base}, {top_start, top}, {top_end, top}, {top_end + fall_s, base}});
}

PiecewiseLinear ramp_and_hold_profile(double start_s, double base, double offset, double rise_s) {
  return PiecewiseLinear({{start_s, base}, {start_s + rise_s, base + offset}});
}

PiecewiseLinear ramp_doublet_profile(double start_s, double base, double offset, double rate_per_s,
                                     double hold_s) {
  require_rate(rate_per_s);
  const double half_ramp_s = std::abs(offset) / rate_per_s;
  std::vector<ProfileCorner> corners;
  double t = start_s;
  corners.push_back({t, base});
  t += half_ramp_s;
  corners.push_back({t, base - offset});
  t += hold_s;
  corners.push_back({t, base - offset});
  t += 2.0 * half_ramp_s;
  corners.push_back({t, base + offset});
  t += hold_s;
  corners.push_back({t, base + offset});
  t += half_ramp_s;
  corners.push_back({t, base});
  return PiecewiseLinear(std::move(corners));
}

PiecewiseLinear ramp_pulse_profile(double start_s, double base, double offset, double rate_per_s,
                                   double hold_s) {
  require_rate(rate_per_s);
  const double ramp_s = std::abs(offset) / rate_per_s;
  return trapezoid_profile(start_s, base, offset, ramp_s, hold_s, ramp_s);
}

}  // namespace f111
