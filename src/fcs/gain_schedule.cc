#include "f111/fcs/gain_schedule.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {

namespace {

// The lower breakpoint index and the fraction towards the next one, with
// the value held at the first and last breakpoints.
struct Bracket {
  std::size_t index;
  double fraction;
};

template <std::size_t N>
Bracket bracket(const std::array<double, N>& axis, double value) {
  const double held = std::clamp(value, axis.front(), axis.back());
  std::size_t index = 0;
  while (index + 2 < N && held > axis[index + 1]) {
    ++index;
  }
  const double fraction = (held - axis[index]) / (axis[index + 1] - axis[index]);
  return {index, fraction};
}

double lerp(double a, double b, double fraction) { return a + fraction * (b - a); }

[[noreturn]] void throw_non_finite(const char* name) {
  throw ComputationError(std::string("gain schedule: non-finite ") + name);
}

// The check inlines (every evaluation schedules the gains); the message is
// built out of line.
void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) [[unlikely]] {
    throw_non_finite(name);
  }
}

// Where a Mach number and altitude fall in the schedules' grid (both tables
// share it), so that scheduling both gains locates them once.
struct GainCell {
  Bracket mach;
  Bracket altitude;
};

GainCell locate_gain_cell(double mach, double altitude_ft) {
  require_finite(mach, "Mach number");
  require_finite(altitude_ft, "altitude");
  return {bracket(kGainScheduleMach, mach), bracket(kGainScheduleAltitude_ft, altitude_ft)};
}

double interpolate_in_cell(const GainTable& table, const GainCell& cell) {
  const Bracket& m = cell.mach;
  const Bracket& h = cell.altitude;
  const double low = lerp(table[h.index][m.index], table[h.index][m.index + 1], m.fraction);
  const double high =
      lerp(table[h.index + 1][m.index], table[h.index + 1][m.index + 1], m.fraction);
  return lerp(low, high, h.fraction);
}

}  // namespace

double interpolate_gain(const GainTable& table, double mach, double altitude_ft) {
  return interpolate_in_cell(table, locate_gain_cell(mach, altitude_ft));
}

double pitch_gain(double mach, double altitude_m) {
  return interpolate_gain(kPitchGainTable, mach, m_to_ft(altitude_m));
}

double roll_gain(double mach, double altitude_m) {
  return interpolate_gain(kRollGainTable, mach, m_to_ft(altitude_m));
}

FcsConfig schedule_gains(const FcsConfig& config, double mach, double altitude_m) {
  const GainCell cell = locate_gain_cell(mach, m_to_ft(altitude_m));
  FcsConfig scheduled = config;
  scheduled.pitch_gain = interpolate_in_cell(kPitchGainTable, cell);
  scheduled.roll_gain = interpolate_in_cell(kRollGainTable, cell);
  return scheduled;
}

}  // namespace f111
