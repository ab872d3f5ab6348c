#include "f111/track/track.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "f111/atmosphere/atmosphere.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "track_rows.h"

namespace f111 {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// §5.1: the altitude form is singular at ±90° bank, where lift no longer
// acts on altitude. The normal-acceleration form has no such limit; its
// bank may take the whole circle (§5.2, "-180° to 180°").
constexpr double kAltitudeFormBankLimit_deg = 90.0;
constexpr double kFullCircleBankLimit_deg = 180.0;

// The report sets no range on an; this one rejects nonsense such as an
// altitude column read as an (400 g) while leaving room beyond anything the
// aircraft can fly; the real limits are the manoeuvre's (eqs 66-67).
constexpr double kNormalAccelRange_g[2] = {-10.0, 10.0};
// The fastest a track may ask for: the F-111C's Mach 2.5 (at altitude).
// A track beyond it (Mach 5) cannot be followed: the aircraft lagged it
// and the flight ended "ok" with the track never flown.
constexpr double kMaxTrackMach = 2.5;
// The slowest speed of sound of the standard atmosphere (the tropopause
// and above): the bound for a vban track, which has no altitude.
constexpr double kTropopauseAltitude_ft = 36089.0;

using track_detail::Quantity;

double interpolate(const std::vector<double>& column, std::size_t lower, double fraction) {
  if (column.empty()) {
    return kNaN;
  }
  if (fraction == 0.0) {
    return column[lower];
  }
  return column[lower] + fraction * (column[lower + 1] - column[lower]);
}

// In the order of Quantity.
constexpr track_detail::QuantityInfo kQuantities[] = {
    {"t_s", "", 1.0, &Track::time_s},
    {"tas_mps", "tas_ref_mps", 1.0, &Track::tas_mps},
    {"phi_deg", "phi_ref_deg", kRadPerDeg, &Track::bank_rad},
    {"h_ft", "h_ref_ft", kMetresPerFoot, &Track::altitude_m},
    {"an_g", "an_ref_g", 1.0, &Track::normal_accel_g},
    {"xe_m", "xe_ref_m", 1.0, &Track::xe_m},
    {"ye_m", "ye_ref_m", 1.0, &Track::ye_m},
};
static_assert(std::size(kQuantities) == static_cast<std::size_t>(Quantity::kYe) + 1);

// The column of a quantity, for const and mutable tracks alike.
template <typename TrackType>
auto& column_of(TrackType& track, Quantity quantity) {
  return track.*track_detail::quantity_info(quantity).column;
}

std::string row_source(const track_detail::RowTable& table, std::size_t row) {
  if (table.lines.empty()) {
    return fmt::format("{} row {}", table.file, row + 1);
  }
  return fmt::format("{}:{}", table.file, table.lines[row]);
}

[[noreturn]] void throw_cell(const track_detail::RowTable& table, std::size_t row,
                             std::size_t column, std::string allowed, std::string problem) {
  const double factor = table.factors[column];
  const double file_unit_value = table.rows[row][column];
  if (factor != 1.0) {
    problem += fmt::format(" (that is {} {})", track_detail::number_text(file_unit_value),
                           table.fields[column]);
  }
  throw InputError(InputErrorDetail{row_source(table, row), table.fields[column],
                                    track_detail::number_text(file_unit_value / factor),
                                    std::move(allowed), std::move(problem)});
}

std::string minimum_reason(TrackKind kind) {
  return kind == TrackKind::kCartesian
             ? "three rows: the conversion to V and bank differentiates Xe/Ye twice (eqs 50-59)"
             : "two rows: one interval to interpolate";
}

void check_row_count(const track_detail::RowTable& table, TrackKind kind,
                     const track_detail::RowRules& rules) {
  if (table.rows.size() >= rules.min_rows) {
    return;
  }
  const std::string reason = rules.min_rows == minimum_track_points(kind)
                                 ? minimum_reason(kind)
                                 : std::string("a quintic spline needs degree + 1 points");
  throw InputError(InputErrorDetail{
      table.file, "rows", std::to_string(table.rows.size()),
      fmt::format("at least {} data rows of time and the {} triplet", rules.min_rows,
                  track_kind_name(kind)),
      fmt::format("too few rows for a {} track; needs {}", track_kind_name(kind), reason)});
}

void check_time(const track_detail::RowTable& table, std::size_t row,
                const track_detail::RowRules& rules) {
  const double time = table.rows[row][0];
  if (row == 0) {
    if (rules.time_from_zero && time != 0.0) {
      throw_cell(table, row, 0, "0 s", "the time of the first row must be zero (§6.2)");
    }
    return;
  }
  const double previous = table.rows[row - 1][0];
  if (!(time > previous)) {
    throw_cell(table, row, 0,
               fmt::format("> {} s (the previous row)", track_detail::number_text(previous)),
               "time must be strictly increasing");
  }
}

void check_value(const track_detail::RowTable& table, std::size_t row, std::size_t column,
                 Quantity quantity, TrackKind kind) {
  const double value = table.rows[row][column];
  if (quantity == Quantity::kTas && !(value > 0.0)) {
    throw_cell(table, row, column, "> 0 m/s", "true airspeed must be positive");
  }
  if (quantity == Quantity::kBank) {
    const bool altitude_form = kind == TrackKind::kVelocityBankAltitude;
    const double limit = altitude_form ? kAltitudeFormBankLimit_deg : kFullCircleBankLimit_deg;
    const bool inside = altitude_form ? std::abs(value) < limit : std::abs(value) <= limit;
    if (!inside) {
      throw_cell(table, row, column,
                 altitude_form ? "-90 < phi_deg < 90" : "-180 <= phi_deg <= 180",
                 altitude_form ? "bank out of range for the altitude form (§5.1: singular at "
                                 "±90°; use vban for steeper bank)"
                               : "bank out of range");
    }
  }
  if (quantity == Quantity::kNormalAccel &&
      (value < kNormalAccelRange_g[0] || value > kNormalAccelRange_g[1])) {
    throw_cell(table, row, column,
               fmt::format("{} to {} g", kNormalAccelRange_g[0], kNormalAccelRange_g[1]),
               "normal acceleration beyond what the airframe could fly");
  }
  if (quantity == Quantity::kAltitude) {
    const double min_ft = AtmosphereConstants::kMinAltitude_ft;
    const double max_ft = AtmosphereConstants::kMaxAltitude_ft;
    if (value < min_ft || value > max_ft) {
      throw_cell(table, row, column, fmt::format("{} to {} ft", min_ft, max_ft),
                 "altitude outside the atmosphere model (App. B)");
    }
  }
}

void check_row(const track_detail::RowTable& table, std::size_t row, TrackKind kind,
               const track_detail::RowRules& rules) {
  const auto quantities = track_detail::kind_quantities(kind);
  for (std::size_t column = 0; column < 4; ++column) {
    if (!std::isfinite(table.rows[row][column])) {
      throw_cell(table, row, column, "a finite number", "not a finite value");
    }
  }
  check_time(table, row, rules);
  for (std::size_t column = 1; column < 4; ++column) {
    check_value(table, row, column, quantities[column], kind);
  }
}

// Mach of the speed a row asks for (vbh, vban: its V; xyh: the speed
// implied by the step from the row before), or 0 where there is none.
double row_mach(const track_detail::RowTable& table, std::size_t row, TrackKind kind) {
  const auto& r = table.rows[row];
  switch (kind) {
    case TrackKind::kVelocityBankAltitude:
      return mach_number(standard_atmosphere(r[3]), r[1]);
    case TrackKind::kVelocityBankNormalAccel:
      return mach_number(standard_atmosphere(kTropopauseAltitude_ft), r[1]);
    case TrackKind::kCartesian: {
      if (row == 0) return 0.0;
      const auto& before = table.rows[row - 1];
      const double dt_s = r[0] - before[0];
      const double distance_m =
          std::hypot(r[1] - before[1], r[2] - before[2], ft_to_m(r[3]) - ft_to_m(before[3]));
      return mach_number(standard_atmosphere(std::min(r[3], before[3])), distance_m / dt_s);
    }
  }
  return 0.0;
}

void check_speed(const track_detail::RowTable& table, std::size_t row, TrackKind kind) {
  const double mach = row_mach(table, row, kind);
  if (mach <= kMaxTrackMach) return;
  const bool implied = kind == TrackKind::kCartesian;
  throw_cell(table, row, 1,
             fmt::format("a speed up to Mach {} (the F-111C's maximum)", kMaxTrackMach),
             fmt::format("the track {} Mach {:.2f}{}", implied ? "implies" : "asks for", mach,
                         implied ? " from the row before" : ""));
}

}  // namespace

namespace track_detail {

std::array<Quantity, 4> kind_quantities(TrackKind kind) {
  switch (kind) {
    case TrackKind::kVelocityBankAltitude:
      return {Quantity::kTime, Quantity::kTas, Quantity::kBank, Quantity::kAltitude};
    case TrackKind::kVelocityBankNormalAccel:
      return {Quantity::kTime, Quantity::kTas, Quantity::kBank, Quantity::kNormalAccel};
    case TrackKind::kCartesian:
      return {Quantity::kTime, Quantity::kXe, Quantity::kYe, Quantity::kAltitude};
  }
  return {};
}

const QuantityInfo& quantity_info(Quantity quantity) {
  return kQuantities[static_cast<std::size_t>(quantity)];
}

std::string_view canonical_name(Quantity quantity) { return quantity_info(quantity).name; }

double file_to_si(Quantity quantity) { return quantity_info(quantity).file_to_si; }

std::string number_text(double value) { return fmt::format("{}", value); }

RowRules track_rules(TrackKind kind) { return RowRules{minimum_track_points(kind), true}; }

RowRules waypoint_rules() { return RowRules{kMinimumWaypoints, false}; }

void validate_rows(const RowTable& table, TrackKind kind, const RowRules& rules) {
  check_row_count(table, kind, rules);
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    check_row(table, row, kind, rules);
  }
  // Once every row is finite with times increasing (an xyh step needs both).
  for (std::size_t row = 0; row < table.rows.size(); ++row) check_speed(table, row, kind);
}

RowTable rows_from_track(const Track& track) {
  RowTable table;
  table.file = track.source.empty() ? std::string("track") : track.source.string();
  const auto quantities = kind_quantities(track.kind);
  for (std::size_t column = 0; column < 4; ++column) {
    table.fields[column] = std::string(canonical_name(quantities[column]));
    const std::size_t length = column_of(track, quantities[column]).size();
    if (length != track.time_s.size()) {
      throw InputError(
          InputErrorDetail{table.file, table.fields[column], std::to_string(length),
                           fmt::format("{} values, one per time", track.time_s.size()),
                           fmt::format("column length differs from the time column for a {} track",
                                       track_kind_name(track.kind))});
    }
  }
  table.rows.resize(track.size());
  for (std::size_t row = 0; row < track.size(); ++row) {
    for (std::size_t column = 0; column < 4; ++column) {
      const Quantity quantity = quantities[column];
      table.rows[row][column] = column_of(track, quantity)[row] / file_to_si(quantity);
    }
  }
  return table;
}

Track track_from_rows(const RowTable& table, TrackKind kind) {
  Track track;
  track.kind = kind;
  track.source = table.file;
  const auto quantities = kind_quantities(kind);
  for (std::size_t column = 0; column < 4; ++column) {
    std::vector<double>& values = column_of(track, quantities[column]);
    values.reserve(table.rows.size());
    const double scale = file_to_si(quantities[column]);
    for (const auto& row : table.rows) {
      values.push_back(row[column] * scale);
    }
  }
  return track;
}

Track checked_track(const RowTable& table, TrackKind kind, const RowRules& rules) {
  validate_rows(table, kind, rules);
  return track_from_rows(table, kind);
}

}  // namespace track_detail

std::optional<TrackKind> track_kind_from_name(std::string_view name) {
  for (TrackKind kind : track_detail::kAllTrackKinds) {
    if (track_kind_name(kind) == name) {
      return kind;
    }
  }
  return std::nullopt;
}

std::string_view track_file_format_name(TrackFileFormat format) {
  return format == TrackFileFormat::kCsv ? "csv" : "dat";
}

std::optional<TrackFileFormat> track_file_format_from_name(std::string_view name) {
  if (name == "csv") {
    return TrackFileFormat::kCsv;
  }
  if (name == "dat") {
    return TrackFileFormat::kFourColumn;
  }
  return std::nullopt;
}

std::size_t Track::size() const { return time_s.size(); }

double Track::duration_s() const { return time_s.empty() ? 0.0 : time_s.back(); }

TrackPoint track_at(const Track& track, double time_s) {
  if (track.time_s.empty() || std::isnan(time_s)) {
    return TrackPoint{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
  }
  std::size_t lower = 0;
  double fraction = 0.0;
  if (time_s >= track.time_s.back()) {
    lower = track.size() - 1;
  } else if (time_s > track.time_s.front()) {
    const auto upper = std::upper_bound(track.time_s.begin(), track.time_s.end(), time_s);
    lower = static_cast<std::size_t>(upper - track.time_s.begin()) - 1;
    fraction = (time_s - track.time_s[lower]) / (track.time_s[lower + 1] - track.time_s[lower]);
  }
  return TrackPoint{interpolate(track.tas_mps, lower, fraction),
                    interpolate(track.bank_rad, lower, fraction),
                    interpolate(track.altitude_m, lower, fraction),
                    interpolate(track.normal_accel_g, lower, fraction),
                    interpolate(track.xe_m, lower, fraction),
                    interpolate(track.ye_m, lower, fraction)};
}

std::size_t minimum_track_points(TrackKind kind) { return kind == TrackKind::kCartesian ? 3 : 2; }

void validate_track(const Track& track) {
  track_detail::validate_rows(track_detail::rows_from_track(track), track.kind,
                              track_detail::track_rules(track.kind));
}

}  // namespace f111
