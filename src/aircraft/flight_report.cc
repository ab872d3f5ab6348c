#include "f111/aircraft/flight_report.h"

#include <fmt/format.h>

#include "f111/common/units.h"

namespace f111 {

std::string flight_condition_block(const AircraftState& state, const PilotInputs& inputs,
                                   const AircraftOutputs& outputs) {
  const AirframeState& a = state.airframe;
  std::string out;
  out += fmt::format("  Longitudinal Stick : {:10.5f}    Elevator (deg) : {:10.5f}\n",
                     inputs.stick_lon, rad_to_deg(outputs.surfaces.elevator_rad));
  out += fmt::format("  Thrust Lever       : {:10.5f}    Thrust (N)     : {:10.3f}\n",
                     inputs.throttle_lever, outputs.propulsion.thrust_N);
  out += fmt::format("  Alpha (deg) {:10.5f}   Beta (deg)  {:10.5f}   Vel (m/s) {:10.3f}\n",
                     rad_to_deg(a.alpha_rad), rad_to_deg(a.beta_rad), a.tas_mps);
  out += fmt::format("  p (r/s)     {:10.5f}   q (r/s)     {:10.5f}   r (r/s)   {:10.5f}\n",
                     a.p_radps, a.q_radps, a.r_radps);
  out += fmt::format("  Phi (deg)   {:10.3f}   Theta (deg) {:10.3f}   Psi (deg) {:10.3f}\n",
                     rad_to_deg(a.phi_rad), rad_to_deg(a.theta_rad), rad_to_deg(a.psi_rad));
  out += fmt::format("  Xe (m)      {:10.1f}   Ye (m)      {:10.1f}   Alt (ft)  {:10.1f}\n", a.xe_m,
                     a.ye_m, m_to_ft(a.altitude_m));
  return out;
}

}  // namespace f111
