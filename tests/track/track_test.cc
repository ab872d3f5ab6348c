#include "f111/track/track.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "input_error_of.h"

namespace f111 {
namespace {

using Catch::Matchers::Contains;
using test::input_error_of;

InputErrorDetail parse_error(const std::string& text, TrackKind kind) {
  return input_error_of([&] { parse_track(text, "t.dat", kind); });
}

// What the rejection of a track text must say; an empty field is not
// checked. The problem is prose: only a phrase of it is checked.
struct Rejection {
  std::string source{};
  std::string field{};
  std::string value{};
  std::string allowed{};
  std::string problem_phrase{};
};

// Parses `text` as "t.dat", expecting the rejection; returns its detail
// for further checks.
InputErrorDetail check_rejected(const std::string& text, TrackKind kind,
                                const Rejection& expected) {
  const InputErrorDetail e = parse_error(text, kind);
  if (!expected.source.empty()) {
    CHECK(e.source == expected.source);
  }
  if (!expected.field.empty()) {
    CHECK(e.field == expected.field);
  }
  if (!expected.value.empty()) {
    CHECK(e.value == expected.value);
  }
  if (!expected.allowed.empty()) {
    CHECK(e.allowed == expected.allowed);
  }
  if (!expected.problem_phrase.empty()) {
    CHECK_THAT(e.problem, Contains(expected.problem_phrase));
  }
  return e;
}

constexpr TrackKind kVbh = TrackKind::kVelocityBankAltitude;
constexpr TrackKind kVban = TrackKind::kVelocityBankNormalAccel;
constexpr TrackKind kXyh = TrackKind::kCartesian;

TEST_CASE("track kinds and formats have their CLI names", "[track]") {
  CHECK(track_kind_name(kVbh) == "vbh");
  CHECK(track_kind_name(kVban) == "vban");
  CHECK(track_kind_name(kXyh) == "xyh");
  for (TrackKind kind : {kVbh, kVban, kXyh}) {
    CHECK(track_kind_from_name(track_kind_name(kind)) == kind);
  }
  CHECK_FALSE(track_kind_from_name("VBH").has_value());
  CHECK(track_file_format_from_name("csv") == TrackFileFormat::kCsv);
  CHECK(track_file_format_from_name("dat") == TrackFileFormat::kFourColumn);
  CHECK_FALSE(track_file_format_from_name("txt").has_value());
}

TEST_CASE("four-column vbh file is read into SI", "[track]") {
  const Track track = parse_track(
      "# a comment line\n"
      "\n"
      "0   237.5  0   400   # trailing comment\n"
      "1.5 240    30  1000\n"
      "\t3 +241 -45.5 1e3\n",
      "t.dat", kVbh);
  REQUIRE(track.size() == 3);
  CHECK(track.kind == kVbh);
  CHECK(track.source == "t.dat");
  CHECK(track.duration_s() == 3.0);
  CHECK(track.time_s[1] == 1.5);
  CHECK(track.tas_mps[2] == 241.0);
  CHECK(track.bank_rad[1] == Approx(std::numbers::pi / 6.0).epsilon(1e-14));
  CHECK(track.bank_rad[2] == Approx(-45.5 * std::numbers::pi / 180.0).epsilon(1e-14));
  CHECK(track.altitude_m[0] == Approx(400 * 0.3048).epsilon(1e-14));
  CHECK(track.altitude_m[1] == Approx(304.8).epsilon(1e-14));
  CHECK(track.normal_accel_g.empty());
  CHECK(track.xe_m.empty());
  CHECK(track.ye_m.empty());
}

TEST_CASE("four-column vban and xyh files fill their columns", "[track]") {
  const Track vban = parse_track("0 200 120 1\n2 210 -170 3.5\n", "t.dat", kVban);
  CHECK(vban.normal_accel_g[1] == 3.5);
  CHECK(vban.bank_rad[0] == Approx(2.0 * std::numbers::pi / 3.0).epsilon(1e-14));
  CHECK(vban.altitude_m.empty());
  const Track xyh = parse_track("0 0 0 400\n1 200 -10 410\n2 400 -40 420\n", "t.dat", kXyh);
  CHECK(xyh.xe_m[2] == 400.0);
  CHECK(xyh.ye_m[2] == -40.0);
  CHECK(xyh.altitude_m[1] == Approx(410 * 0.3048).epsilon(1e-14));
  CHECK(xyh.tas_mps.empty());
}

TEST_CASE("CSV columns are found by name, in any order and unit", "[track]") {
  const Track track = parse_track(
      "time_s, altitude_m, bank_rad, TAS_MPS\n"
      "0, 100, 0.5, 200\n"
      "2, 300, -0.25, 210\n",
      "t.csv", kVbh);
  REQUIRE(track.size() == 2);
  CHECK(track.altitude_m[1] == Approx(300.0).epsilon(1e-14));
  CHECK(track.bank_rad[0] == Approx(0.5).epsilon(1e-14));
  CHECK(track.bank_rad[1] == Approx(-0.25).epsilon(1e-14));
  CHECK(track.tas_mps[1] == 210.0);
  const Track knots =
      parse_track("t_s,tas_kn,phi_deg,an_g\n0,400,0,1\n1,500,10,2\n", "k.csv", kVban);
  CHECK(knots.tas_mps[0] == Approx(400 * 1852.0 / 3600.0).epsilon(1e-14));
}

TEST_CASE("track_at interpolates linearly and clamps at the ends", "[track]") {
  const Track track = parse_track("0 200 0 1000\n10 220 20 2000\n20 220 -20 2000\n", "t", kVbh);
  const TrackPoint middle = track_at(track, 2.5);
  CHECK(middle.tas_mps == Approx(205.0).epsilon(1e-14));
  CHECK(middle.bank_rad == Approx(5.0 * std::numbers::pi / 180.0).epsilon(1e-14));
  CHECK(middle.altitude_m == Approx(1250 * 0.3048).epsilon(1e-14));
  CHECK(std::isnan(middle.normal_accel_g));
  CHECK(std::isnan(middle.xe_m));
  CHECK(std::isnan(middle.ye_m));
  CHECK(track_at(track, 15.0).bank_rad == Approx(0.0).margin(1e-15));
  CHECK(track_at(track, 10.0).bank_rad == Approx(20.0 * std::numbers::pi / 180.0).epsilon(1e-14));
  CHECK(track_at(track, -3.0).tas_mps == 200.0);
  CHECK(track_at(track, 99.0).bank_rad == Approx(-20.0 * std::numbers::pi / 180.0).epsilon(1e-14));
}

TEST_CASE("bad track rows are rejected naming file, line, column and value", "[track]") {
  SECTION("time not from zero") {
    check_rejected(
        "# c\n0.5 200 0 400\n1 200 0 400\n", kVbh,
        {.source = "t.dat:2", .field = "column 1 (t_s)", .value = "0.5", .allowed = "0 s"});
  }
  SECTION("time not strictly increasing") {
    check_rejected("0 200 0 400\n1 200 0 400\n1 200 0 400\n", kVbh,
                   {.source = "t.dat:3", .value = "1", .problem_phrase = "strictly increasing"});
  }
  SECTION("bank at the altitude form's singularity") {
    check_rejected("0 200 0 400\n1 200 90 400\n", kVbh,
                   {.source = "t.dat:2",
                    .field = "column 3 (phi_deg)",
                    .value = "90",
                    .allowed = "-90 < phi_deg < 90"});
    CHECK_NOTHROW(parse_track("0 200 0 1\n1 200 90 1\n", "t", kVban));
    check_rejected("0 200 0 1\n1 200 -180.5 1\n", kVban, {.value = "-180.5"});
  }
  SECTION("non-positive airspeed") {
    check_rejected("0 200 0 400\n1 0 0 400\n", kVbh,
                   {.field = "column 2 (tas_mps)", .allowed = "> 0 m/s"});
  }
  SECTION("altitude outside the atmosphere") {
    check_rejected("0 200 0 -5\n1 200 0 400\n", kVbh, {.source = "t.dat:1"});
  }
  SECTION("normal acceleration that cannot be meant") {
    check_rejected("0 200 0 1\n1 200 0 400\n", kVban, {.field = "column 4 (an_g)"});
  }
  SECTION("not finite") {
    check_rejected("0 200 0 400\n1 200 nan 400\n", kVbh,
                   {.value = "nan", .allowed = "a finite number"});
    check_rejected("0 200 0 400\n1 inf 0 400\n", kVbh, {.field = "column 2 (tas_mps)"});
  }
  SECTION("not a number") {
    check_rejected("0 200 0 400\n1 200 ten 400\n", kVbh,
                   {.source = "t.dat:2", .field = "column 3 (phi_deg)", .value = "ten"});
  }
  SECTION("wrong column count") {
    const auto e = check_rejected("0 200 0 400\n1 200 0\n", kVbh,
                                  {.source = "t.dat:2", .field = "columns", .value = "3"});
    CHECK_THAT(e.allowed, Contains("t_s, tas_mps, phi_deg, h_ft"));
  }
  SECTION("too few rows") {
    check_rejected("# only one\n0 200 0 400\n", kVbh,
                   {.source = "t.dat", .field = "rows", .value = "1"});
    check_rejected("", kVbh, {.value = "0"});
    check_rejected("0 0 0 400\n1 10 0 400\n", kXyh, {.value = "2"});
  }
}

TEST_CASE("columns that do not match the kind are rejected saying what they look like", "[track]") {
  SECTION("CSV header of a vban track read as vbh") {
    check_rejected(
        "t_s,tas_mps,phi_deg,an_g\n0,200,0,1\n1,200,0,1\n", kVbh,
        {.source = "t.dat:1", .field = "header", .problem_phrase = "kind vban, not vbh"});
  }
  SECTION("CSV header with an all.csv's extra columns") {
    check_rejected("t_s,tas_mps,phi_deg,h_ft,an_g\n0,200,0,400,1\n1,200,0,400,1\n", kVbh,
                   {.field = "header"});
  }
  SECTION("unknown and repeated CSV columns") {
    check_rejected("t_s,speed,phi_deg,h_ft\n", kVbh, {.value = "speed"});
    check_rejected("t_s,h_m,phi_deg,h_ft\n", kVbh, {.value = "h_ft"});
  }
  SECTION("CSV without a header") {
    check_rejected("0,200,0,400\n1,200,0,400\n", kVbh, {.field = "header"});
  }
  SECTION("CSV row with a missing value") {
    check_rejected("t_s,tas_mps,phi_deg,h_ft\n0,200,0,400\n1,200,0\n", kVbh,
                   {.source = "t.dat:3", .value = "3"});
  }
  SECTION("four-column file whose header comment declares another kind") {
    check_rejected("# t_s xe_m ye_m h_ft\n0 0 0 400\n1 20 0 400\n", kVbh,
                   {.source = "t.dat:1", .problem_phrase = "kind xyh"});
  }
}

void check_same(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == Approx(b[i]).epsilon(1e-15).margin(1e-15));
  }
}

TEST_CASE("tracks written in both formats read back the same", "[track]") {
  Track track;
  track.kind = kXyh;
  track.source = "made";
  // Times long enough that the steps ask for no more than Mach 2.5 (issue 27).
  track.time_s = {0.0, 10.1, 1000.0 / 3.0, 7250.25};
  track.altitude_m = {121.92, 200.0 / 3.0, 1000.0, 19000.0};
  track.xe_m = {0.0, 12.345678901234, -3.0e4, 1e-7};
  track.ye_m = {0.0, -1.0 / 7.0, 2.5e5, 3.0};
  for (TrackFileFormat format : {TrackFileFormat::kFourColumn, TrackFileFormat::kCsv}) {
    std::ostringstream text;
    write_track(text, track, format);
    if (format == TrackFileFormat::kFourColumn) {
      CHECK_THAT(text.str(), Contains("# t_s xe_m ye_m h_ft\n"));
    } else {
      CHECK(text.str().rfind("t_s,xe_m,ye_m,h_ft\n", 0) == 0);
    }
    const Track back = parse_track(text.str(), "back", kXyh);
    CHECK(back.time_s == track.time_s);  // times are written in SI: exact
    check_same(back.xe_m, track.xe_m);
    check_same(back.ye_m, track.ye_m);
    check_same(back.altitude_m, track.altitude_m);
  }
  Track vban;
  vban.kind = kVban;
  vban.time_s = {0.0, 1.0};
  vban.tas_mps = {237.736, 240.0};
  vban.bank_rad = {0.1, -2.5};
  vban.normal_accel_g = {1.0, 4.0 / 3.0};
  std::ostringstream text;
  write_track(text, vban, TrackFileFormat::kCsv);
  const Track back = parse_track(text.str(), "back", kVban);
  check_same(back.bank_rad, vban.bank_rad);
  check_same(back.normal_accel_g, vban.normal_accel_g);
}

TEST_CASE("validate_track applies the file rules to assembled tracks", "[track]") {
  Track track;
  track.kind = kVbh;
  track.source = "made";
  track.time_s = {0.0, 1.0, 2.0};
  track.tas_mps = {200.0, 200.0, 200.0};
  track.bank_rad = {0.0, 0.5, 0.0};
  track.altitude_m = {100.0, 100.0, 100.0};
  CHECK_NOTHROW(validate_track(track));
  track.bank_rad[2] = 1.6;  // 91.7°
  const auto e = input_error_of([&] { validate_track(track); });
  CHECK(e.source == "made row 3");
  CHECK(e.field == "phi_deg");
  track.bank_rad[2] = 0.0;
  track.altitude_m.pop_back();
  CHECK(input_error_of([&] { validate_track(track); }).field == "h_ft");
}

}  // namespace
}  // namespace f111
