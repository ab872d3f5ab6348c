#include "f111/airframe/aero_build_up.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"

namespace f111 {
namespace {

using Catch::Matchers::WithinAbs;

// √CdL = 0 at CLmin = 0.1, 0.2 at CLbr = 0.5, 0.5 at 0.9: slopes ka = 0.5,
// kb = 0.75 (Figure D1).
AeroCoefficients polar_coefficients() {
  AeroCoefficients aero;
  aero.lift_min_drag = 0.1;
  aero.lift_break = 0.5;
  aero.drag_lower_bound = 0.2;
  aero.drag_upper_bound = 0.5;
  return aero;
}

TEST_CASE("lift-dependent drag follows the bilinear sqrt(CdL) polar", "[airframe][drag]") {
  const AeroCoefficients aero = polar_coefficients();
  SECTION("zero at CLmin, Cdlb^2 at CLbr, Cdls^2 at 0.9") {
    CHECK_THAT(lift_dependent_drag(0.1, aero), WithinAbs(0.0, 1e-16));
    CHECK_THAT(lift_dependent_drag(0.5, aero), WithinAbs(0.04, 1e-15));
    CHECK_THAT(lift_dependent_drag(0.9, aero), WithinAbs(0.25, 1e-15));
  }
  SECTION("region a is a parabola about CLmin, symmetric below it") {
    CHECK_THAT(lift_dependent_drag(0.3, aero), WithinAbs(0.01, 1e-15));     // (0.2·0.5)²
    CHECK_THAT(lift_dependent_drag(-0.1, aero), WithinAbs(0.01, 1e-15));    // mirror of 0.3
    CHECK_THAT(lift_dependent_drag(-0.4, aero), WithinAbs(0.0625, 1e-15));  // (−0.5·0.5)²
  }
  SECTION("region b is linear in sqrt(CdL) to 0.9 and extrapolated above") {
    CHECK_THAT(lift_dependent_drag(0.7, aero), WithinAbs(0.1225, 1e-15));  // (0.2 + 0.2·0.75)²
    CHECK_THAT(lift_dependent_drag(1.1, aero), WithinAbs(0.4225, 1e-15));  // (0.2 + 0.6·0.75)²
  }
  SECTION("continuous at CLbr with the slope changing from region a to region b") {
    const double eps = 1e-7;
    const double below = lift_dependent_drag(0.5 - eps, aero);
    const double above = lift_dependent_drag(0.5 + eps, aero);
    CHECK_THAT(below, WithinAbs(0.04, 1e-7));
    CHECK_THAT(above, WithinAbs(0.04, 1e-7));
    // d(CdL)/dCL = 2 √CdL k: 2·0.2·0.5 = 0.2 below, 2·0.2·0.75 = 0.3 above.
    CHECK_THAT((0.04 - below) / eps, WithinAbs(0.2, 1e-6));
    CHECK_THAT((above - 0.04) / eps, WithinAbs(0.3, 1e-6));
  }
}

TEST_CASE("an unordered drag polar is rejected with the field named", "[airframe][drag]") {
  AeroCoefficients aero = polar_coefficients();
  aero.lift_break = 0.1;  // equal to CLmin: ka undefined
  CHECK_THROWS_WITH(lift_dependent_drag(0.3, aero), Catch::Contains("lift_break"));
  aero.lift_break = 0.95;  // beyond the 0.9 end point: kb changes sign
  CHECK_THROWS_AS(lift_dependent_drag(0.3, aero), InputError);
}

TEST_CASE("drag build-up adds minimum, lift-dependent, trim and weapons drag", "[airframe][drag]") {
  AeroCoefficients aero = polar_coefficients();
  aero.drag_min = 0.02;
  aero.lift = 0.35;
  aero.lift_elevator_zero = 0.3;
  aero.trim_ratio = 0.4;
  const DragBreakdown drag = drag_breakdown(aero, 100.0);
  CHECK_THAT(drag.minimum, WithinAbs(0.02, 1e-16));
  // The polar is read at CL_δe=0 = 0.3, not at CL = 0.35 (which would give 0.015625).
  CHECK_THAT(drag.lift_dependent, WithinAbs(0.01, 1e-15));
  CHECK_THAT(drag.trim, WithinAbs(0.02, 1e-15));     // (0.35 − 0.3)·0.4, D12
  CHECK_THAT(drag.weapons, WithinAbs(0.01, 1e-16));  // 1e−4 per drag index
  CHECK_THAT(drag.total, WithinAbs(0.06, 1e-15));
  CHECK_THAT(drag_breakdown(aero, 1.0).weapons, WithinAbs(1e-4, 1e-18));
}

// Hand-picked values with b/2V = 0.1 and c̄/2V = 0.01 (b = 20 m, c̄ = 2 m,
// V = 100 m/s) so that every term of D6–D11 is a short hand calculation.
struct BuildUpCase {
  AeroCoefficients aero = polar_coefficients();
  SurfaceDeflections surfaces{0.3, 0.05, -0.1, 0.2};         // δe, δa, δr, δs
  AeroMotion motion{100.0, 0.1, 0.5, 0.2, -0.3, 0.4, -0.2};  // V, β, p, q, r, α̇, β̇
  AirframeGeometry geometry;

  BuildUpCase() {
    geometry.wing_span_m = 20.0;
    geometry.mean_chord_m = 2.0;
    aero.drag_min = 0.02;
    aero.lift = 0.5;
    aero.lift_elevator_zero = 0.3;
    aero.trim_ratio = 0.4;
    aero.lift_alphadot_per_rad = 2.0;
    aero.lift_q_per_rad = 5.0;
    aero.pitch = -0.02;
    aero.pitch_alphadot_per_rad = -3.0;
    aero.pitch_q_per_rad = -8.0;
    aero.side_beta_per_rad = -1.0;
    aero.side_betadot_per_rad = 0.5;
    aero.side_p_per_rad = 0.2;
    aero.side_r_per_rad = 0.6;
    aero.side_aileron_per_rad = 0.1;
    aero.side_rudder_per_rad = 0.3;
    aero.side_spoiler = 0.004;
    aero.roll_beta_per_rad = -0.1;
    aero.roll_p_per_rad = -0.4;
    aero.roll_r_per_rad = 0.2;
    aero.roll_aileron_per_rad = -0.08;
    aero.roll_rudder_per_rad = 0.02;
    aero.roll_spoiler = 0.001;
    aero.yaw_beta_per_rad = 0.15;
    aero.yaw_p_per_rad = -0.05;
    aero.yaw_r_per_rad = -0.3;
    aero.yaw_aileron_per_rad = 0.01;
    aero.yaw_rudder_per_rad = -0.1;
    aero.yaw_spoiler = -0.002;
  }
};

TEST_CASE("force and moment coefficients follow D6-D11 term by term", "[airframe][aero]") {
  const BuildUpCase k;
  const AeroForceMomentCoefficients c =
      aero_build_up(k.aero, k.surfaces, k.motion, 100.0, k.geometry);
  constexpr double tol = 1e-15;
  // Cdmin 0.02 + CdL 0.01 + trim (0.5−0.3)·0.4 = 0.08 + weapons 0.01.
  CHECK_THAT(c.x_force, WithinAbs(-0.12, tol));
  CHECK_THAT(c.drag.total, WithinAbs(0.12, tol));
  // −0.1 − 0.01 (β̇) + 0.01 (p) − 0.018 (r) + 0.005 (δa) − 0.03 (δr) + 0.004 (δs)
  CHECK_THAT(c.y_force, WithinAbs(-0.139, tol));
  // −0.5 − 0.008 (α̇) − 0.01 (q)
  CHECK_THAT(c.z_force, WithinAbs(-0.518, tol));
  CHECK_THAT(c.lift, WithinAbs(0.518, tol));
  // −0.01 (β) − 0.02 (p) − 0.006 (r) − 0.004 (δa) − 0.002 (δr) + 0.001 (δs)
  CHECK_THAT(c.rolling_moment, WithinAbs(-0.041, tol));
  // −0.02 − 0.012 (α̇) − 0.016 (q)
  CHECK_THAT(c.pitching_moment, WithinAbs(-0.048, tol));
  // 0.015 (β) − 0.0025 (p) + 0.009 (r) + 0.0005 (δa) + 0.01 (δr) − 0.002 (δs)
  CHECK_THAT(c.yawing_moment, WithinAbs(0.03, tol));
}

TEST_CASE("elevator and spoiler act only through the looked-up coefficients", "[airframe][aero]") {
  const BuildUpCase k;
  SurfaceDeflections other = k.surfaces;
  other.elevator_rad = -0.4;
  other.spoiler_rad = 0.7;
  const auto a = aero_build_up(k.aero, k.surfaces, k.motion, 0.0, k.geometry);
  const auto b = aero_build_up(k.aero, other, k.motion, 0.0, k.geometry);
  CHECK(a.z_force == b.z_force);
  CHECK(a.pitching_moment == b.pitching_moment);
  CHECK(a.rolling_moment == b.rolling_moment);
  CHECK(a.yawing_moment == b.yawing_moment);
  CHECK(a.y_force == b.y_force);
}

TEST_CASE("unsteady slopes are the alpha-dot and beta-dot terms of D7, D8, D10",
          "[airframe][aero]") {
  const BuildUpCase k;
  const UnsteadyAeroSlopes s = unsteady_aero_slopes(k.aero, 100.0, k.geometry);
  CHECK_THAT(s.z_force_per_alpha_dot_s, WithinAbs(-0.02, 1e-16));
  CHECK_THAT(s.pitching_moment_per_alpha_dot_s, WithinAbs(-0.03, 1e-16));
  CHECK_THAT(s.y_force_per_beta_dot_s, WithinAbs(0.05, 1e-16));

  AeroMotion steady = k.motion;
  steady.alpha_dot_radps = 0.0;
  steady.beta_dot_radps = 0.0;
  const auto quasi = aero_build_up(k.aero, k.surfaces, steady, 0.0, k.geometry);
  const auto full = aero_build_up(k.aero, k.surfaces, k.motion, 0.0, k.geometry);
  const auto added = with_unsteady_terms(quasi, s, 0.4, -0.2);
  CHECK_THAT(added.z_force, WithinAbs(full.z_force, 1e-15));
  CHECK_THAT(added.pitching_moment, WithinAbs(full.pitching_moment, 1e-15));
  CHECK_THAT(added.y_force, WithinAbs(full.y_force, 1e-15));
  CHECK_THAT(added.lift, WithinAbs(-full.z_force, 1e-15));
}

TEST_CASE("the build-up refuses a non-positive airspeed", "[airframe][aero]") {
  BuildUpCase k;
  k.motion.tas_mps = 0.0;
  CHECK_THROWS_AS(aero_build_up(k.aero, k.surfaces, k.motion, 0.0, k.geometry), ComputationError);
}

}  // namespace
}  // namespace f111
