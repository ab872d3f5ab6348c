#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/Splines>

#include "f111/common/error.h"
#include "f111/track/track.h"
#include "track_rows.h"

namespace f111 {
namespace {

using track_detail::RowTable;

// Degree 5: a B-spline of degree p with simple knots has p - 1 continuous
// derivatives, so a quintic keeps four, one more than the three §5 asks for
// the altitude subsystem (n = 3); odd degree keeps the fit symmetric in time.
constexpr Eigen::DenseIndex kSplineDegree = 5;
static_assert(kMinimumWaypoints == static_cast<std::size_t>(kSplineDegree) + 1);

// A guard against a rate or duration that would fill the memory.
constexpr double kMaxSamples = 1e7;

using WaypointSpline = Eigen::Spline<double, 3>;

void check_rate(double rate_hz, double duration_s, const std::string& source) {
  if (!(std::isfinite(rate_hz) && rate_hz > 0.0)) {
    throw InputError(InputErrorDetail{source, "rate_hz", track_detail::number_text(rate_hz),
                                      "a positive sample rate in Hz", "bad sample rate"});
  }
  if (duration_s * rate_hz > kMaxSamples) {
    throw InputError(InputErrorDetail{
        source, "rate_hz", track_detail::number_text(rate_hz),
        fmt::format("at most {} samples over the {} s of the waypoints", kMaxSamples, duration_s),
        "too many samples"});
  }
}

// The spline through the waypoints, parametrised by normalised time
// u = (t - t0) / duration so that it interpolates at the waypoint times.
WaypointSpline fit(const RowTable& table, double duration_s) {
  const auto count = static_cast<Eigen::DenseIndex>(table.rows.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic> points(3, count);
  WaypointSpline::KnotVectorType parameters(count);
  const double start_s = table.rows.front()[0];
  for (Eigen::DenseIndex i = 0; i < count; ++i) {
    const auto& row = table.rows[static_cast<std::size_t>(i)];
    parameters(i) = (row[0] - start_s) / duration_s;
    points.col(i) << row[1], row[2], row[3];
  }
  return Eigen::SplineFitting<WaypointSpline>::Interpolate(points, kSplineDegree, parameters);
}

std::vector<double> sample_times(double duration_s, double rate_hz) {
  // The tolerance keeps a duration that is a whole number of intervals up to
  // rounding from gaining a sliver of a last interval.
  const double intervals = std::floor(duration_s * rate_hz + 1e-9);
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(intervals) + 2);
  for (double k = 0.0; k <= intervals; k += 1.0) {
    times.push_back(std::min(k / rate_hz, duration_s));
  }
  if (duration_s - times.back() > 1e-9 * std::max(1.0, duration_s)) {
    times.push_back(duration_s);
  }
  return times;
}

}  // namespace

Track track_from_waypoints(const Track& waypoints, double rate_hz) {
  RowTable table = track_detail::rows_from_track(waypoints);
  if (table.rows.size() > kMaximumWaypoints) {
    throw InputError(
        InputErrorDetail{table.file, "waypoints", fmt::format("{} rows", table.rows.size()),
                         fmt::format("{} to {} waypoints (a track, not waypoints, for more)",
                                     kMinimumWaypoints, kMaximumWaypoints),
                         "too many waypoints for the spline fit"});
  }
  track_detail::validate_rows(table, waypoints.kind, track_detail::waypoint_rules());
  const double duration_s = table.rows.back()[0] - table.rows.front()[0];
  check_rate(rate_hz, duration_s, table.file);
  const WaypointSpline spline = fit(table, duration_s);

  RowTable sampled;
  sampled.file = table.file + " (spline)";
  sampled.fields = table.fields;
  for (double time_s : sample_times(duration_s, rate_hz)) {
    const WaypointSpline::PointType value = spline(time_s / duration_s);
    sampled.rows.push_back({time_s, value(0), value(1), value(2)});
  }
  // The spline may overshoot between waypoints (bank past 90°, V below 0):
  // the sampled track must pass the same checks as a file.
  Track track = track_detail::checked_track(sampled, waypoints.kind,
                                            track_detail::track_rules(waypoints.kind));
  track.source = waypoints.source;
  return track;
}

}  // namespace f111
