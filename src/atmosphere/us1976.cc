#include "f111/atmosphere/us1976.h"

#include <fmt/format.h>

#include <cmath>

#include "f111/common/error.h"

namespace f111 {
namespace {

// US Standard Atmosphere 1976, Table 4 constants.
constexpr double kEarthRadius_m = 6356766.0;
constexpr double kStandardGravity_mps2 = 9.80665;
constexpr double kGasConstantAir_JperkgK = 287.05287;  // R* / M0
constexpr double kHeatCapacityRatio = 1.4;

struct Layer {
  double base_geopotential_m;
  double base_temperature_K;
  double lapse_Kperm;
  double base_pressure_Pa;
};

// The first three layers (to 32 km geopotential).
constexpr Layer kLayers[] = {
    {0.0, 288.15, -0.0065, 101325.0},
    {11000.0, 216.65, 0.0, 22632.06},
    {20000.0, 216.65, 0.001, 5474.889},
};
constexpr double kTopGeopotential_m = 32000.0;

double layer_pressure_Pa(const Layer& layer, double geopotential_m) {
  const double dh = geopotential_m - layer.base_geopotential_m;
  const double g_over_r = kStandardGravity_mps2 / kGasConstantAir_JperkgK;
  if (layer.lapse_Kperm == 0.0) {
    return layer.base_pressure_Pa * std::exp(-g_over_r * dh / layer.base_temperature_K);
  }
  const double t = layer.base_temperature_K + layer.lapse_Kperm * dh;
  return layer.base_pressure_Pa *
         std::pow(layer.base_temperature_K / t, g_over_r / layer.lapse_Kperm);
}

}  // namespace

AtmosphereSample us1976_atmosphere_m(double geometric_altitude_m) {
  const double geopotential_m =
      kEarthRadius_m * geometric_altitude_m / (kEarthRadius_m + geometric_altitude_m);
  if (!std::isfinite(geometric_altitude_m) || geometric_altitude_m < 0.0 ||
      geopotential_m > kTopGeopotential_m) {
    throw InputError(InputErrorDetail{
        .source = "us1976 atmosphere",
        .field = "geometric_altitude_m",
        .value = fmt::format("{:g}", geometric_altitude_m),
        .allowed = "0 to 32 000 m geopotential",
        .problem = "outside the implemented layers",
    });
  }
  const Layer* layer = &kLayers[0];
  for (const Layer& candidate : kLayers) {
    if (geopotential_m >= candidate.base_geopotential_m) {
      layer = &candidate;
    }
  }
  AtmosphereSample air;
  air.temperature_K = layer->base_temperature_K +
                      layer->lapse_Kperm * (geopotential_m - layer->base_geopotential_m);
  air.pressure_Pa = layer_pressure_Pa(*layer, geopotential_m);
  air.density_kgpm3 = air.pressure_Pa / (kGasConstantAir_JperkgK * air.temperature_K);
  air.sound_speed_mps = std::sqrt(kHeatCapacityRatio * kGasConstantAir_JperkgK * air.temperature_K);
  return air;
}

}  // namespace f111
