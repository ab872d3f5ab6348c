#pragma once

// Net thrust and fuel flow of the two TF30-class engines (report §2.2.5,
// Figure 5, Table D1 last rows) from a single-stream equivalent-jet model:
//
//   F = ṁ (V_j − V0),   V_j² = 2 cp T_tj (1 − NPR^(−(γ−1)/γ)),
//   ṁ = ṁ_c(x) δ0/√θ0,  T_tj = T_c(x) θ0,  NPR = NPR_c(x) δ0/δ,
//
// i.e. a fixed corrected operating point for each throttle position, with a
// theta break above which airflow and jet temperature are limited. Fuel flow
// follows from the energy balance of the main burner and the afterburner.
// The jet parameters are fitted so that the static sea-level thrust of both
// engines is the report's nominal 17 700 lbf (military) and 34 100 lbf
// (maximum afterburner, §2.1). docs/database.md ("Propulsion") has the numbers.

#include <algorithm>
#include <cmath>

#include "f111/atmosphere/atmosphere.h"
#include "f111/common/units.h"
#include "geometry.h"

namespace f111::gen {

struct EngineConstants {
  static constexpr double kMilitaryThrust_lbf = 17700.0;  // report §2.1, both engines
  static constexpr double kMaxThrust_lbf = 34100.0;
  static constexpr double kAirflow_kgps = 218.0;  // both engines, about 110 kg/s each
  static constexpr double kJetCp_JperkgK = 1150.0;
  static constexpr double kJetGamma = 1.33;
  static constexpr double kMilitaryJetTemperature_K = 575.0;  // mixed fan + core exhaust
  static constexpr double kIdleJetTemperature_K = 400.0;      // throttle position 1
  static constexpr double kIdleAirflowFraction = 0.45;
  static constexpr double kIdlePressureFraction = 0.25;  // of (NPR_mil − 1)
  static constexpr double kLightOffFraction = 0.08;      // min AB: 8 % of the AB temperature rise
  static constexpr double kThetaBreak = 1.10;            // throttle ratio TR
  static constexpr double kThetaBreakAirflowLoss = 3.0;  // k in 1 − k (θ0 − TR)/θ0
  static constexpr double kStandardTemperature_K = 288.15;
  static constexpr double kFuelHeatingValue_Jperkg = 43.0e6;
  static constexpr double kBurnerEfficiency = 0.98;
  static constexpr double kAfterburnerEfficiency = 0.95;
  static constexpr double kAfterburnerCp_JperkgK = 1200.0;
  // Throttle positions (§2.2.5): 1..5 dry, five rings on 6–7, 8–9, 10–11, 12–13, 14–15.
  static constexpr double kMilitaryPosition = 5.0;
  static constexpr int kRings = 5;
  // Within a ring the afterburner progress p rises by kRingSpan; lighting the
  // next ring adds kRingJump (minimum ring fuel flow); 5 kRingSpan + 4 kRingJump = 1.
  static constexpr double kRingSpan = 1.0 / 7.0;
  static constexpr double kRingJump = 1.0 / 14.0;
};

inline double expansion_term(double pressure_ratio) {
  const double exponent = (EngineConstants::kJetGamma - 1.0) / EngineConstants::kJetGamma;
  return 1.0 - std::pow(pressure_ratio, -exponent);
}

// Nozzle pressure ratio at military power that gives 17 700 lbf statically
// with the assumed airflow and jet temperature.
inline double military_pressure_ratio() {
  using E = EngineConstants;
  const double jet_velocity = lbf_to_N(E::kMilitaryThrust_lbf) / E::kAirflow_kgps;
  const double term =
      jet_velocity * jet_velocity / (2.0 * E::kJetCp_JperkgK * E::kMilitaryJetTemperature_K);
  const double exponent = (E::kJetGamma - 1.0) / E::kJetGamma;
  return std::pow(1.0 - term, -1.0 / exponent);
}

// Jet temperature at maximum afterburner for 34 100 lbf statically.
inline double max_afterburner_temperature_K() {
  using E = EngineConstants;
  const double ratio = E::kMaxThrust_lbf / E::kMilitaryThrust_lbf;
  return E::kMilitaryJetTemperature_K * ratio * ratio;
}

// The corrected operating point set by the (lagged) throttle position.
struct EngineSetting {
  double airflow_fraction = 1.0;   // of kAirflow_kgps
  double pressure_ratio = 1.0;     // corrected NPR
  double jet_temperature_K = 0.0;  // corrected (sea-level static) T_tj
  double dry_jet_temperature_K = 0.0;
};

// Afterburner progress p in [0, 1] for a position in [6, 15], with the
// lighting jumps between rings. Positions inside a gap (5–6, 7–8, …) are not
// asked for here: the tables interpolate across the gaps (§2.2.5).
inline double afterburner_progress(double position) {
  using E = EngineConstants;
  const double ring = std::clamp(std::floor((position - 6.0) / 2.0), 0.0, E::kRings - 1.0);
  const double within = std::clamp(position - (6.0 + 2.0 * ring), 0.0, 1.0);
  return ring * (E::kRingSpan + E::kRingJump) + within * E::kRingSpan;
}

inline EngineSetting engine_setting(double position, double dry_exponent) {
  using E = EngineConstants;
  const double npr_mil = military_pressure_ratio();
  EngineSetting s;
  if (position <= E::kMilitaryPosition) {
    const double u = std::clamp((position - 1.0) / (E::kMilitaryPosition - 1.0), 0.0, 1.0);
    const double power = std::pow(u, dry_exponent);
    s.airflow_fraction = E::kIdleAirflowFraction + (1.0 - E::kIdleAirflowFraction) * power;
    s.pressure_ratio = 1.0 + (npr_mil - 1.0) * (E::kIdlePressureFraction +
                                                (1.0 - E::kIdlePressureFraction) * power);
    s.jet_temperature_K = E::kIdleJetTemperature_K +
                          (E::kMilitaryJetTemperature_K - E::kIdleJetTemperature_K) * power;
    s.dry_jet_temperature_K = s.jet_temperature_K;
    return s;
  }
  const double t_max = max_afterburner_temperature_K();
  const double rise = t_max - E::kMilitaryJetTemperature_K;
  const double t_light = E::kMilitaryJetTemperature_K + E::kLightOffFraction * rise;
  s.pressure_ratio = npr_mil;  // the nozzle opens to hold the engine on its military point
  s.jet_temperature_K = t_light + (t_max - t_light) * afterburner_progress(position);
  s.dry_jet_temperature_K = E::kMilitaryJetTemperature_K;
  return s;
}

struct EnginePoint {
  double thrust_lbf = 0.0;
  double fuel_flow_lbph = 0.0;
};

inline EnginePoint engine_point(double altitude_ft, double mach, double position,
                                double dry_exponent) {
  using E = EngineConstants;
  const AtmosphereSample air = standard_atmosphere(altitude_ft);
  const AtmosphereSample sea = standard_atmosphere(0.0);
  const double ram = 1.0 + 0.2 * mach * mach;
  const double delta = air.pressure_Pa / sea.pressure_Pa;
  const double theta = air.temperature_K / E::kStandardTemperature_K;
  const double delta0 = delta * std::pow(ram, 3.5);
  const double theta0 = theta * ram;
  const EngineSetting s = engine_setting(position, dry_exponent);

  const double airflow_limit =
      theta0 > E::kThetaBreak ? 1.0 - E::kThetaBreakAirflowLoss * (theta0 - E::kThetaBreak) / theta0
                              : 1.0;
  const double temperature_scale = std::min(theta0, E::kThetaBreak);
  const double airflow =
      E::kAirflow_kgps * s.airflow_fraction * airflow_limit * delta0 / std::sqrt(theta0);
  const double jet_temperature = s.jet_temperature_K * temperature_scale;
  const double nozzle_ratio = s.pressure_ratio * delta0 / delta;
  const double jet_velocity =
      std::sqrt(2.0 * E::kJetCp_JperkgK * jet_temperature * expansion_term(nozzle_ratio));
  const double flight_velocity = mach * air.sound_speed_mps;
  const double thrust_N = airflow * (jet_velocity - flight_velocity);

  // Energy balance: main burner from inlet total temperature to the dry jet
  // temperature, afterburner from there to the jet temperature.
  const double inlet_temperature = E::kStandardTemperature_K * theta0;
  const double dry_temperature = s.dry_jet_temperature_K * temperature_scale;
  const double main_fuel = airflow * E::kJetCp_JperkgK * (dry_temperature - inlet_temperature) /
                           (E::kBurnerEfficiency * E::kFuelHeatingValue_Jperkg);
  const double ab_fuel = airflow * E::kAfterburnerCp_JperkgK * (jet_temperature - dry_temperature) /
                         (E::kAfterburnerEfficiency * E::kFuelHeatingValue_Jperkg);
  return {thrust_N / kNewtonsPerPoundForce, (main_fuel + ab_fuel) * kPoundsPerHourPerKgPerSecond};
}

}  // namespace f111::gen
