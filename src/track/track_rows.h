#pragma once

// Internal to the track component: a track as rows in the file units (t_s,
// then the kind's triplet in tas_mps, phi_deg, h_ft, an_g, xe_m, ye_m),
// with where each row came from, so that every check can name the file,
// line and column.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "f111/track/track.h"

namespace f111::track_detail {

enum class Quantity { kTime, kTas, kBank, kAltitude, kNormalAccel, kXe, kYe };

inline constexpr std::array<TrackKind, 3> kAllTrackKinds{
    TrackKind::kVelocityBankAltitude, TrackKind::kVelocityBankNormalAccel, TrackKind::kCartesian};

// What the component knows of a quantity: its column name in the file units
// (t_s, tas_mps, phi_deg, h_ft, an_g, xe_m, ye_m), which is also the
// all.csv column of the aircraft's response (io/sample.h all_columns());
// the all.csv column of the manoeuvre's reference (none for time); the
// factor from the file unit to SI; and the Track member holding it.
struct QuantityInfo {
  std::string_view name;
  std::string_view run_reference_name;
  double file_to_si;
  std::vector<double> Track::*column;
};
const QuantityInfo& quantity_info(Quantity quantity);

// The quantities of a kind's four columns, in the report's order (§5).
std::array<Quantity, 4> kind_quantities(TrackKind kind);
// The file-unit column name of a quantity: t_s, tas_mps, phi_deg, h_ft, ...
std::string_view canonical_name(Quantity quantity);
// File unit to SI (deg to rad, ft to m; 1 for the others).
double file_to_si(Quantity quantity);

struct RowTable {
  std::string file;                                   // names the source in messages
  std::array<std::string, 4> fields;                  // e.g. "column 3 (phi_deg)"
  std::array<double, 4> factors{1.0, 1.0, 1.0, 1.0};  // file unit = column value * factor
  std::vector<int> lines;                             // line of each row; empty: rows are numbered
  std::vector<std::array<double, 4>> rows;            // file units, kind order
};

struct RowRules {
  std::size_t min_rows = 2;
  bool time_from_zero = true;
};
// The rules of a track of this kind; of waypoints (any time origin, enough
// rows for the spline).
RowRules track_rules(TrackKind kind);
RowRules waypoint_rules();

void validate_rows(const RowTable& table, TrackKind kind, const RowRules& rules);
RowTable rows_from_track(const Track& track);
Track track_from_rows(const RowTable& table, TrackKind kind);
// validate_rows, then track_from_rows.
Track checked_track(const RowTable& table, TrackKind kind, const RowRules& rules);

// Shortest text that reads back as the same double.
std::string number_text(double value);

}  // namespace f111::track_detail
