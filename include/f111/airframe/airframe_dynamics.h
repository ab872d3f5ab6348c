#pragma once

// The rigid-body equations of motion of Appendix A (eqs A3–A36): flat,
// non-rotating Earth, still air, constant gravity. One pure function gives
// the time derivative of every AirframeState field together with the derived
// quantities the flight control system and the outputs read.
//
// Moving air: the overload that takes an AirMassMotion keeps the states
// air-relative and adds the wind's specific force (−ω×u_g − C_bn Ẇ − u̇_g)
// to A3–A5, the relative rates ω − ω_g to the aerodynamic damping and the
// air mass's velocity to both position kinematics (A19–A21, A28–A30); see
// docs/environment.md, "Equations of motion in moving air". A steady
// uniform wind changes only the positions. In still air it is the report's
// A3–A36 bit for bit (an explicit branch, not an added zero).

#include "f111/airframe/aero_build_up.h"
#include "f111/airframe/airframe_geometry.h"
#include "f111/airframe/airframe_types.h"
#include "f111/database/aero_data.h"
#include "f111/environment/air_mass_motion.h"
#include "f111/fcs/fcs_types.h"

namespace f111 {

// Everything the airframe needs besides its state, as plain values.
struct AirframeForcesInput {
  AeroCoefficients aero;        // Table D1 at the current flight condition
  SurfaceDeflections surfaces;  // D1–D4
  PropulsionOutput propulsion;  // net thrust of both engines, fuel flow
  // Inertias (A6–A15). The mass used is AirframeState::mass_kg, the
  // integrated one (A36); mass_properties.mass_kg is not read.
  MassProperties mass_properties;
  double dynamic_pressure_Pa = 0.0;  // q̄ (B8)
  double weapons_drag_index = 0.0;   // Idw, Cdw = 1e-4 Idw
};

// Angular velocity of the air-path (wind) axes, eqs A22–A24.
struct AirPathRates {
  double pw_radps = 0.0;
  double qw_radps = 0.0;
  double rw_radps = 0.0;
};

// Eqs A31–A33 as the report defines them: minus the stability-axis specific
// force divided by cos β, so positive along −x_w (deceleration), −y_w (to
// the left) and −z_w (the lift direction).
struct AirPathAccelerations {
  double axw_mps2 = 0.0;
  double ayw_mps2 = 0.0;
  double azw_mps2 = 0.0;
};

// Aerodynamic forces in stability axes, N.
struct AeroForces {
  double lift_N = 0.0;  // along −z_s, = −q̄ S Cz
  double drag_N = 0.0;  // along −x_s, = −q̄ S Cx
  double side_N = 0.0;  // along y_s, = q̄ S Cy
};

// A sine and cosine of one angle.
struct SinCos {
  double s = 0.0;
  double c = 1.0;
};

// The sines and cosines of the eight angle states, each computed once per
// evaluation by the equations that read them (A3–A35, C39).
struct AirframeStateTrig {
  SinCos alpha, beta, phi, theta, psi, phiw, gammaw, psiw;
};

struct AirframeDerivatives {
  // d/dt of every state field, each in its field's unit per second, so that
  // add_scaled(state, h, rates) advances the state.
  AirframeState rates;

  double alpha_dot_radps = 0.0;  // A3, solved exactly (implicit through CLα̇)
  double beta_dot_radps = 0.0;   // A4, solved exactly (implicit through Cyβ̇)
  double tas_dot_mps2 = 0.0;     // A5
  double p_dot_radps2 = 0.0;     // A6
  double q_dot_radps2 = 0.0;     // A7
  double r_dot_radps2 = 0.0;     // A8

  AirPathRates air_path_rates;
  AirPathAccelerations air_path_accelerations;

  double normal_accel_g = 0.0;          // x13, A34 (body z-force / (m g cos β))
  double climb_angle_approx_rad = 0.0;  // x14, A35
  // asin(cα cβ sθ − sβ sφ cθ − sα cβ cφ cθ): the climb angle of the air
  // velocity from the body attitude; equals x53 in still air.
  double climb_angle_rad = 0.0;
  // The C39 quantity: lateral specific force at the accelerometer, g.
  double lateral_accel_g = 0.0;

  AeroForces aero_forces;
  AeroForceMomentCoefficients coefficients;

  // Moving air only (zero in still air). The air mass's velocity at the
  // aircraft in NED: the Earth-referenced wind plus the body-referenced
  // disturbances rotated to NED, what the position rates add to the air
  // velocity.
  NedVector air_mass_velocity_ned_mps;
  // The specific force the moving air adds to the air-relative translational
  // equations, −ω×u_g − C_bn Ẇ − u̇_g, in body axes, m/s².
  BodyVector wind_specific_force_body_mps2;

  // The trigonometry of the state's angles these were computed with, for the
  // rest of the same evaluation (the FCS's lateral acceleration, C39).
  AirframeStateTrig trig;
};

// What an evaluation fills. kRatesOnly, for an integrator's intermediate
// stages, leaves the report's outputs that no state rate reads at zero
// (air_path_accelerations, normal_accel_g, both climb angles,
// lateral_accel_g, aero_forces); every other field equals kFull's.
enum class AirframeEvaluation { kFull, kRatesOnly };

// Eqs A3–A36 and C39. Throws ComputationError where the equations are
// singular: V ≤ 0, m ≤ 0, |β| ≥ 90°, θ or θw at ±90°, an implicit α̇/β̇
// equation without a solution, or inertias with Ixx Izz − Ixz² ≤ 0 or
// Iyy ≤ 0.
AirframeDerivatives airframe_derivatives(const AirframeState& state,
                                         const AirframeForcesInput& input,
                                         const AirframeGeometry& geometry,
                                         AirframeEvaluation what = AirframeEvaluation::kFull);

// The same in an air mass moving as `motion` says at this instant. Takes the
// still-air path above exactly when is_still(motion).
AirframeDerivatives airframe_derivatives(const AirframeState& state,
                                         const AirframeForcesInput& input,
                                         const AirframeGeometry& geometry,
                                         const AirMassMotion& motion,
                                         AirframeEvaluation what = AirframeEvaluation::kFull);

// state + h · rate, field by field: the step of explicit integrators.
AirframeState add_scaled(const AirframeState& state, double h, const AirframeState& rate);

}  // namespace f111
