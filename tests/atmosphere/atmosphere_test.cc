#include "f111/atmosphere/atmosphere.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "f111/atmosphere/us1976.h"
#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

using C = AtmosphereConstants;

TEST_CASE("Appendix E: 400 ft at Mach 0.7 is 237.74 m/s") {
  const AtmosphereSample air = standard_atmosphere(400.0);
  // Hand evaluation of B1, B4, B6 at 400 ft.
  const double expected_p = 101325.0 * std::exp(-3.832e-5 * 400.0);
  const double expected_t = 288.16 - 1.9805e-3 * 400.0;
  CHECK(air.pressure_Pa == Approx(expected_p).epsilon(1e-12));
  CHECK(air.temperature_K == Approx(expected_t).epsilon(1e-12));
  CHECK(air.pressure_Pa == Approx(99783.7).margin(0.1));
  CHECK(air.temperature_K == Approx(287.3678).margin(1e-4));
  CHECK(true_airspeed_mps(air, 0.7) == Approx(237.74).margin(0.01));
  // The trim printout's 237.744 m/s is 0.008 m/s above M 0.7 exactly.
  CHECK(mach_number(air, 237.744) == Approx(0.7).margin(5e-5));
}

TEST_CASE("density, sound speed and dynamic pressure follow B5, B6, B8") {
  for (double h_ft : {0.0, 400.0, 10000.0, 25000.0, 36069.0, 50000.0, 65000.0}) {
    const AtmosphereSample air = standard_atmosphere(h_ft);
    CHECK(air.density_kgpm3 == Approx(air.pressure_Pa / (286.7 * air.temperature_K)));
    CHECK(air.sound_speed_mps == Approx(std::sqrt(1.4 * 286.7 * air.temperature_K)));
    const double mach = 0.8;
    const double v = true_airspeed_mps(air, mach);
    // 0.5 gamma P M^2 equals 0.5 rho V^2 (eq. B8).
    CHECK(dynamic_pressure_Pa(air, mach) == Approx(0.5 * air.density_kgpm3 * v * v).epsilon(1e-12));
  }
}

TEST_CASE("sea level values") {
  const AtmosphereSample air = standard_atmosphere(0.0);
  CHECK(air.pressure_Pa == 101325.0);
  CHECK(air.temperature_K == 288.16);
  CHECK(air.density_kgpm3 == Approx(1.2265).margin(1e-4));
  // sqrt(1.4 x 286.7 x 288.16): the report's R, not 287.05.
  CHECK(air.sound_speed_mps == Approx(340.0907).margin(1e-4));
}

TEST_CASE("pressure is continuous to within the fits' own steps at 16 400 and 32 800 ft") {
  constexpr double kBelow = 1e-6;
  // The printed base pressures differ slightly from the lower layer's fit
  // evaluated at the boundary: 54048.7 vs 54056 Pa and 26516.5 vs 26504 Pa.
  const double below_16k = standard_atmosphere(C::kLayer2Base_ft - kBelow).pressure_Pa;
  const double at_16k = standard_atmosphere(C::kLayer2Base_ft).pressure_Pa;
  CHECK(at_16k == 54056.0);
  CHECK(below_16k == Approx(101325.0 * std::exp(-3.832e-5 * 16400.0)).epsilon(1e-9));
  CHECK(std::abs(at_16k - below_16k) < 8.0);
  CHECK(std::abs(at_16k - below_16k) / at_16k < 1.5e-4);

  const double below_32k = standard_atmosphere(C::kLayer3Base_ft - kBelow).pressure_Pa;
  const double at_32k = standard_atmosphere(C::kLayer3Base_ft).pressure_Pa;
  CHECK(at_32k == 26504.0);
  CHECK(std::abs(at_32k - below_32k) < 13.0);
  CHECK(std::abs(at_32k - below_32k) / at_32k < 5e-4);

  // Temperature: the lapse reaches 216.725 K at the tropopause, against the
  // isothermal 216.67 K above it.
  const double t_below = standard_atmosphere(C::kTropopause_ft - kBelow).temperature_K;
  const double t_at = standard_atmosphere(C::kTropopause_ft).temperature_K;
  CHECK(t_at == 216.67);
  CHECK(t_below == Approx(288.16 - 1.9805e-3 * 36069.0).epsilon(1e-9));
  CHECK(std::abs(t_below - t_at) < 0.06);
}

TEST_CASE("temperature falls with height below the tropopause and pressure always falls") {
  double last_p = std::numeric_limits<double>::infinity();
  double last_t = std::numeric_limits<double>::infinity();
  for (double h_ft = 0.0; h_ft <= 36000.0; h_ft += 500.0) {
    const AtmosphereSample air = standard_atmosphere(h_ft);
    CHECK(air.temperature_K < last_t);
    CHECK(air.pressure_Pa < last_p);
    last_t = air.temperature_K;
    last_p = air.pressure_Pa;
  }
}

TEST_CASE("altitudes outside 0 to 65 000 ft are rejected with the value and the range") {
  for (double bad : {-1.0, 65000.5, 1e6, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    try {
      (void)standard_atmosphere(bad);
      FAIL("no error for altitude " << bad);
    } catch (const InputError& error) {
      const std::string message = error.what();
      CHECK(message.find("altitude_ft") != std::string::npos);
      CHECK(message.find("0 to 65000 ft") != std::string::npos);
      CHECK(error.detail().value == fmt::format("{:g}", bad));
    }
  }
  CHECK_NOTHROW(standard_atmosphere(0.0));
  CHECK_NOTHROW(standard_atmosphere(65000.0));
  CHECK_THROWS_AS(standard_atmosphere_m(ft_to_m(70000.0)), InputError);
}

TEST_CASE("metre entry point matches the foot one") {
  const AtmosphereSample a = standard_atmosphere_m(3048.0);
  const AtmosphereSample b = standard_atmosphere(10000.0);
  CHECK(a.pressure_Pa == Approx(b.pressure_Pa).epsilon(1e-14));
}

TEST_CASE("US 1976 reference reproduces its published values") {
  // Published 1976 US Standard Atmosphere values (geometric altitude).
  const AtmosphereSample sl = us1976_atmosphere_m(0.0);
  CHECK(sl.pressure_Pa == Approx(101325.0));
  CHECK(sl.temperature_K == Approx(288.15));
  CHECK(sl.density_kgpm3 == Approx(1.2250).margin(1e-4));
  const AtmosphereSample h5 = us1976_atmosphere_m(5000.0);
  CHECK(h5.pressure_Pa == Approx(54048.0).margin(2.0));
  CHECK(h5.temperature_K == Approx(255.68).margin(0.01));
  const AtmosphereSample h11 = us1976_atmosphere_m(11000.0);
  CHECK(h11.pressure_Pa == Approx(22699.9).margin(2.0));
  const AtmosphereSample h15 = us1976_atmosphere_m(15000.0);
  CHECK(h15.pressure_Pa == Approx(12111.8).margin(2.0));
  CHECK(h15.temperature_K == Approx(216.65).margin(0.01));
}

TEST_CASE("the report's fit stays close to the 1976 standard from 0 to 50 000 ft") {
  double worst_p = 0.0;
  double worst_t = 0.0;
  double worst_rho = 0.0;
  for (double h_ft = 0.0; h_ft <= 50000.0; h_ft += 250.0) {
    const AtmosphereSample fit = standard_atmosphere(h_ft);
    const AtmosphereSample ref = us1976_atmosphere_m(ft_to_m(h_ft));
    worst_p = std::max(worst_p, std::abs(fit.pressure_Pa / ref.pressure_Pa - 1.0));
    worst_t = std::max(worst_t, std::abs(fit.temperature_K / ref.temperature_K - 1.0));
    worst_rho = std::max(worst_rho, std::abs(fit.density_kgpm3 / ref.density_kgpm3 - 1.0));
  }
  INFO("worst relative departures: pressure " << worst_p << ", temperature " << worst_t
                                              << ", density " << worst_rho);
  // The bounds docs/atmosphere.md states (worst case near 25 000 ft).
  CHECK(worst_p < 0.012);
  CHECK(worst_t < 0.0005);
  CHECK(worst_rho < 0.011);
}

}  // namespace
}  // namespace f111
