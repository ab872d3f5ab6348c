// Links the installed f111sim library and evaluates the report's atmosphere
// at the Appendix E condition (400 ft, Mach 0.7).
#include <cmath>
#include <iostream>

#include "f111/atmosphere/atmosphere.h"

int main() {
  const f111::AtmosphereSample air = f111::standard_atmosphere(400.0);
  const double tas_mps = f111::true_airspeed_mps(air, 0.7);
  std::cout << "tas_mps " << tas_mps << '\n';
  return std::abs(tas_mps - 237.74) < 0.01 ? 0 : 1;
}
