#pragma once

// The report's standard atmosphere (Appendix B, eqs B1–B8): three
// exponential pressure fits, a linear temperature lapse to the tropopause at
// 36 069 ft and an isothermal layer above, with R = 286.7 and gamma = 1.4.
//
// The fits are reproduced exactly as printed, including their small steps
// at the layer boundaries (see docs/atmosphere.md); they are not smoothed.

namespace f111 {

struct AtmosphereConstants {
  // Layer boundaries of the pressure fits (eqs B1–B3), ft.
  static constexpr double kLayer2Base_ft = 16400.0;
  static constexpr double kLayer3Base_ft = 32800.0;
  // Base pressures and decay constants of eqs B1–B3.
  static constexpr double kSeaLevelPressure_Pa = 101325.0;
  static constexpr double kLayer2BasePressure_Pa = 54056.0;
  static constexpr double kLayer3BasePressure_Pa = 26504.0;
  static constexpr double kLayer1Decay_perft = 3.832e-5;
  static constexpr double kLayer2Decay_perft = 4.343e-5;
  static constexpr double kLayer3Decay_perft = 4.774e-5;
  // Temperature (eq. B4). The OCR prints the lapse as -1.9805e-3 K/ft with
  // "T = 288.16 - lt h", which would warm with height; the Appendix E check
  // (V = 237.74 m/s at M 0.7, 400 ft) needs temperature falling with height.
  static constexpr double kSeaLevelTemperature_K = 288.16;
  static constexpr double kLapseRate_Kperft = 1.9805e-3;
  static constexpr double kTropopause_ft = 36069.0;
  static constexpr double kStratosphereTemperature_K = 216.67;
  // Gas constant as the report gives it (eq. B5) and ratio of specific heats.
  static constexpr double kGasConstant_JperkgK = 286.7;
  static constexpr double kHeatCapacityRatio = 1.4;
  // Valid altitude range. The fits are good to well above the report's trim
  // limit of 50 000 ft; beyond 65 000 ft the single isothermal exponential
  // departs from the 1976 standard by more than 1.5 % in pressure.
  static constexpr double kMinAltitude_ft = 0.0;
  static constexpr double kMaxAltitude_ft = 65000.0;
};

struct AtmosphereSample {
  double pressure_Pa = 0.0;
  double temperature_K = 0.0;
  double density_kgpm3 = 0.0;
  double sound_speed_mps = 0.0;
};

// Atmosphere at a geopotential altitude in feet (the report's unit for
// altitude). Throws InputError, naming the value and the valid range, for an
// altitude outside [0, 65 000] ft or a non-finite one.
AtmosphereSample standard_atmosphere(double altitude_ft);

// As above, for altitude in metres (the library's internal unit).
AtmosphereSample standard_atmosphere_m(double altitude_m);

// Mach number from true airspeed (eq. B7).
double mach_number(const AtmosphereSample& air, double tas_mps);

// True airspeed from Mach number (inverse of eq. B7).
double true_airspeed_mps(const AtmosphereSample& air, double mach);

// Dynamic pressure (eq. B8): q = 0.5 gamma P M^2, identical to 0.5 rho V^2.
double dynamic_pressure_Pa(const AtmosphereSample& air, double mach);

// Whether an altitude is inside the valid range (no exception).
bool altitude_in_range_ft(double altitude_ft);

}  // namespace f111
