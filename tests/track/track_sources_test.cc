#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/track/track.h"
#include "input_error_of.h"

namespace f111 {
namespace {

using test::input_error_of;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(F111_TEST_BINARY_DIR) / "track_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// A miniature all.csv: the columns track_from_run reads plus others, a
// start at 5 s, a reference that is nan in manoeuvre 0 and a manoeuvre
// boundary written twice at t = 5.2 s (the second row is manoeuvre 2's).
const char* const kRun =
    "t_s,manoeuvre,tas_mps,phi_deg,an_g,xe_m,ye_m,h_ft,tas_ref_mps,h_ref_ft,phi_ref_deg,"
    "an_ref_g,xe_ref_m,ye_ref_m\n"
    "5,0,230,1,1.1,0,0,400,nan,nan,nan,nan,nan,nan\n"
    "5.1,1,231,2,1.2,23,1,401,235,410,10,2,nan,nan\n"
    "5.2,1,232,3,1.3,46,2,402,236,420,20,3,nan,nan\n"
    "5.2,2,232,3,1.3,46,2,402,237,430,-5,nan,nan,nan\n"
    "5.3,2,233,4,1.4,69,3,403,238,440,-6,nan,nan,nan\n";

TEST_CASE("track_from_run takes references where set, else the response", "[track]") {
  const auto file = write_file("all.csv", kRun);
  const Track vbh =
      track_from_run(file, TrackKind::kVelocityBankAltitude, TrackSource::kReferences);
  REQUIRE(vbh.size() == 4);
  CHECK(vbh.time_s[0] == 0.0);
  CHECK(vbh.time_s[1] == Approx(0.1).epsilon(1e-12));
  CHECK(vbh.time_s[3] == Approx(0.3).epsilon(1e-12));
  CHECK(vbh.tas_mps == std::vector<double>{230, 235, 237, 238});
  CHECK(vbh.bank_rad[0] == Approx(1 * kDeg).epsilon(1e-14));
  CHECK(vbh.bank_rad[2] == Approx(-5 * kDeg).epsilon(1e-14));
  CHECK(vbh.altitude_m[1] == Approx(410 * kFt).epsilon(1e-14));
  CHECK(vbh.altitude_m[2] == Approx(430 * kFt).epsilon(1e-14));

  const Track vban =
      track_from_run(file, TrackKind::kVelocityBankNormalAccel, TrackSource::kReferences);
  CHECK(vban.normal_accel_g == std::vector<double>{1.1, 2, 1.3, 1.4});

  const Track xyh = track_from_run(file, TrackKind::kCartesian, TrackSource::kReferences);
  CHECK(xyh.xe_m == std::vector<double>{0, 23, 46, 69});
  CHECK(xyh.ye_m == std::vector<double>{0, 1, 2, 3});
  CHECK(xyh.altitude_m[3] == Approx(440 * kFt).epsilon(1e-14));
}

TEST_CASE("track_from_run with the response ignores the references", "[track]") {
  const auto file = write_file("all.csv", kRun);
  const Track vbh = track_from_run(file, TrackKind::kVelocityBankAltitude, TrackSource::kResponse);
  CHECK(vbh.tas_mps == std::vector<double>{230, 231, 232, 233});
  CHECK(vbh.altitude_m[3] == Approx(403 * kFt).epsilon(1e-14));
  CHECK(vbh.bank_rad[3] == Approx(4 * kDeg).epsilon(1e-14));
}

TEST_CASE("track_from_run rejects a file without the columns or with bad values", "[track]") {
  const auto missing = write_file("no_h.csv", "t_s,tas_mps,phi_deg\n0,200,0\n1,200,0\n");
  const auto no_h = input_error_of(
      [&] { track_from_run(missing, TrackKind::kVelocityBankAltitude, TrackSource::kResponse); });
  CHECK(no_h.value == "h_ft");
  CHECK(no_h.source == missing.string() + ":1");
  const auto steep = write_file("steep.csv",
                                "t_s,tas_mps,phi_deg,h_ft\n0,200,0,400\n"
                                "1,200,95,400\n");
  const auto too_steep = input_error_of(
      [&] { track_from_run(steep, TrackKind::kVelocityBankAltitude, TrackSource::kReferences); });
  CHECK(too_steep.source == steep.string() + ":3");
  CHECK(too_steep.value == "95");
}

// Waypoints of a climbing, banking, accelerating flight at uneven times.
Track climb_waypoints() {
  Track waypoints;
  waypoints.kind = TrackKind::kVelocityBankAltitude;
  waypoints.source = "waypoints";
  waypoints.time_s = {0, 3, 5, 9, 12, 15, 20, 24};
  waypoints.tas_mps = {230, 232, 240, 250, 245, 240, 238, 238};
  waypoints.bank_rad = {0, 0.2, 0.9, 1.0, 0.3, -0.5, -0.6, 0};
  waypoints.altitude_m = {122, 125, 180, 370, 460, 430, 430, 305};
  return waypoints;
}

// The largest change between consecutive third differences of a sampled
// signal. Where the third derivative is continuous this shrinks in
// proportion to the step; where it jumps, it does not shrink at all.
double max_third_difference_jump(const std::vector<double>& values, double step_s) {
  double largest = 0.0;
  double previous = std::nan("");
  for (std::size_t k = 0; k + 3 < values.size(); ++k) {
    const double third =
        (values[k + 3] - 3 * values[k + 2] + 3 * values[k + 1] - values[k]) / std::pow(step_s, 3);
    if (!std::isnan(previous)) {
      largest = std::max(largest, std::abs(third - previous));
    }
    previous = third;
  }
  return largest;
}

std::vector<double> sampled(const std::function<double(double)>& f, double duration_s,
                            double rate_hz) {
  std::vector<double> values;
  for (int k = 0; k <= static_cast<int>(duration_s * rate_hz); ++k) {
    values.push_back(f(k / rate_hz));
  }
  return values;
}

TEST_CASE("the third-difference jump detects a third-derivative step", "[track]") {
  // t³ switched on at 10 s: f''' steps from 0 to 6 there, the smoothness a
  // cubic spline has at its knots.
  const auto cubic_kink = [](double t) { return std::pow(std::max(0.0, t - 10.3), 3); };
  const double coarse = max_third_difference_jump(sampled(cubic_kink, 20, 100), 0.01);
  const double fine = max_third_difference_jump(sampled(cubic_kink, 20, 200), 0.005);
  CHECK(coarse > 1.0);
  CHECK(fine / coarse > 0.6);  // does not shrink with the step
}

TEST_CASE("waypoint tracks interpolate the waypoints with three continuous derivatives",
          "[track]") {
  const Track waypoints = climb_waypoints();
  const Track coarse = track_from_waypoints(waypoints, 100.0);
  const Track fine = track_from_waypoints(waypoints, 200.0);
  REQUIRE(coarse.size() == 2401);
  REQUIRE(fine.size() == 4801);
  CHECK(coarse.kind == TrackKind::kVelocityBankAltitude);
  CHECK(coarse.duration_s() == 24.0);
  CHECK(coarse.time_s[1] == 0.01);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto at = static_cast<std::size_t>(std::lround(waypoints.time_s[i] * 100.0));
    CHECK(coarse.tas_mps[at] == Approx(waypoints.tas_mps[i]).epsilon(1e-9));
    CHECK(coarse.bank_rad[at] == Approx(waypoints.bank_rad[i]).margin(1e-9));
    CHECK(coarse.altitude_m[at] == Approx(waypoints.altitude_m[i]).epsilon(1e-9));
  }
  for (const auto column : {&Track::tas_mps, &Track::bank_rad, &Track::altitude_m}) {
    const double jump_coarse = max_third_difference_jump(coarse.*column, 0.01);
    const double jump_fine = max_third_difference_jump(fine.*column, 0.005);
    INFO("jumps " << jump_coarse << " then " << jump_fine);
    CHECK(jump_fine / jump_coarse == Approx(0.5).margin(0.1));
  }
}

TEST_CASE("waypoint tracks start at zero whatever the waypoints' time origin", "[track]") {
  Track waypoints = climb_waypoints();
  for (double& t : waypoints.time_s) {
    t += 100.0;
  }
  const Track track = track_from_waypoints(waypoints, 10.0);
  CHECK(track.time_s.front() == 0.0);
  CHECK(track.duration_s() == Approx(24.0).epsilon(1e-12));
  CHECK(track.altitude_m[150] == Approx(430.0).epsilon(1e-9));  // the waypoint at 115 s
}

TEST_CASE("waypoints unsorted, too few or at a bad rate are rejected", "[track]") {
  Track waypoints = climb_waypoints();
  std::swap(waypoints.time_s[3], waypoints.time_s[4]);
  CHECK_THROWS_AS(track_from_waypoints(waypoints, 10.0), InputError);
  waypoints = climb_waypoints();
  for (auto column : {&Track::time_s, &Track::tas_mps, &Track::bank_rad, &Track::altitude_m}) {
    (waypoints.*column).resize(kMinimumWaypoints - 1);
  }
  const auto too_few = input_error_of([&] { track_from_waypoints(waypoints, 10.0); });
  CHECK(too_few.field == "rows");
  CHECK(too_few.value == "5");
  CHECK_THROWS_AS(track_from_waypoints(climb_waypoints(), 0.0), InputError);
  CHECK_THROWS_AS(track_from_waypoints(climb_waypoints(), std::nan("")), InputError);
}

TEST_CASE("a waypoint file need not start at zero but must be ordered", "[track]") {
  const std::string text =
      "# t_s tas_mps phi_deg h_ft\n10 230 0 400\n12 230 5 420\n"
      "14 231 10 450\n16 232 10 500\n18 232 5 520\n20 232 0 530\n";
  const Track waypoints = parse_waypoints(text, "w.dat", TrackKind::kVelocityBankAltitude);
  CHECK(waypoints.time_s.front() == 10.0);
  CHECK(track_from_waypoints(waypoints, 5.0).size() == 51);
  const auto unordered = input_error_of([] {
    parse_waypoints(
        "10 230 0 400\n9 230 0 400\n11 230 0 400\n12 230 0 400\n13 230 0 400\n"
        "14 230 0 400\n",
        "w.dat", TrackKind::kVelocityBankAltitude);
  });
  CHECK(unordered.source == "w.dat:2");
}

}  // namespace
}  // namespace f111
