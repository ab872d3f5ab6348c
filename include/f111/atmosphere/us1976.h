#pragma once

#include "f111/atmosphere/atmosphere.h"

// The 1976 US Standard Atmosphere below 32 km geometric altitude, as an
// independent reference against which the report's curve fits (Appendix B)
// are measured in docs/atmosphere.md. Not used by the flight model.

namespace f111 {

// Geometric altitude in metres, 0 to 32 000 m; throws InputError outside.
AtmosphereSample us1976_atmosphere_m(double geometric_altitude_m);

}  // namespace f111
