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

void validate_rows(const RowTable& table, TrackKind kind, const RowRules& rules);
RowTable rows_from_track(const Track& track);
Track track_from_rows(const RowTable& table, TrackKind kind);

// Shortest text that reads back as the same double.
std::string number_text(double value);

}  // namespace f111::track_detail
