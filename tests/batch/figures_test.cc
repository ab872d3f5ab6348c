#include "f111/batch/figures.h"

#include <catch2/catch.hpp>
#include <vector>

namespace f111 {
namespace {

struct Point {
  int manoeuvre;
  double watched;
  double value;
};

std::optional<double> track(const FigureEvent& event, const std::vector<Point>& points) {
  EventTracker tracker(event);
  for (const Point& p : points) tracker.add(p.manoeuvre, p.watched, p.value);
  return tracker.value();
}

FigureEvent crossing(double level, CrossingDirection direction, int from_manoeuvre = 0) {
  return {FigureEvent::Kind::kCrossing, "gamma_deg", level, direction, from_manoeuvre};
}

// gamma 0, 10, 20, 40, 20 deg with TAS 300, 290, 280, 250, 240 m/s.
const std::vector<Point> kRiseAndFall = {
    {1, 0.0, 300.0}, {2, 10.0, 290.0}, {2, 20.0, 280.0}, {2, 40.0, 250.0}, {2, 20.0, 240.0}};

TEST_CASE("an upward crossing interpolates between the samples either side", "[batch]") {
  // 30 deg lies halfway from 20 to 40 deg: TAS halfway from 280 to 250 m/s.
  const auto value = track(crossing(30.0, CrossingDirection::kUp), kRiseAndFall);
  REQUIRE(value.has_value());
  CHECK(*value == Approx(265.0).margin(1e-12));
  // 15 deg: halfway from 10 to 20 deg.
  CHECK(*track(crossing(15.0, CrossingDirection::kUp), kRiseAndFall) ==
        Approx(285.0).margin(1e-12));
}

TEST_CASE("a level the samples never reach gives no value", "[batch]") {
  CHECK_FALSE(track(crossing(45.0, CrossingDirection::kUp), kRiseAndFall).has_value());
  CHECK_FALSE(track(crossing(45.0, CrossingDirection::kEither), kRiseAndFall).has_value());
  CHECK_FALSE(track(crossing(30.0, CrossingDirection::kUp), {}).has_value());
}

TEST_CASE("a direction picks the upward or the downward crossing", "[batch]") {
  // Downward through 30 deg: from 40 deg (250 m/s) to 20 deg (240 m/s), halfway.
  CHECK(*track(crossing(30.0, CrossingDirection::kDown), kRiseAndFall) ==
        Approx(245.0).margin(1e-12));
  // Either: the first crossing, upward.
  CHECK(*track(crossing(30.0, CrossingDirection::kEither), kRiseAndFall) ==
        Approx(265.0).margin(1e-12));
  // Only a rise through 5 deg: no downward crossing.
  CHECK_FALSE(track(crossing(5.0, CrossingDirection::kDown), kRiseAndFall).has_value());
}

TEST_CASE("only samples of the from-manoeuvre and later count", "[batch]") {
  // From manoeuvre 2 the window opens at 10 deg: the crossing of 5 deg before it is not
  // seen, the later downward one through 25 deg is: three quarters of the way from 40 to
  // 20 deg, so from 250 to 240 m/s.
  CHECK_FALSE(track(crossing(5.0, CrossingDirection::kUp, 2), kRiseAndFall).has_value());
  CHECK(*track(crossing(5.0, CrossingDirection::kUp, 1), kRiseAndFall) ==
        Approx(295.0).margin(1e-12));
  CHECK(*track(crossing(25.0, CrossingDirection::kDown, 2), kRiseAndFall) ==
        Approx(242.5).margin(1e-12));
  // The window's first sample exactly on the level counts.
  CHECK(*track(crossing(10.0, CrossingDirection::kUp, 2), kRiseAndFall) == 290.0);
}

TEST_CASE("an extremum takes the value at the largest or smallest sample", "[batch]") {
  const FigureEvent maximum{FigureEvent::Kind::kMaximum, "gamma_deg", 0.0,
                            CrossingDirection::kEither, 0};
  const FigureEvent minimum{FigureEvent::Kind::kMinimum, "gamma_deg", 0.0,
                            CrossingDirection::kEither, 2};
  CHECK(*track(maximum, kRiseAndFall) == 250.0);
  CHECK(*track(minimum, kRiseAndFall) == 290.0);  // from manoeuvre 2: 10 deg is the least
}

}  // namespace
}  // namespace f111
