#include "f111/aircraft/aircraft.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "f111/aircraft/state_vector.h"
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

// The FCS forms its accelerometer signals from α̇ and β̇ (C20, C39), which is
// specific force in still air. In moving air A3 and A4 also carry the wind's
// specific force f (docs/environment.md), which an accelerometer does not
// feel: the FCS gets the α̇ and β̇ without it.
void remove_wind_from_accelerometers(const AirframeState& airframe,
                                     const AirframeDerivatives& motion, FcsSensors& sensors) {
  const BodyVector& f = motion.wind_specific_force_body_mps2;
  const double sa = motion.trig.alpha.s, ca = motion.trig.alpha.c;
  const double sb = motion.trig.beta.s, cb = motion.trig.beta.c;
  const double along_zs = -sa * f.x + ca * f.z;
  const double along_yw = -ca * sb * f.x + cb * f.y - sa * sb * f.z;
  sensors.alpha_dot_radps -= along_zs / (airframe.tas_mps * cb);
  sensors.beta_dot_radps -= along_yw / airframe.tas_mps;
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

// The sensed angles are the airframe's α, φ and θ, whose sines and cosines
// the airframe equations computed already (std::sin and std::cos agree bit
// for bit with the sincos the compiler merges them into).
SensedAngleTrig sensed_trig(const AirframeDerivatives& motion) {
  const AirframeStateTrig& t = motion.trig;
  return {
      .sin_alpha = t.alpha.s, .cos_alpha = t.alpha.c, .sin_phi = t.phi.s, .cos_theta = t.theta.c};
}

// Field by field over kFcsStateFields, unrolled at compile time so that
// each member is addressed directly (and state is read field by field, not
// copied whole just after it was stored).
template <std::size_t... I>
FcsState add_scaled_fcs(const FcsState& state, double h, const FcsState& rate,
                        std::index_sequence<I...> /*fields*/) {
  FcsState out;
  ((out.*kFcsStateFields[I].member =
        state.*kFcsStateFields[I].member + h * (rate.*kFcsStateFields[I].member)),
   ...);
  return out;
}

FcsState add_scaled_fcs(const FcsState& state, double h, const FcsState& rate) {
  return add_scaled_fcs(state, h, rate, std::make_index_sequence<kFcsStateCount>{});
}

// RK4's combination of one part of the state in one pass, each field summed
// as rk4_combination sums it: ((((x + dt/6 k1) + dt/3 k2) + dt/3 k3) + dt/6 k4).
template <const auto& kFields, class Part, std::size_t... I>
Part rk4_combination_of(const Part& x, double dt_s, const Part& k1, const Part& k2, const Part& k3,
                        const Part& k4, std::index_sequence<I...> /*fields*/) {
  const double sixth = dt_s / 6.0;
  const double third = dt_s / 3.0;
  Part out;
  ((out.*kFields[I].member = x.*kFields[I].member + sixth * (k1.*kFields[I].member) +
                             third * (k2.*kFields[I].member) + third * (k3.*kFields[I].member) +
                             sixth * (k4.*kFields[I].member)),
   ...);
  return out;
}

// rk4_combination(x, dt_s, k1, k2, k3, k4, add_scaled), bit for bit, without
// the three intermediate states.
AircraftState aircraft_rk4_combination(const AircraftState& x, double dt_s, const AircraftState& k1,
                                       const AircraftState& k2, const AircraftState& k3,
                                       const AircraftState& k4) {
  return {rk4_combination_of<kAirframeStateFields>(x.airframe, dt_s, k1.airframe, k2.airframe,
                                                   k3.airframe, k4.airframe,
                                                   std::make_index_sequence<kAirframeStateCount>{}),
          rk4_combination_of<kFcsStateFields>(x.fcs, dt_s, k1.fcs, k2.fcs, k3.fcs, k4.fcs,
                                              std::make_index_sequence<kFcsStateCount>{})};
}

}  // namespace

AircraftModel::AircraftModel(std::shared_ptr<const AircraftDatabase> database,
                             AircraftConfig config)
    : database_(std::move(database)),
      config_(validated(config)),
      swept_(database_->prepare(config_.sweep_deg)) {}

namespace {

// The configuration the gain schedule starts from (sweep, accelerometer).
FcsConfig unscheduled_fcs_config(const AircraftConfig& config) {
  FcsConfig fcs_config;
  fcs_config.sweep_deg = config.sweep_deg;
  fcs_config.accelerometer_x_m = config.geometry.accelerometer_x_m;
  fcs_config.accelerometer_z_m = config.geometry.accelerometer_z_m;
  return fcs_config;
}

// The derivative of every state, and in o everything computed on the way.
//
// Each intermediate is a local initialised straight from the function that
// computes it, and o is filled at the end: copying a struct just after its
// producer stored it field by field costs a store-forwarding stall per
// copy, which on this path added up to more than the copies themselves.
// `air_mass` is null in still air (and for a still motion: the report's path).
// `o` is null where nobody reads the outputs (RK4's later stages): the same
// rates, without the copies.
AircraftState rates_and_outputs(const AircraftModel& model, const AircraftState& state,
                                const PilotInputs& inputs, const AirMassMotion* air_mass,
                                AircraftScratch& scratch, AircraftOutputs* o) {
  const AirframeState& airframe = state.airframe;
  const AircraftConfig& config = model.config();
  require_in_domain(airframe);
  const FcsConfig fcs_base = unscheduled_fcs_config(config);

  const AtmosphereSample air = standard_atmosphere_m(airframe.altitude_m);
  const double mach = mach_number(air, airframe.tas_mps);
  const SurfaceDeflections deflections = surfaces(state.fcs);  // D1–D4
  const FlightCondition condition{.altitude_m = airframe.altitude_m,
                                  .mach = mach,
                                  .alpha_rad = airframe.alpha_rad,
                                  .elevator_rad = deflections.elevator_rad,
                                  .aileron_rad = deflections.aileron_rad,
                                  .rudder_rad = deflections.rudder_rad,
                                  .spoiler_rad = deflections.spoiler_rad,
                                  .throttle_lagged = state.fcs.x51};  // D5

  const SweptDatabase& database = model.database();
  // Table 2 at the current mass; the moments are referred to its cg.
  AirframeForcesInput forces{.aero = {},
                             .surfaces = deflections,
                             .propulsion = {},
                             .mass_properties = database.mass_properties(airframe.mass_kg),
                             .dynamic_pressure_Pa = dynamic_pressure_Pa(air, mach),
                             .weapons_drag_index = config.weapons_drag_index};
  database.evaluate(condition, forces.mass_properties, forces.aero, scratch.lookup);
  forces.propulsion = database.propulsion(airframe.altitude_m, mach, state.fcs.x51, scratch.lookup);
  if (air_mass != nullptr && is_still(*air_mass)) {
    air_mass = nullptr;
  }
  const AirframeEvaluation what =
      o == nullptr ? AirframeEvaluation::kRatesOnly : AirframeEvaluation::kFull;
  const AirframeDerivatives motion =
      air_mass == nullptr
          ? airframe_derivatives(airframe, forces, config.geometry, what)
          : airframe_derivatives(airframe, forces, config.geometry, *air_mass, what);

  // The CAS gains follow the instantaneous Mach number and altitude (§2.2.2).
  const FcsConfig fcs_config = schedule_gains(fcs_base, mach, airframe.altitude_m);
  FcsSensors sensors = sense(airframe, motion);
  if (air_mass != nullptr) {
    remove_wind_from_accelerometers(airframe, motion, sensors);
  }
  const FcsSignals signals =
      fcs_signals(state.fcs, inputs, sensors, sensed_trig(motion), fcs_config);

  if (o != nullptr) {
    o->air = air;
    o->mach = mach;
    o->dynamic_pressure_Pa = forces.dynamic_pressure_Pa;
    o->condition = condition;
    o->aero = forces.aero;
    o->propulsion = forces.propulsion;
    o->mass_properties = forces.mass_properties;
    o->surfaces = deflections;
    o->fcs_config = fcs_config;
    o->fcs = signals;
    o->airframe = motion;
    o->air_mass = air_mass == nullptr ? AirMassMotion{} : *air_mass;
  }

  AirframeState airframe_rates = motion.rates;
  if (!config.burn_fuel) {
    airframe_rates.mass_kg = 0.0;
  }
  return {airframe_rates, fcs_derivatives_from_signals(state.fcs, signals, sensors, fcs_config)};
}

// The derivative at a state whose outputs are already known, for other pilot
// inputs. The inputs reach the derivative only through the FCS signals:
// the surfaces and the lagged lever the airframe part reads are FCS states,
// and the gain schedule follows Mach number and altitude (§2.2.2). So the
// atmosphere, the tables, the propulsion, the airframe equations, the gains
// and the sensors all come from `at_state`, and only the FCS signals and
// their derivatives are computed again: the same functions of the same
// values as rates_and_outputs, so the result is bit-identical to it.
AircraftState rates_for_inputs(const AircraftModel& model, const AircraftState& state,
                               const PilotInputs& inputs, const AircraftOutputs& at_state) {
  const FcsSensors sensors = sense(state.airframe, at_state.airframe);
  const FcsSignals signals =
      fcs_signals(state.fcs, inputs, sensors, sensed_trig(at_state.airframe), at_state.fcs_config);
  AirframeState airframe_rates = at_state.airframe.rates;
  if (!model.config().burn_fuel) {
    airframe_rates.mass_kg = 0.0;
  }
  return {airframe_rates,
          fcs_derivatives_from_signals(state.fcs, signals, sensors, at_state.fcs_config)};
}

}  // namespace

void evaluate(const AircraftModel& model, const AircraftState& state, const PilotInputs& inputs,
              AircraftScratch& scratch, AircraftDerivative& out) {
  out.rates = rates_and_outputs(model, state, inputs, nullptr, scratch, &out.outputs);
}

void evaluate(const AircraftModel& model, const AircraftState& state, const PilotInputs& inputs,
              const AirMassMotion& motion, AircraftScratch& scratch, AircraftDerivative& out) {
  out.rates = rates_and_outputs(model, state, inputs, &motion, scratch, &out.outputs);
}

AircraftState derivatives(const AircraftModel& model, const AircraftState& state,
                          const PilotInputs& inputs, AircraftScratch& scratch) {
  return rates_and_outputs(model, state, inputs, nullptr, scratch, nullptr);
}

AircraftState add_scaled(const AircraftState& state, double h, const AircraftState& rate) {
  return {add_scaled(state.airframe, h, rate.airframe), add_scaled_fcs(state.fcs, h, rate.fcs)};
}

AircraftState rk4_step(const AircraftModel& model, const AircraftState& state,
                       const PilotInputs& inputs, double dt_s, AircraftScratch& scratch) {
  auto derivative = [&](const AircraftState& x) {
    return rates_and_outputs(model, x, inputs, nullptr, scratch, nullptr);
  };
  auto step = [](const AircraftState& x, double h, const AircraftState& dx) {
    return add_scaled(x, h, dx);
  };
  return rk4_step(state, dt_s, derivative, step, aircraft_rk4_combination);
}

AircraftState rk4_step(const AircraftModel& model, const AircraftState& state,
                       const PilotInputs& inputs, double dt_s, AircraftScratch& scratch,
                       const AircraftOutputs& at_state) {
  // Outputs from moving air carry the wind's terms that a still-air step
  // must not reuse: then the first stage is evaluated in full.
  bool first_stage = is_still(at_state.air_mass);
  auto derivative = [&](const AircraftState& x) {
    if (first_stage) {
      first_stage = false;
      return rates_for_inputs(model, x, inputs, at_state);
    }
    return rates_and_outputs(model, x, inputs, nullptr, scratch, nullptr);
  };
  auto step = [](const AircraftState& x, double h, const AircraftState& dx) {
    return add_scaled(x, h, dx);
  };
  return rk4_step(state, dt_s, derivative, step, aircraft_rk4_combination);
}

AircraftState rk4_step(const AircraftModel& model, const AircraftState& state,
                       const PilotInputs& inputs, double t_s, double dt_s,
                       const AirMassMotionAt& motion_at, AircraftScratch& scratch) {
  auto derivative = [&](double stage_t_s, const AircraftState& x) {
    const AirMassMotion motion = motion_at(stage_t_s, x.airframe);
    return rates_and_outputs(model, x, inputs, &motion, scratch, nullptr);
  };
  auto step = [](const AircraftState& x, double h, const AircraftState& dx) {
    return add_scaled(x, h, dx);
  };
  return rk4_step_in_time(t_s, state, dt_s, derivative, step);
}

}  // namespace f111
