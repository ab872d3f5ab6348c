// Tables 3 and 4 and their interpolation.

#include "f111/fcs/gain_schedule.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "f111/common/error.h"

namespace f111 {
namespace {

constexpr double kMetresPerFootHere = 0.3048;

double ft(double altitude_ft) { return altitude_ft * kMetresPerFootHere; }

// The tables as printed in the report (§2.2.2, §2.2.3), typed again here.
constexpr double kMach[6] = {0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
constexpr double kAltitude_ft[7] = {0, 5000, 10000, 20000, 30000, 40000, 50000};
constexpr double kTable3[7][6] = {{-1.250, -1.084, -0.750, -0.588, -0.448, -0.349},
                                  {-1.250, -1.228, -0.925, -0.675, -0.508, -0.411},
                                  {-1.250, -1.250, -1.080, -0.794, -0.616, -0.478},
                                  {-1.250, -1.250, -1.250, -1.113, -0.865, -0.680},
                                  {-1.250, -1.250, -1.250, -1.250, -1.216, -0.984},
                                  {-1.250, -1.250, -1.250, -1.250, -1.250, -1.250},
                                  {-1.250, -1.250, -1.250, -1.250, -1.250, -1.250}};
constexpr double kTable4[7][6] = {{-0.500, -0.500, -0.460, -0.386, -0.312, -0.251},
                                  {-0.500, -0.500, -0.447, -0.426, -0.347, -0.284},
                                  {-0.500, -0.500, -0.500, -0.468, -0.388, -0.312},
                                  {-0.500, -0.500, -0.500, -0.500, -0.494, -0.418},
                                  {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500},
                                  {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500},
                                  {-0.500, -0.500, -0.500, -0.500, -0.500, -0.500}};

}  // namespace

TEST_CASE("gain schedules reproduce Tables 3 and 4 at the grid points", "[fcs][schedule]") {
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 6; ++j) {
      INFO("h = " << kAltitude_ft[i] << " ft, M = " << kMach[j]);
      CHECK(pitch_gain(kMach[j], ft(kAltitude_ft[i])) == Approx(kTable3[i][j]).epsilon(1e-12));
      CHECK(roll_gain(kMach[j], ft(kAltitude_ft[i])) == Approx(kTable4[i][j]).epsilon(1e-12));
    }
  }
}

TEST_CASE("gain schedules interpolate bilinearly", "[fcs][schedule]") {
  // M 0.75, 7500 ft (2286 m): pitch rows 5000 ft (-0.675, -0.508) -> -0.5915
  // and 10000 ft (-0.794, -0.616) -> -0.705; half-way: -0.64825.
  CHECK(pitch_gain(0.75, 2286.0) == Approx(-0.64825).epsilon(1e-12));
  // roll: (-0.426, -0.347) -> -0.3865, (-0.468, -0.388) -> -0.428; -0.40725.
  CHECK(roll_gain(0.75, 2286.0) == Approx(-0.40725).epsilon(1e-12));
  // M 0.85, 25000 ft: pitch (-0.865, -0.680) -> -0.7725, (-1.216, -0.984) -> -1.1;
  // half-way -0.93625.
  CHECK(pitch_gain(0.85, ft(25000.0)) == Approx(-0.93625).epsilon(1e-12));
  // Along one axis: M 0.62 at sea level, 20 % from -0.750 to -0.588.
  CHECK(pitch_gain(0.62, 0.0) == Approx(-0.750 + 0.2 * 0.162).epsilon(1e-12));
  // 2500 ft at M 0.6: half-way from -0.460 to -0.447.
  CHECK(roll_gain(0.6, ft(2500.0)) == Approx(-0.4535).epsilon(1e-12));
}

TEST_CASE("gain schedules hold beyond the tables", "[fcs][schedule]") {
  CHECK(pitch_gain(1.2, 0.0) == Approx(-0.349));  // Mach 0.9 column above 0.9 (§2.2.2)
  CHECK(roll_gain(2.0, ft(10000.0)) == Approx(-0.312));
  CHECK(pitch_gain(0.2, 0.0) == Approx(-1.250));  // Mach 0.4 column below 0.4
  CHECK(roll_gain(0.0, 0.0) == Approx(-0.500));
  CHECK(pitch_gain(0.9, ft(65000.0)) == Approx(-1.250));  // above 50 000 ft
  CHECK(pitch_gain(0.8, -300.0) == Approx(-0.448));       // below sea level
  CHECK(pitch_gain(1.5, ft(-1000.0)) == Approx(-0.349));  // both at once
}

TEST_CASE("schedule_gains fills the config", "[fcs][schedule]") {
  FcsConfig base;
  base.sweep_deg = 54.0;
  const FcsConfig scheduled = schedule_gains(base, 0.7, 0.0);
  CHECK(scheduled.pitch_gain == Approx(-0.588));
  CHECK(scheduled.roll_gain == Approx(-0.386));
  CHECK(scheduled.sweep_deg == 54.0);
}

TEST_CASE("gain schedules reject non-finite flight conditions", "[fcs][schedule]") {
  CHECK_THROWS_AS(pitch_gain(std::nan(""), 0.0), ComputationError);
  CHECK_THROWS_AS(roll_gain(0.5, std::numeric_limits<double>::infinity()), ComputationError);
}

}  // namespace f111
