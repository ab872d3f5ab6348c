#include "f111/aircraft/aircraft.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/gain_schedule.h"
#include "f111/sim/rk4.h"

namespace f111 {
namespace {

constexpr double kMinSweep_deg = 16.0;
constexpr double kMaxSweep_deg = 72.5;

const AircraftConfig& validated(const AircraftConfig& config) {
  if (!(config.sweep_deg >= kMinSweep_deg && config.sweep_deg <= kMaxSweep_deg)) {
    throw InputError({.source = "aircraft",
                      .field = "sweep_deg",
                      .value = fmt::format("{:g}", config.sweep_deg),
                      .allowed = "16 to 72.5 deg",
                      .problem = "wing sweep outside the F-111C's range"});
  }
  if (!(config.weapons_drag_index >= 0.0 && std::isfinite(config.weapons_drag_index))) {
    throw InputError({.source = "aircraft",
                      .field = "drag_index",
                      .value = fmt::format("{:g}", config.weapons_drag_index),
                      .allowed = "a finite number >= 0",
                      .problem = "weapons drag index must not be negative"});
  }
  return config;
}

void require_in_domain(const AirframeState& airframe) {
  const double altitude_ft = m_to_ft(airframe.altitude_m);
  if (!altitude_in_range_ft(altitude_ft)) {
    throw ComputationError(fmt::format(
        "altitude {:.1f} ft left the atmosphere model's range (0 to 65000 ft)", altitude_ft));
  }
  if (!(airframe.tas_mps > 1.0) || !std::isfinite(airframe.tas_mps)) {
    throw ComputationError(fmt::format("true airspeed {:g} m/s is not flyable", airframe.tas_mps));
  }
  if (!std::isfinite(airframe.alpha_rad) || !std::isfinite(airframe.beta_rad)) {
    throw ComputationError("angle of attack or sideslip is not finite");
  }
}

FcsSensors sense(const AirframeState& airframe, const AirframeDerivatives& motion) {
  FcsSensors sensors;
  sensors.tas_mps = airframe.tas_mps;
  sensors.alpha_rad = airframe.alpha_rad;
  sensors.alpha_dot_radps = motion.alpha_dot_radps;
  sensors.beta_dot_radps = motion.beta_dot_radps;
  sensors.p_radps = airframe.p_radps;
  sensors.q_radps = airframe.q_radps;
  sensors.r_radps = airframe.r_radps;
  sensors.p_dot_radps2 = motion.p_dot_radps2;
  sensors.q_dot_radps2 = motion.q_dot_radps2;
  sensors.r_dot_radps2 = motion.r_dot_radps2;
  sensors.phi_rad = airframe.phi_rad;
  sensors.theta_rad = airframe.theta_rad;
  return sensors;
}

FcsState add_scaled_fcs(const FcsState& state, double h, const FcsState& rate) {
  FcsState out = state;
  for (const FcsStateField& field : kFcsStateFields) {
    out.*field.member += h * (rate.*field.member);
  }
  return out;
}

}  // namespace

AircraftModel::AircraftModel(std::shared_ptr<const AircraftDatabase> database,
                             AircraftConfig config)
    : database_(std::move(database)),
      config_(validated(config)),
      swept_(database_->prepare(config_.sweep_deg)) {}

void evaluate(const AircraftModel& model, const AircraftState& state, const PilotInputs& inputs,
              AircraftScratch& scratch, AircraftDerivative& out) {
  const AirframeState& airframe = state.airframe;
  require_in_domain(airframe);
  AircraftOutputs& o = out.outputs;

  o.air = standard_atmosphere_m(airframe.altitude_m);
  o.mach = mach_number(o.air, airframe.tas_mps);
  o.dynamic_pressure_Pa = dynamic_pressure_Pa(o.air, o.mach);
  o.surfaces = surfaces(state.fcs);  // D1–D4

  o.condition.altitude_m = airframe.altitude_m;
  o.condition.mach = o.mach;
  o.condition.alpha_rad = airframe.alpha_rad;
  o.condition.elevator_rad = o.surfaces.elevator_rad;
  o.condition.aileron_rad = o.surfaces.aileron_rad;
  o.condition.rudder_rad = o.surfaces.rudder_rad;
  o.condition.spoiler_rad = o.surfaces.spoiler_rad;
  o.condition.throttle_lagged = state.fcs.x51;  // D5

  const SweptDatabase& database = model.database();
  // Table 2 at the current mass; the moments are referred to its cg.
  o.mass_properties = database.mass_properties(airframe.mass_kg);
  database.evaluate(o.condition, o.mass_properties, o.aero, scratch.lookup);
  o.propulsion = database.propulsion(airframe.altitude_m, o.mach, state.fcs.x51, scratch.lookup);

  AirframeForcesInput forces;
  forces.aero = o.aero;
  forces.surfaces = o.surfaces;
  forces.propulsion = o.propulsion;
  forces.mass_properties = o.mass_properties;
  forces.dynamic_pressure_Pa = o.dynamic_pressure_Pa;
  forces.weapons_drag_index = model.config().weapons_drag_index;
  o.airframe = airframe_derivatives(airframe, forces, model.config().geometry);

  // The CAS gains follow the instantaneous Mach number and altitude (§2.2.2).
  FcsConfig fcs_config;
  fcs_config.sweep_deg = model.config().sweep_deg;
  fcs_config.accelerometer_x_m = model.config().geometry.accelerometer_x_m;
  fcs_config.accelerometer_z_m = model.config().geometry.accelerometer_z_m;
  o.fcs_config = schedule_gains(fcs_config, o.mach, airframe.altitude_m);
  const FcsSensors sensors = sense(airframe, o.airframe);
  o.fcs = fcs_signals(state.fcs, inputs, sensors, o.fcs_config);

  out.rates.airframe = o.airframe.rates;
  if (!model.config().burn_fuel) {
    out.rates.airframe.mass_kg = 0.0;
  }
  out.rates.fcs = fcs_derivatives_from_signals(state.fcs, o.fcs, sensors, o.fcs_config);
}

AircraftState derivatives(const AircraftModel& model, const AircraftState& state,
                          const PilotInputs& inputs, AircraftScratch& scratch) {
  AircraftDerivative derivative;
  evaluate(model, state, inputs, scratch, derivative);
  return derivative.rates;
}

AircraftState add_scaled(const AircraftState& state, double h, const AircraftState& rate) {
  return {add_scaled(state.airframe, h, rate.airframe), add_scaled_fcs(state.fcs, h, rate.fcs)};
}

AircraftState rk4_step(const AircraftModel& model, const AircraftState& state,
                       const PilotInputs& inputs, double dt_s, AircraftScratch& scratch) {
  auto derivative = [&](const AircraftState& x) { return derivatives(model, x, inputs, scratch); };
  auto step = [](const AircraftState& x, double h, const AircraftState& dx) {
    return add_scaled(x, h, dx);
  };
  return rk4_step(state, dt_s, derivative, step);
}

}  // namespace f111
