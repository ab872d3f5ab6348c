#pragma once

// The cell search behind locate(), in one place and inline: Table's
// look-ups and SweptDatabase's once-per-evaluation axis pass (which keeps
// every breakpoint vector in one flat array) share it, so that both give
// the same cell and fraction for the same value, bit for bit.

#include <algorithm>
#include <cstdint>
#include <limits>

#include "f111/database/table.h"

namespace f111::axis_search {

// Precondition: points[0] <= value < points[count - 1].
inline std::uint32_t bisect(const double* points, std::uint32_t count, double value) {
  return static_cast<std::uint32_t>(std::upper_bound(points, points + count, value) - points - 1);
}

// Precondition as bisect. Tries the hint cell, the next one up and the next
// one down, then bisects: the result is the same as bisect's.
inline std::uint32_t find_cell(const double* points, std::uint32_t count, double value,
                               std::uint32_t hint) {
  const std::uint32_t last_cell = count - 2;
  const std::uint32_t h = std::min(hint, last_cell);
  if (points[h] <= value) {
    if (value < points[h + 1]) {
      return h;
    }
    // value >= points[h + 1] and value < points[count - 1], so h + 2 exists.
    if (value < points[h + 2]) {
      return h + 1;
    }
  } else if (h > 0 && points[h - 1] <= value) {
    return h - 1;
  }
  return bisect(points, count, value);
}

// Outside the axis: clamped to an end and flagged; NaN: a NaN fraction.
inline AxisPosition edge_position(const double* points, std::uint32_t count, double value) {
  if (value < points[0]) {
    return {0, 0.0, true, false};
  }
  if (value >= points[count - 1]) {
    return {count - 2, 1.0, false, value > points[count - 1]};
  }
  return {0, std::numeric_limits<double>::quiet_NaN(), false, false};
}

inline bool inside(const double* points, std::uint32_t count, double value) {
  return value >= points[0] && value < points[count - 1];
}

inline AxisPosition position_in_cell(const double* points, double value, std::uint32_t cell) {
  return {cell, (value - points[cell]) / (points[cell + 1] - points[cell]), false, false};
}

// locate() on count >= 2 strictly increasing breakpoints.
inline AxisPosition locate(const double* points, std::uint32_t count, double value,
                           std::uint32_t hint) {
  if (inside(points, count, value)) [[likely]] {
    return position_in_cell(points, value, find_cell(points, count, value, hint));
  }
  return edge_position(points, count, value);
}

inline AxisPosition locate_unhinted(const double* points, std::uint32_t count, double value) {
  if (inside(points, count, value)) [[likely]] {
    return position_in_cell(points, value, bisect(points, count, value));
  }
  return edge_position(points, count, value);
}

}  // namespace f111::axis_search
