#pragma once

// The aerodynamic build-up of Appendix D (eqs D6–D16): total force and
// moment coefficients from the database parameters of Table D1, the control
// surfaces and the motion. Pure functions; everything in radians and SI.
//
// The report multiplies per-degree static derivatives by degree states and
// converts the degree rates α̇, β̇ with rd; AeroCoefficients is per radian
// throughout (the database accessor converts at the edge), so no rd appears
// here. See docs/airframe.md.

#include "f111/airframe/airframe_geometry.h"
#include "f111/database/aero_data.h"
#include "f111/fcs/fcs_types.h"

namespace f111 {

// The un-trimmed lift coefficient at which the √CdL polar of Figure D1 ends
// its region b segment; above it region b is extrapolated.
inline constexpr double kPolarEndLift = 0.9;

// Cdw = 1e-4 · Idw (Appendix D; the notation list prints the ratio inverted).
inline constexpr double kWeaponsDragPerIndex = 1e-4;

// The motion the coefficients depend on beyond the database look-up.
struct AeroMotion {
  double tas_mps = 0.0;
  double beta_rad = 0.0;
  double p_radps = 0.0;
  double q_radps = 0.0;
  double r_radps = 0.0;
  double alpha_dot_radps = 0.0;
  double beta_dot_radps = 0.0;
};

// The drag coefficient of eq. D6 term by term: CD = −Cx.
struct DragBreakdown {
  double minimum = 0.0;         // Cdmin
  double lift_dependent = 0.0;  // CdL, D13–D16
  double trim = 0.0;            // Cdδe, D12
  double weapons = 0.0;         // Cdw
  double total = 0.0;           // the sum
};

// Stability-axis force coefficients (x_s forward along the projection of V
// on the plane of symmetry, z_s down) and body-axis moment coefficients.
struct AeroForceMomentCoefficients {
  double x_force = 0.0;          // Cx, D6
  double y_force = 0.0;          // Cy, D7
  double z_force = 0.0;          // Cz, D8
  double rolling_moment = 0.0;   // Cl, D9
  double pitching_moment = 0.0;  // Cm, D10
  double yawing_moment = 0.0;    // Cn, D11
  double lift = 0.0;             // CL including the rate terms, = −Cz
  DragBreakdown drag;            // CD = drag.total = −Cx
};

// How Cz, Cm (D8, D10) and Cy (D7) change per rad/s of α̇ and β̇. These terms
// make A3 and A4 implicit in α̇ and β̇ (see airframe_derivatives).
struct UnsteadyAeroSlopes {
  double z_force_per_alpha_dot_s = 0.0;          // −CLα̇ c̄/(2V)
  double pitching_moment_per_alpha_dot_s = 0.0;  // Cmα̇ c̄/(2V)
  double y_force_per_beta_dot_s = 0.0;           // Cyβ̇ b/(2V)
};

// CdL from the bilinear √CdL polar (D13–D16): √CdL is zero at CLmin, Cdlb at
// CLbr and Cdls at 0.9, linear in CL_δe=0 on each side of CLbr; below CLmin
// region a continues (a parabola symmetric about CLmin), above 0.9 region b
// is extrapolated. Throws InputError unless CLmin < CLbr < 0.9.
double lift_dependent_drag(double lift_elevator_zero, const AeroCoefficients& aero);

// Eqs D6 and D12: minimum, lift-dependent, trim and weapons drag.
DragBreakdown drag_breakdown(const AeroCoefficients& aero, double weapons_drag_index);

UnsteadyAeroSlopes unsteady_aero_slopes(const AeroCoefficients& aero, double tas_mps,
                                        const AirframeGeometry& geometry);

// Adds the α̇ and β̇ terms to coefficients that were built without them.
AeroForceMomentCoefficients with_unsteady_terms(const AeroForceMomentCoefficients& quasi_steady,
                                                const UnsteadyAeroSlopes& slopes,
                                                double alpha_dot_radps, double beta_dot_radps);

// Eqs D6–D11. The elevator acts through aero.lift and aero.pitch (the tables
// hold it implicitly) and the spoiler through the increments Dyδs, Dlδs, Dnδs,
// so of the surfaces only aileron and rudder enter here. Throws
// ComputationError for a non-positive airspeed.
AeroForceMomentCoefficients aero_build_up(const AeroCoefficients& aero,
                                          const SurfaceDeflections& surfaces,
                                          const AeroMotion& motion, double weapons_drag_index,
                                          const AirframeGeometry& geometry);

}  // namespace f111
