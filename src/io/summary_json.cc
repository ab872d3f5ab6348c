#include "f111/io/summary_json.h"

#include <fmt/format.h>

#include <cmath>

#include "f111/common/units.h"
#include "f111/control/gain_schedule.h"

namespace f111 {

nlohmann::json to_json(const TrimSummary& summary) {
  const AirframeState& a = summary.state.airframe;
  nlohmann::json out = {
      {"converged", summary.converged()},
      {"status", to_string(summary.status)},
      {"message", summary.message},
      {"iterations", summary.iterations},
      {"database", summary.database_variant},
      {"drag_index", summary.weapons_drag_index},
      {"mass_kg", summary.condition.mass_kg},
      {"sweep_deg", summary.sweep_deg},
      {"altitude_ft", summary.condition.altitude_ft},
      {"max_residual", summary.max_residual()},
      {"residuals",
       {{"alpha_dot_radps", summary.alpha_dot_residual_radps},
        {"tas_dot_mps2", summary.tas_dot_residual_mps2},
        {"q_dot_radps2", summary.q_dot_residual_radps2},
        {"max_state_derivative", summary.max_equilibrium_residual},
        {"max_state_derivative_state", summary.max_equilibrium_residual_state},
        {"beta_dot_radps", summary.beta_dot_residual_radps},
        {"p_dot_radps2", summary.p_dot_residual_radps2},
        {"r_dot_radps2", summary.r_dot_residual_radps2},
        {"pitch_loop_degps", summary.pitch_loop_residual_degps},
        {"side_force_g", summary.lateral_accel_residual_g}}},
  };
  if (summary.status == TrimStatus::kOutOfRange) {
    return out;
  }
  const AircraftOutputs& o = summary.outputs;
  out.update({
      {"alpha_deg", rad_to_deg(a.alpha_rad)},
      {"beta_deg", rad_to_deg(a.beta_rad)},
      {"theta_deg", rad_to_deg(a.theta_rad)},
      {"phi_deg", rad_to_deg(a.phi_rad)},
      {"psi_deg", rad_to_deg(a.psi_rad)},
      {"elevator_deg", rad_to_deg(o.surfaces.elevator_rad)},
      {"thrust_N", o.propulsion.thrust_N},
      {"fuel_flow_lbph", o.propulsion.fuel_flow_lbph},
      {"throttle", summary.inputs.throttle_lever},
      {"throttle_lagged", summary.state.fcs.x51},
      {"stick_lon", summary.inputs.stick_lon},
      {"tas_mps", a.tas_mps},
      {"mach", o.mach},
      {"qbar_Pa", o.dynamic_pressure_Pa},
      {"cl", o.aero.lift},
      {"normal_accel_g", o.airframe.normal_accel_g},
      {"series_trim_x23", summary.state.fcs.x23},
      {"an_g", summary.load_factor_g},
      {"p_radps", a.p_radps},
      {"q_radps", a.q_radps},
      {"r_radps", a.r_radps},
      {"gamma_deg", rad_to_deg(summary.gamma_rad)},
      {"turn_rate_degps", rad_to_deg(summary.turn_rate_radps)},
      {"aileron_deg", rad_to_deg(o.surfaces.aileron_rad)},
      {"rudder_deg", rad_to_deg(o.surfaces.rudder_rad)},
      {"stick_lat", summary.inputs.stick_lat},
      {"pedal", summary.inputs.pedal},
  });
  return out;
}

nlohmann::json sample_to_json(const Sample& sample) {
  nlohmann::json out = nlohmann::json::object();
  for (const Column& column : all_columns()) {
    const double value = column.value(sample);
    out[std::string(column.name)] =
        std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value);
  }
  return out;
}

namespace {

const char* name_of(TurbulenceSpec spec) {
  return spec == TurbulenceSpec::kMilHdbk1797 ? "mil_hdbk_1797" : "mil_f_8785c";
}

const char* name_of(TurbulenceIntensity intensity) {
  switch (intensity) {
    case TurbulenceIntensity::kLight:
      return "light";
    case TurbulenceIntensity::kModerate:
      return "moderate";
    case TurbulenceIntensity::kSevere:
      return "severe";
    case TurbulenceIntensity::kExplicit:
      break;
  }
  return "explicit";
}

const char* name_of(GustAxis axis) {
  return axis == GustAxis::kU ? "u" : axis == GustAxis::kV ? "v" : "w";
}

nlohmann::json turbulence_json(const TurbulenceOptions& t, const DrydenParameters& used) {
  return {{"model", "dryden"},
          {"spec", name_of(t.spec)},
          {"intensity", name_of(t.intensity)},
          {"wind_20ft_mps", t.wind_20ft_mps},
          {"seed", t.seed},
          {"parameters_at", "trim altitude"},
          {"sigma_u_mps", used.sigma_u_mps},
          {"sigma_v_mps", used.sigma_v_mps},
          {"sigma_w_mps", used.sigma_w_mps},
          {"length_u_m", used.length_u_m},
          {"length_v_m", used.length_v_m},
          {"length_w_m", used.length_w_m}};
}

}  // namespace

// The options as flown, in the scenario's keys and units; empty for still air.
nlohmann::json environment_json(const FlightSummary& summary) {
  const EnvironmentOptions& e = summary.environment;
  nlohmann::json out = nlohmann::json::object();
  if (e.wind) {
    out["wind"] = {{"speed_mps", e.wind->speed_mps},
                   {"from_deg", rad_to_deg(e.wind->from_rad)},
                   {"down_mps", e.wind->down_mps}};
  }
  if (e.shear) {
    out["shear"] = {{"model", "mil_f_8785c_log"},
                    {"wind_20ft_mps", e.shear->wind_20ft_mps},
                    {"from_deg", rad_to_deg(e.shear->from_rad)}};
  }
  if (!e.gusts.empty()) {
    out["gusts"] = nlohmann::json::array();
    for (const DiscreteGust& g : e.gusts) {
      out["gusts"].push_back({{"start_s", g.start_s},
                              {"length_m", g.length_m},
                              {"amplitude_mps", g.amplitude_mps},
                              {"axis", name_of(g.axis)}});
    }
  }
  if (e.turbulence && summary.turbulence_at_trim) {
    out["turbulence"] = turbulence_json(*e.turbulence, *summary.turbulence_at_trim);
  }
  return out;
}

// The gains a manoeuvre flew with, keyed as a schedule file's (§3.3: held
// for the manoeuvre).
nlohmann::json gains_json(const ControllerGains& gains) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    out[std::string(scheduled_gain_names()[i])] = scheduled_gain(gains, i);
  }
  out["altitude_turn_stick_feedforward"] = gains.altitude.turn_stick_feedforward;
  out["altitude_turn_feedforward_lead_s"] = gains.altitude.turn_feedforward_lead_s;
  out["altitude_turn_normal_accel_margin_g"] = gains.altitude.turn_normal_accel_margin_g;
  out["altitude_climb_feedforward"] = gains.altitude.climb_feedforward;
  out["altitude_climb_angle_reference"] = gains.altitude.climb_angle_reference;
  out["altitude_normal_accel_limit_feedback"] = gains.altitude.normal_accel_limit_feedback;
  out["velocity_climb_thrust_feedforward"] = gains.velocity.climb_thrust_feedforward;
  out["velocity_speed_change_thrust_feedforward"] = gains.velocity.speed_change_thrust_feedforward;
  out["velocity_turn_thrust_feedforward"] = gains.velocity.turn_thrust_feedforward;
  out["bank_integrate_near_reference_only"] = gains.bank.integrate_near_reference_only;
  return out;
}

nlohmann::json to_json(const FlightSummary& summary, const nlohmann::json& scenario) {
  nlohmann::json out;
  if (summary.ok()) {
    out["status"] = "ok";
  } else {
    out["status"] =
        summary.failure->status == FlightStatus::kInterrupted ? "interrupted" : "failed";
  }
  if (summary.failure) {
    out["failure"] = {{"kind", to_string(summary.failure->status)},
                      {"reason", summary.failure->reason},
                      {"time_s", summary.failure->time_s},
                      {"manoeuvre", summary.failure->manoeuvre},
                      {"state", sample_to_json(summary.failure->state)}};
    // The scenario entry of the manoeuvre flying when the flight ended.
    out["failure"]["pointer"] =
        summary.failure->manoeuvre > 0
            ? nlohmann::json(fmt::format("/manoeuvres/{}", summary.failure->manoeuvre - 1))
            : nlohmann::json(nullptr);
  } else {
    out["failure"] = nullptr;
  }
  out["scenario"] = scenario;
  // The schedule the gains came from (docs/gain_schedules.md).
  out["controller_gains"] = {
      {"name", summary.gain_schedule.name},
      {"file", summary.gain_schedule.source.empty() ? nlohmann::json(nullptr)
                                                    : nlohmann::json(summary.gain_schedule.source)},
      {"hash", summary.gain_schedule.hash.empty() ? nlohmann::json(nullptr)
                                                  : nlohmann::json(summary.gain_schedule.hash)}};
  out["environment"] = environment_json(summary);
  out["trim"] = to_json(summary.trim);
  out["manoeuvres"] = nlohmann::json::array();
  for (const ManoeuvreRecord& m : summary.manoeuvres) {
    out["manoeuvres"].push_back({{"index", m.index},
                                 {"type", m.type},
                                 {"start_time_s", m.start_time_s},
                                 {"end_time_s", m.end_time_s},
                                 {"gains", gains_json(m.gains)},
                                 {"end_state", sample_to_json(m.end)}});
  }
  nlohmann::json lookups = nlohmann::json::object();
  for (const OutOfRangeCount& c : summary.out_of_range_lookups) {
    nlohmann::json& table = lookups[c.table];
    if (table.is_null()) {
      table = {{"count", 0}, {"axes", nlohmann::json::object()}};
    }
    table["count"] = table["count"].get<std::uint64_t>() + c.below + c.above;
    table["axes"][std::string(axis_name(c.axis))] = {{"below", c.below},
                                                     {"above", c.above},
                                                     {"min_value", c.min_value},
                                                     {"max_value", c.max_value},
                                                     {"lower_limit", c.lower_limit},
                                                     {"upper_limit", c.upper_limit}};
  }
  out["out_of_range_lookups"] = lookups;
  out["steps"] = summary.steps;
  out["wall_time_s"] = summary.wall_time_s;
  return out;
}

}  // namespace f111
