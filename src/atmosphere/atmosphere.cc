#include "f111/atmosphere/atmosphere.h"

#include <fmt/format.h>

#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

using C = AtmosphereConstants;

// eqs B1–B3
double pressure_Pa(double altitude_ft) {
  if (altitude_ft < C::kLayer2Base_ft) {
    return C::kSeaLevelPressure_Pa * std::exp(-C::kLayer1Decay_perft * altitude_ft);
  }
  if (altitude_ft < C::kLayer3Base_ft) {
    return C::kLayer2BasePressure_Pa *
           std::exp(-C::kLayer2Decay_perft * (altitude_ft - C::kLayer2Base_ft));
  }
  return C::kLayer3BasePressure_Pa *
         std::exp(-C::kLayer3Decay_perft * (altitude_ft - C::kLayer3Base_ft));
}

// eq. B4
double temperature_K(double altitude_ft) {
  if (altitude_ft < C::kTropopause_ft) {
    return C::kSeaLevelTemperature_K - C::kLapseRate_Kperft * altitude_ft;
  }
  return C::kStratosphereTemperature_K;
}

void require_valid_altitude(double altitude_ft) {
  if (!altitude_in_range_ft(altitude_ft)) {
    throw InputError(InputErrorDetail{
        .source = "atmosphere",
        .field = "altitude_ft",
        .value = fmt::format("{:g}", altitude_ft),
        .allowed = fmt::format("{:g} to {:g} ft", C::kMinAltitude_ft, C::kMaxAltitude_ft),
        .problem = "outside the range of the Appendix B atmosphere fits",
    });
  }
}

}  // namespace

bool altitude_in_range_ft(double altitude_ft) {
  return std::isfinite(altitude_ft) && altitude_ft >= C::kMinAltitude_ft &&
         altitude_ft <= C::kMaxAltitude_ft;
}

AtmosphereSample standard_atmosphere(double altitude_ft) {
  require_valid_altitude(altitude_ft);
  AtmosphereSample air;
  air.pressure_Pa = pressure_Pa(altitude_ft);
  air.temperature_K = temperature_K(altitude_ft);
  air.density_kgpm3 = air.pressure_Pa / (C::kGasConstant_JperkgK * air.temperature_K);  // eq. B5
  air.sound_speed_mps =
      std::sqrt(C::kHeatCapacityRatio * C::kGasConstant_JperkgK * air.temperature_K);  // eq. B6
  return air;
}

AtmosphereSample standard_atmosphere_m(double altitude_m) {
  return standard_atmosphere(m_to_ft(altitude_m));
}

double mach_number(const AtmosphereSample& air, double tas_mps) {
  return tas_mps / air.sound_speed_mps;
}

double true_airspeed_mps(const AtmosphereSample& air, double mach) {
  return mach * air.sound_speed_mps;
}

double dynamic_pressure_Pa(const AtmosphereSample& air, double mach) {
  return 0.5 * C::kHeatCapacityRatio * air.pressure_Pa * mach * mach;
}

}  // namespace f111
