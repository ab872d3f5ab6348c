#pragma once

// Plain value types passed between the database accessor and the aircraft
// model. Angles in radians, lengths in metres, coefficients non-dimensional.
// Derivative names carry "_per_rad": the database files store the report's
// per-degree static derivatives and the accessor converts at the edge.

namespace f111 {

// Where to evaluate the database. Wing sweep is not here: it is fixed for a
// whole run (report §2.2) and selected when the database is prepared.
struct FlightCondition {
  double altitude_m = 0.0;
  double mach = 0.0;
  double alpha_rad = 0.0;
  double elevator_rad = 0.0;     // delta_e, trailing edge down positive (eq. D1)
  double aileron_rad = 0.0;      // delta_a, positive rolls left (eq. D2)
  double rudder_rad = 0.0;       // delta_r, positive yaws nose left (eq. D3)
  double spoiler_rad = 0.0;      // delta_s (eq. D4)
  double throttle_lagged = 1.0;  // x51, engine state in throttle units 1..15 (eq. D5)
};

// Every parameter of Table D1 at one flight condition. Rate derivatives are
// per radian of the non-dimensional rate (p b / 2V, q c / 2V, alphadot c / 2V,
// betadot b / 2V). "lift" is CL (lift), "roll" is Cl (rolling moment).
struct AeroCoefficients {
  // Lift and pitch (CL and Cm0 include the elevator effect implicitly, D8/D10).
  double lift = 0.0;                    // CL(Λ,h,M,δe,α)
  double lift_elevator_zero = 0.0;      // CL(Λ,h,M,0,α), for D12–D16
  double lift_alphadot_per_rad = 0.0;   // CLα̇(Λ,M)
  double lift_q_per_rad = 0.0;          // CLq(Λ,h,M,α)
  double pitch = 0.0;                   // Cm0(Λ,h,M,δe,α)
  double pitch_alphadot_per_rad = 0.0;  // Cmα̇(Λ,h,M,α)
  double pitch_q_per_rad = 0.0;         // Cmq(Λ,h,M,α)

  // Drag polar (D12–D16).
  double drag_min = 0.0;          // Cdmin(Λ,M)
  double lift_min_drag = 0.0;     // CLmin(Λ,M)
  double lift_break = 0.0;        // CLbr(Λ,M)
  double drag_lower_bound = 0.0;  // Cdlb(Λ,M), sqrt(CdL) at CLbr
  double drag_upper_bound = 0.0;  // Cdls(Λ,M), sqrt(CdL) at CL = 0.9
  double trim_ratio = 0.0;        // Tr(Λ,h,M,α,δe)

  // Side force (D7).
  double side_beta_per_rad = 0.0;     // Cyβ(Λ,h,M,α,δe)
  double side_betadot_per_rad = 0.0;  // Cyβ̇(Λ,h,M)
  double side_p_per_rad = 0.0;        // Cyp(Λ,h,M,α)
  double side_r_per_rad = 0.0;        // Cyr(Λ,h,M,α)
  double side_aileron_per_rad = 0.0;  // Cyδa(Λ,h,M,α)
  double side_rudder_per_rad = 0.0;   // Cyδr(Λ,h,M,α)
  double side_spoiler = 0.0;          // Dyδs(Λ,h,M,α,δs), an increment

  // Rolling moment (D9).
  double roll_beta_per_rad = 0.0;     // Clβ(Λ,h,M,α,δe)
  double roll_p_per_rad = 0.0;        // Clp(Λ,h,M,α,δe)
  double roll_r_per_rad = 0.0;        // Clr(Λ,h,M,α,δe)
  double roll_aileron_per_rad = 0.0;  // Clδa(Λ,h,M,α,δe,δa)
  double roll_rudder_per_rad = 0.0;   // Clδr(Λ,h,M,α)
  double roll_spoiler = 0.0;          // Dlδs(Λ,h,M,α,δs), an increment

  // Yawing moment (D11).
  double yaw_beta_per_rad = 0.0;     // Cnβ(Λ,h,M,α,δe)
  double yaw_p_per_rad = 0.0;        // Cnp(Λ,h,M,α)
  double yaw_r_per_rad = 0.0;        // Cnr(Λ,h,M,α)
  double yaw_aileron_per_rad = 0.0;  // Cnδa(Λ,h,M,α,δe,δa)
  double yaw_rudder_per_rad = 0.0;   // Cnδr(Λ,h,M,α,δr)
  double yaw_spoiler = 0.0;          // Dnδs(Λ,h,M,α,δs), an increment
};

// Engine deck output (Table D1, last rows): both engines together.
struct PropulsionOutput {
  double thrust_N = 0.0;        // T = 4.448 T~ (Appendix D)
  double fuel_flow_lbph = 0.0;  // mf, lb/h as the report stores it (A36)
};

// Table 2: the physical characteristics that vary as fuel burns.
struct MassProperties {
  double mass_kg = 0.0;
  double ixx_kgm2 = 0.0;
  double iyy_kgm2 = 0.0;
  double izz_kgm2 = 0.0;
  double ixz_kgm2 = 0.0;
  double xcg_m = 0.0;  // longitudinal cg position, aft positive from the datum
  double zcg_m = 0.0;  // normal cg position, down positive from the datum
};

}  // namespace f111
