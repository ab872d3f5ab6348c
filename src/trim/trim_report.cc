#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/aircraft/flight_report.h"
#include "f111/common/units.h"
#include "f111/trim/trim.h"

namespace f111 {

const char* to_string(TrimStatus status) {
  switch (status) {
    case TrimStatus::kConverged:
      return "converged";
    case TrimStatus::kOutOfRange:
      return "out of range";
    case TrimStatus::kInsufficientThrust:
      return "insufficient thrust";
    case TrimStatus::kLiftLimit:
      return "lift limit";
    case TrimStatus::kElevatorLimit:
      return "elevator limit";
    case TrimStatus::kNoConvergence:
      return "no convergence";
    case TrimStatus::kStickAtStop:
      return "stick limit";
    case TrimStatus::kPedalAtStop:
      return "pedal limit";
  }
  return "unknown";
}

bool TrimCondition::wings_level() const {
  return !turn_load_factor && !turn_rate_radps && !bank_rad && !pullup_load_factor &&
         gamma_rad == 0.0 && !sideslip_rad;
}

bool TrimOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why != nullptr) {
      *why = text;
    }
    return false;
  };
  if (max_iterations < 1) {
    return fail("max_iterations must be at least 1");
  }
  if (!(residual_tolerance > 0.0)) {
    return fail("residual_tolerance must be positive");
  }
  if (!(step_tolerance > 0.0)) {
    return fail("step_tolerance must be positive");
  }
  if (!(jacobian_step > 0.0 && jacobian_step < 1e-2)) {
    return fail("jacobian_step must be in (0, 0.01)");
  }
  if (!(equilibrium_tolerance > 0.0)) {
    return fail("equilibrium_tolerance must be positive");
  }
  return true;
}

double TrimSummary::max_residual() const {
  return std::max({std::abs(alpha_dot_residual_radps), std::abs(tas_dot_residual_mps2),
                   std::abs(q_dot_residual_radps2), max_equilibrium_residual,
                   std::abs(beta_dot_residual_radps), std::abs(p_dot_residual_radps2),
                   std::abs(r_dot_residual_radps2), std::abs(pitch_loop_residual_degps),
                   std::abs(lateral_accel_residual_g)});
}

namespace {

// The steady motion and lateral controls of a general trim (none for the
// wings-level one, whose report stays the report's Appendix E block).
std::string steady_motion_block(const TrimSummary& s) {
  if (s.condition.wings_level()) {
    return "";
  }
  return fmt::format(
             "  Turn rate (deg/s) {:9.4f}  Climb angle (deg) {:8.3f}  Load factor (g) {:7.4f}\n",
             rad_to_deg(s.turn_rate_radps), rad_to_deg(s.gamma_rad), s.load_factor_g) +
         fmt::format("  Lateral Stick      : {:10.5f}    Aileron (deg)  : {:10.5f}\n",
                     s.inputs.stick_lat, rad_to_deg(s.outputs.surfaces.aileron_rad)) +
         fmt::format("  Pedal              : {:10.5f}    Rudder (deg)   : {:10.5f}\n",
                     s.inputs.pedal, rad_to_deg(s.outputs.surfaces.rudder_rad));
}

}  // namespace

std::string TrimSummary::BriefReport() const {
  if (!converged()) {
    return fmt::format("Trim failed ({}): {}\n", to_string(status), message);
  }
  return fmt::format("Trim: mass {:g} kg, sweep {:g} deg, Mach {:.4f} ({:.2f} m/s), {:g} ft\n",
                     condition.mass_kg, sweep_deg, outputs.mach, state.airframe.tas_mps,
                     condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs) + steady_motion_block(*this);
}

std::string TrimSummary::BriefReport(UnitSystem units) const {
  if (units == UnitSystem::kSI || !converged()) {
    return BriefReport();
  }
  return fmt::format("Trim: mass {:.0f} lb, sweep {:g} deg, Mach {:.4f} ({:.2f} kn), {:g} ft\n",
                     kg_to_lb(condition.mass_kg), sweep_deg, outputs.mach,
                     mps_to_kn(state.airframe.tas_mps), condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs, units) + steady_motion_block(*this);
}

std::string flight_condition_block(const AircraftState& state, const PilotInputs& inputs,
                                   const AircraftOutputs& outputs, UnitSystem units) {
  if (units == UnitSystem::kSI) {
    return flight_condition_block(state, inputs, outputs);
  }
  // The SI block's layout with §UNITS' British units: lbf, kn, nmi.
  const AirframeState& a = state.airframe;
  std::string out;
  out += fmt::format("  Longitudinal Stick : {:10.5f}    Elevator (deg) : {:10.5f}\n",
                     inputs.stick_lon, rad_to_deg(outputs.surfaces.elevator_rad));
  out += fmt::format("  Thrust Lever       : {:10.5f}    Thrust (lbf)   : {:10.3f}\n",
                     inputs.throttle_lever, N_to_lbf(outputs.propulsion.thrust_N));
  out += fmt::format("  Alpha (deg) {:10.5f}   Beta (deg)  {:10.5f}   Vel (kn)  {:10.3f}\n",
                     rad_to_deg(a.alpha_rad), rad_to_deg(a.beta_rad), mps_to_kn(a.tas_mps));
  out += fmt::format("  p (r/s)     {:10.5f}   q (r/s)     {:10.5f}   r (r/s)   {:10.5f}\n",
                     a.p_radps, a.q_radps, a.r_radps);
  out += fmt::format("  Phi (deg)   {:10.3f}   Theta (deg) {:10.3f}   Psi (deg) {:10.3f}\n",
                     rad_to_deg(a.phi_rad), rad_to_deg(a.theta_rad), rad_to_deg(a.psi_rad));
  out += fmt::format("  Xe (nmi)    {:10.4f}   Ye (nmi)    {:10.4f}   Alt (ft)  {:10.1f}\n",
                     m_to_nmi(a.xe_m), m_to_nmi(a.ye_m), m_to_ft(a.altitude_m));
  return out;
}

std::string TrimSummary::FullReport() const {
  std::string out = BriefReport();
  out += fmt::format("Database {}, drag index {:g}, status {}, {} iterations\n", database_variant,
                     weapons_drag_index, to_string(status), iterations);
  for (const TrimIteration& it : history) {
    out += fmt::format(
        "  iter {:2d}: alpha {:9.5f} deg  elevator {:9.5f} deg  throttle {:8.5f}  |r| {:.3e}  "
        "step {:.4g}\n",
        it.iteration, it.alpha_deg, it.elevator_deg, it.throttle, it.residual_norm, it.step_scale);
  }
  out += fmt::format(
      "Residuals: alpha_dot {:.3e} rad/s, tas_dot {:.3e} m/s^2, q_dot {:.3e} rad/s^2; "
      "largest state derivative after stage two {:.3e} ({})\n",
      alpha_dot_residual_radps, tas_dot_residual_mps2, q_dot_residual_radps2,
      max_equilibrium_residual, max_equilibrium_residual_state);
  if (!condition.wings_level()) {
    out += fmt::format(
        "Steady-motion residuals: beta_dot {:.3e} rad/s, p_dot {:.3e}, r_dot {:.3e} rad/s^2, "
        "pitch loop {:.3e} deg/s, side force {:.3e} g\n",
        beta_dot_residual_radps, p_dot_residual_radps2, r_dot_residual_radps2,
        pitch_loop_residual_degps, lateral_accel_residual_g);
  }
  if (converged()) {
    out += fmt::format(
        "Dynamic pressure {:.1f} Pa, CL {:.5f}, normal acceleration {:.5f} g, fuel flow {:.0f} "
        "lb/h, series trim x23 {:.6f}, elevator actuator x24 {:.6f}\n",
        outputs.dynamic_pressure_Pa, outputs.aero.lift, outputs.airframe.normal_accel_g,
        outputs.propulsion.fuel_flow_lbph, state.fcs.x23, state.fcs.x24);
  }
  return out;
}

}  // namespace f111
