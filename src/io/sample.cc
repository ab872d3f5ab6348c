#include "f111/io/sample.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "f111/common/units.h"

namespace f111 {
namespace {

double deg(double rad) { return rad_to_deg(rad); }

// Headings in [0, 360) as a navigator reads them.
double compass_deg(double rad) {
  const double d = std::fmod(rad_to_deg(rad), 360.0);
  return d < 0.0 ? d + 360.0 : d;
}

double nan_or(double value, double (*convert)(double)) {
  return std::isnan(value) ? value : convert(value);
}

double ref_deg(double rad) { return nan_or(rad, rad_to_deg); }
double ref_ft(double m) { return nan_or(m, m_to_ft); }
double ref_heading_deg(double rad) { return nan_or(rad, compass_deg); }

const AirframeState& af(const Sample& s) { return s.state.airframe; }

// Total air-mass velocity at the aircraft, NED (zero in still air).
const NedVector& air_mass(const Sample& s) { return s.outputs.airframe.air_mass_velocity_ned_mps; }

// The ground track: the direction of the inertial horizontal velocity (the
// position rates of x55, x56), which differs from the heading (of the air
// velocity) once there is wind.
double track_deg(const Sample& s) {
  const AirframeState& rate = s.outputs.airframe.rates;
  return compass_deg(std::atan2(rate.yew_m, rate.xew_m));
}

constexpr Column kColumns[] = {
    {"t_s", [](const Sample& s) { return s.time_s; }},
    {"manoeuvre", [](const Sample& s) { return static_cast<double>(s.manoeuvre); }},
    {"tas_mps", [](const Sample& s) { return af(s).tas_mps; }},
    {"mach", [](const Sample& s) { return s.outputs.mach; }},
    {"qbar_Pa", [](const Sample& s) { return s.outputs.dynamic_pressure_Pa; }},
    {"alpha_deg", [](const Sample& s) { return deg(af(s).alpha_rad); }},
    {"beta_deg", [](const Sample& s) { return deg(af(s).beta_rad); }},
    {"gamma_deg", [](const Sample& s) { return deg(af(s).gammaw_rad); }},
    {"theta_deg", [](const Sample& s) { return deg(af(s).theta_rad); }},
    {"phi_deg", [](const Sample& s) { return deg(af(s).phi_rad); }},
    {"psi_deg", [](const Sample& s) { return deg(af(s).psi_rad); }},
    {"heading_deg", [](const Sample& s) { return compass_deg(af(s).psiw_rad); }},
    {"p_radps", [](const Sample& s) { return af(s).p_radps; }},
    {"q_radps", [](const Sample& s) { return af(s).q_radps; }},
    {"r_radps", [](const Sample& s) { return af(s).r_radps; }},
    {"an_g", [](const Sample& s) { return s.outputs.airframe.normal_accel_g; }},
    {"xe_m", [](const Sample& s) { return af(s).xe_m; }},
    {"ye_m", [](const Sample& s) { return af(s).ye_m; }},
    {"h_ft", [](const Sample& s) { return m_to_ft(af(s).altitude_m); }},
    {"mass_kg", [](const Sample& s) { return af(s).mass_kg; }},
    {"fuel_flow_lbph", [](const Sample& s) { return s.outputs.propulsion.fuel_flow_lbph; }},
    {"throttle", [](const Sample& s) { return s.inputs.throttle_lever; }},
    {"throttle_lagged", [](const Sample& s) { return s.state.fcs.x51; }},
    {"stick_lon", [](const Sample& s) { return s.inputs.stick_lon; }},
    {"stick_lat", [](const Sample& s) { return s.inputs.stick_lat; }},
    {"pedal", [](const Sample& s) { return s.inputs.pedal; }},
    {"elevator_deg", [](const Sample& s) { return deg(s.outputs.surfaces.elevator_rad); }},
    {"aileron_deg", [](const Sample& s) { return deg(s.outputs.surfaces.aileron_rad); }},
    {"rudder_deg", [](const Sample& s) { return deg(s.outputs.surfaces.rudder_rad); }},
    {"spoiler_deg", [](const Sample& s) { return deg(s.outputs.surfaces.spoiler_rad); }},
    {"thrust_N", [](const Sample& s) { return s.outputs.propulsion.thrust_N; }},
    {"drag_N", [](const Sample& s) { return s.outputs.airframe.aero_forces.drag_N; }},
    {"tas_ref_mps", [](const Sample& s) { return s.references.tas_mps; }},
    {"alpha_ref_deg", [](const Sample& s) { return ref_deg(s.references.alpha_rad); }},
    {"h_ref_ft", [](const Sample& s) { return ref_ft(s.references.altitude_m); }},
    {"gamma_ref_deg", [](const Sample& s) { return ref_deg(s.references.gamma_rad); }},
    {"phi_ref_deg", [](const Sample& s) { return ref_deg(s.references.phi_rad); }},
    {"an_ref_g", [](const Sample& s) { return s.references.normal_accel_g; }},
    {"heading_ref_deg", [](const Sample& s) { return ref_heading_deg(s.references.heading_rad); }},
    {"xe_ref_m", [](const Sample& s) { return s.references.xe_m; }},
    {"ye_ref_m", [](const Sample& s) { return s.references.ye_m; }},
    // Issue 19: the moving air, after every earlier column so that those keep
    // their positions.
    {"wind_n_mps", [](const Sample& s) { return air_mass(s).north; }},
    {"wind_e_mps", [](const Sample& s) { return air_mass(s).east; }},
    {"wind_d_mps", [](const Sample& s) { return air_mass(s).down; }},
    {"turb_u_mps", [](const Sample& s) { return s.turbulence_mps.x; }},
    {"turb_v_mps", [](const Sample& s) { return s.turbulence_mps.y; }},
    {"turb_w_mps", [](const Sample& s) { return s.turbulence_mps.z; }},
    {"turb_p_radps", [](const Sample& s) { return s.turbulence_rates_radps.x; }},
    {"turb_q_radps", [](const Sample& s) { return s.turbulence_rates_radps.y; }},
    {"turb_r_radps", [](const Sample& s) { return s.turbulence_rates_radps.z; }},
    {"track_deg", [](const Sample& s) { return track_deg(s); }},
};

// Report §6.2: f111c.long (t, α, γ, θ, δlon, an), f111c.lat (t, φ, ψ, β,
// δlat, φref), f111c.xyz (t, V, δT, Xe, Ye, h), f111c.mass (t, m) and
// f111c.drag (thrust and drag for performance checks).
constexpr std::string_view kLong[] = {"t_s",       "alpha_deg", "gamma_deg",    "theta_deg",
                                      "stick_lon", "an_g",      "alpha_ref_deg"};
constexpr std::string_view kLat[] = {"t_s",       "phi_deg", "psi_deg",     "beta_deg",
                                     "stick_lat", "pedal",   "phi_ref_deg", "heading_deg"};
constexpr std::string_view kXyz[] = {"t_s", "tas_mps", "throttle", "xe_m", "ye_m", "h_ft"};
constexpr std::string_view kMass[] = {"t_s", "mass_kg", "fuel_flow_lbph"};
constexpr std::string_view kDrag[] = {"t_s",    "tas_mps",  "mach",           "thrust_N",
                                      "drag_N", "throttle", "throttle_lagged"};

constexpr SubsetFile kSubsets[] = {
    {"long.csv", kLong}, {"lat.csv", kLat},   {"xyz.csv", kXyz},
    {"mass.csv", kMass}, {"drag.csv", kDrag},
};

}  // namespace

Sample make_sample(double time_s, int manoeuvre, const AircraftState& state,
                   const PilotInputs& inputs, const AircraftOutputs& outputs,
                   const ManoeuvreReferences& references) {
  return Sample{time_s, manoeuvre, state, inputs, outputs, references, {}, {}};
}

std::span<const Column> all_columns() { return kColumns; }

void column_values(const Sample& sample, std::span<double> values) {
  constexpr std::size_t kCount = std::size(kColumns);
  if (values.size() != kCount) {
    throw std::invalid_argument("column_values: " + std::to_string(values.size()) + " values for " +
                                std::to_string(kCount) + " columns");
  }
  // kColumns is constexpr: each value() is a known function, inlined here.
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((values[I] = kColumns[I].value(sample)), ...);
  }
  (std::make_index_sequence<kCount>());
}

double column_value(const Sample& sample, std::string_view name) {
  for (const Column& column : kColumns) {
    if (column.name == name) {
      return column.value(sample);
    }
  }
  throw std::out_of_range("no output column named " + std::string(name));
}

std::span<const SubsetFile> subset_files() { return kSubsets; }

}  // namespace f111
