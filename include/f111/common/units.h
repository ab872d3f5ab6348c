#pragma once

// Physical constants and unit conversions used throughout f111sim.
//
// The library works in SI units and radians. The report (DSTO-RR-0129) and
// its users speak degrees, feet, knots and pounds; conversions to and from
// those happen only at the edges (database axes, scenario files, reports),
// always through the names below so that every conversion is visible.

namespace f111 {

// Radians to degrees, the report's "rd" (notation list).
inline constexpr double kDegPerRad = 57.29577951308232;
inline constexpr double kRadPerDeg = 1.0 / kDegPerRad;

// Gravitational acceleration, constant over altitude (report §2.2.1).
inline constexpr double kGravity_mps2 = 9.807;

// Feet to metres, the report's "fm".
inline constexpr double kMetresPerFoot = 0.3048;
inline constexpr double kFeetPerMetre = 1.0 / kMetresPerFoot;

// Pound-force to newtons as the report uses it: T = 4.448 T~ (Appendix D).
inline constexpr double kNewtonsPerPoundForce = 4.448;

// Fuel flow in lb/h to mass flow in kg/s as the report uses it:
// dm/dt = -mf / 7934.4 (eq. A36). The exact factor would be 7936.64; the
// report's value is kept so that fuel burn reproduces the report.
inline constexpr double kPoundsPerHourPerKgPerSecond = 7934.4;

// Pounds (mass) to kilograms.
inline constexpr double kKgPerPound = 0.45359237;

// Knots to metres per second; a nautical mile is 1852 m.
inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMpsPerKnot = kMetresPerNauticalMile / 3600.0;

// The units of what the console prints (report §UNITS): SI, or British
// (mass lb, airspeed kn, rate of climb ft/min, range nmi, thrust lbf, fuel
// flow lb/h). Altitude is always in feet, normal acceleration in g, and the
// library and the output files are SI whatever is chosen.
enum class UnitSystem { kSI, kBritish };

constexpr double deg_to_rad(double angle_deg) { return angle_deg * kRadPerDeg; }
constexpr double rad_to_deg(double angle_rad) { return angle_rad * kDegPerRad; }
constexpr double ft_to_m(double length_ft) { return length_ft * kMetresPerFoot; }
constexpr double m_to_ft(double length_m) { return length_m * kFeetPerMetre; }
constexpr double lbf_to_N(double force_lbf) { return force_lbf * kNewtonsPerPoundForce; }
constexpr double lbph_to_kgps(double flow_lbph) { return flow_lbph / kPoundsPerHourPerKgPerSecond; }
constexpr double lb_to_kg(double mass_lb) { return mass_lb * kKgPerPound; }
constexpr double kg_to_lb(double mass_kg) { return mass_kg / kKgPerPound; }
constexpr double kn_to_mps(double speed_kn) { return speed_kn * kMpsPerKnot; }
constexpr double mps_to_kn(double speed_mps) { return speed_mps / kMpsPerKnot; }
constexpr double N_to_lbf(double force_N) { return force_N / kNewtonsPerPoundForce; }
constexpr double m_to_nmi(double length_m) { return length_m / kMetresPerNauticalMile; }

}  // namespace f111
