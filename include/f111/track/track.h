#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string_view>
#include <vector>

// Reference trajectories for the general manoeuvres (report §5, §6.2):
// reading and writing track files, building tracks from earlier runs and
// from sparse waypoints. See docs/tracks.md for the formats and the rules.

namespace f111 {

enum class TrackKind { kVelocityBankAltitude, kVelocityBankNormalAccel, kCartesian };
// Scenario/CLI names: "vbh", "vban", "xyh".
constexpr std::string_view track_kind_name(TrackKind kind) {
  switch (kind) {
    case TrackKind::kVelocityBankAltitude:
      return "vbh";
    case TrackKind::kVelocityBankNormalAccel:
      return "vban";
    case TrackKind::kCartesian:
      return "xyh";
  }
  return "";
}
std::optional<TrackKind> track_kind_from_name(std::string_view name);

// A reference trajectory (report §5): time from zero and one triplet per
// row, stored in SI (the file's units are the report's: V m/s, φ deg, h ft,
// an g, Xe/Ye m). Columns a kind does not use are empty.
struct Track {
  TrackKind kind = TrackKind::kVelocityBankAltitude;
  std::filesystem::path source;        // the file it came from, for messages
  std::vector<double> time_s;          // starts at 0, strictly increasing
  std::vector<double> tas_mps;         // vbh, vban
  std::vector<double> bank_rad;        // vbh, vban
  std::vector<double> altitude_m;      // vbh, xyh
  std::vector<double> normal_accel_g;  // vban
  std::vector<double> xe_m;            // xyh, northward
  std::vector<double> ye_m;            // xyh, eastward
  std::size_t size() const;
  double duration_s() const;  // time_s.back()
};

// One instant of a track, linearly interpolated (clamped to the end values
// outside [0, duration]); NaN in the fields the kind does not use.
struct TrackPoint {
  double tas_mps, bank_rad, altitude_m, normal_accel_g, xe_m, ye_m;
};
TrackPoint track_at(const Track& track, double time_s);

// Reads the report's four-column free format (whitespace separated, '#'
// comments allowed) or CSV with a header row naming columns with units
// (detected by content). Throws f111::InputError naming file, line, column,
// value and what is allowed for every bad input (see the issue).
Track read_track(const std::filesystem::path& file, TrackKind kind);

// As read_track, from text already in memory; `source` names it in messages.
Track parse_track(std::string_view text, const std::filesystem::path& source, TrackKind kind);

// Fewest rows a track of this kind must have: two for vbh/vban (one
// interval to interpolate), and more for xyh, whose conversion to V and φ
// differentiates Xe/Ye twice (eqs 50-59).
std::size_t minimum_track_points(TrackKind kind);

// Checks an assembled track against the rules read_track applies (sizes,
// time from 0 strictly increasing, finite values, V > 0, |φ| < 90° for
// vbh). Throws f111::InputError naming track.source and the row.
void validate_track(const Track& track);

enum class TrackFileFormat { kFourColumn, kCsv };
// Names "dat" and "csv", as the CLI's --format.
std::string_view track_file_format_name(TrackFileFormat format);
std::optional<TrackFileFormat> track_file_format_from_name(std::string_view name);

// Writes a track in the file units (V m/s, φ deg, h ft, an g, Xe/Ye m),
// readable back by read_track. Four-column has a '#' header comment saying
// the columns and units; CSV has a header row such as t_s,tas_mps,phi_deg,h_ft.
void write_track(std::ostream& out, const Track& track, TrackFileFormat format);

// Which columns of an all.csv a track is made from.
enum class TrackSource {
  kReferences,  // the reference column where it is not nan, else the response
  kResponse,    // the response columns
};

// Builds a track from an earlier run's all.csv (see io/sample.h
// all_columns()). Time is re-based to start at 0; of rows with the same
// time (a manoeuvre boundary) the last is kept, the one that starts the next
// manoeuvre. Xe/Ye always come
// from the response, which is the only place they exist.
Track track_from_run(const std::filesystem::path& all_csv, TrackKind kind, TrackSource source);

// Sparse waypoints of a track (same columns as a Track; any time origin is
// accepted but times must be strictly increasing) to a track sampled at
// rate_hz (plus the exact end time when the duration is not a whole number of
// intervals) whose first three derivatives are continuous (§5: the reference
// must be as smooth as the subsystem's degree, n = 3 for altitude). Each
// column is interpolated by a quintic B-spline through the waypoints
// (Eigen's Splines module). The result starts at time 0 (re-based).
Track track_from_waypoints(const Track& waypoints, double rate_hz);

// The minimum waypoints track_from_waypoints needs: degree + 1 = 6.
inline constexpr std::size_t kMinimumWaypoints = 6;
// And the most: the spline fit solves a dense system of one row per
// waypoint (memory n^2, time n^3), so 1000 keeps it near a second and 8 MB.
inline constexpr std::size_t kMaximumWaypoints = 1000;

// Reads a waypoint file (same formats and checks as tracks, except that the
// first time need not be zero and at least kMinimumWaypoints rows are needed).
Track read_waypoints(const std::filesystem::path& file, TrackKind kind);
Track parse_waypoints(std::string_view text, const std::filesystem::path& source, TrackKind kind);

}  // namespace f111
