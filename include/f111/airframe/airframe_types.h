#pragma once

// The rigid-body states of Appendix A (Table A1), in SI units and radians.
// The report's units for each (degrees, ft for x57) are recorded in
// docs/state_map.md; conversions happen only at the edges.

namespace f111 {

struct AirframeState {
  double alpha_rad = 0.0;   // x1
  double beta_rad = 0.0;    // x2
  double tas_mps = 0.0;     // x3
  double p_radps = 0.0;     // x4
  double q_radps = 0.0;     // x5
  double r_radps = 0.0;     // x6
  double phi_rad = 0.0;     // x7  body bank
  double theta_rad = 0.0;   // x8  body pitch
  double psi_rad = 0.0;     // x9  body yaw
  double xe_m = 0.0;        // x10 North, from body kinematics (A19)
  double ye_m = 0.0;        // x11 East (A20)
  double ze_m = 0.0;        // x12 Down (A21)
  double phiw_rad = 0.0;    // x52 air-path bank (A25)
  double gammaw_rad = 0.0;  // x53 air-path climb angle theta_w (A26)
  double psiw_rad = 0.0;    // x54 air-path heading (A27)
  double xew_m = 0.0;       // x55 North, from air-path kinematics (A28)
  double yew_m = 0.0;       // x56 East (A29)
  double altitude_m = 0.0;  // x57 altitude, up (A30; the report integrates ft)
  double mass_kg = 0.0;     // m (A36)
};

}  // namespace f111
