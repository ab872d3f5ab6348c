// Instantaneous checks of eqs A3–A36: each expectation comes from an
// independent route (rotation matrices, body-axis Newton–Euler equations,
// finite differences of propagated attitudes, hand numbers), never from the
// equations as implemented.

#include "f111/airframe/airframe_dynamics.h"

#include <Eigen/Dense>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

using Catch::Matchers::WithinAbs;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kG = kGravity_mps2;

Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }
Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

// Body to Earth (North, East, Down) for yaw-pitch-roll Euler angles.
Matrix3d earth_from_euler(double phi, double theta, double psi) {
  return rot_z(psi) * rot_y(theta) * rot_x(phi);
}
// Air-path (wind) axes to body axes: x_w = (cα cβ, sβ, sα cβ) in body axes.
Matrix3d body_from_wind(double alpha, double beta) { return rot_y(-alpha) * rot_z(beta); }
Matrix3d body_from_stability(double alpha) { return rot_y(-alpha); }

struct Euler {
  double phi, theta, psi;
};
Euler euler_from_dcm(const Matrix3d& c) {
  return {std::atan2(c(2, 1), c(2, 2)), std::asin(-c(2, 0)), std::atan2(c(1, 0), c(0, 0))};
}

Matrix3d earth_from_body(const AirframeState& x) {
  return earth_from_euler(x.phi_rad, x.theta_rad, x.psi_rad);
}
Matrix3d earth_from_wind(const AirframeState& x) {
  return earth_from_body(x) * body_from_wind(x.alpha_rad, x.beta_rad);
}

// Sets the air-path angles (x52–x54) consistent with the body angles and α, β.
void align_air_path_angles(AirframeState& x) {
  const Euler w = euler_from_dcm(earth_from_wind(x));
  x.phiw_rad = w.phi;
  x.gammaw_rad = w.theta;
  x.psiw_rad = w.psi;
}

Vector3d body_rates(const AirframeState& x) { return {x.p_radps, x.q_radps, x.r_radps}; }

// A state well away from every special case.
AirframeState general_state() {
  AirframeState x;
  x.alpha_rad = 0.15;
  x.beta_rad = 0.08;
  x.tas_mps = 180.0;
  x.p_radps = 0.3;
  x.q_radps = 0.1;
  x.r_radps = -0.15;
  x.phi_rad = 0.6;
  x.theta_rad = 0.25;
  x.psi_rad = 2.0;
  x.mass_kg = 28000.0;
  align_air_path_angles(x);
  return x;
}

MassProperties f111_like_inertia() {
  MassProperties mp;
  mp.ixx_kgm2 = 1.2e5;
  mp.iyy_kgm2 = 4.0e5;
  mp.izz_kgm2 = 5.0e5;
  mp.ixz_kgm2 = 8.0e3;
  return mp;
}

// Every coefficient non-zero, with the unsteady derivatives large enough that
// a lagged α̇/β̇ would be visibly wrong.
AirframeForcesInput general_input() {
  AirframeForcesInput in;
  AeroCoefficients& a = in.aero;
  a.lift = 0.45;
  a.lift_elevator_zero = 0.42;
  a.lift_alphadot_per_rad = 6.0;
  a.lift_q_per_rad = 5.0;
  a.pitch = -0.03;
  a.pitch_alphadot_per_rad = -4.0;
  a.pitch_q_per_rad = -8.0;
  a.drag_min = 0.02;
  a.lift_min_drag = 0.05;
  a.lift_break = 0.5;
  a.drag_lower_bound = 0.2;
  a.drag_upper_bound = 0.5;
  a.trim_ratio = 0.3;
  a.side_beta_per_rad = -0.9;
  a.side_betadot_per_rad = -3.0;
  a.side_p_per_rad = 0.1;
  a.side_r_per_rad = 0.5;
  a.side_aileron_per_rad = 0.05;
  a.side_rudder_per_rad = 0.2;
  a.side_spoiler = 0.003;
  a.roll_beta_per_rad = -0.1;
  a.roll_p_per_rad = -0.4;
  a.roll_r_per_rad = 0.15;
  a.roll_aileron_per_rad = -0.06;
  a.roll_rudder_per_rad = 0.01;
  a.roll_spoiler = 0.002;
  a.yaw_beta_per_rad = 0.12;
  a.yaw_p_per_rad = -0.03;
  a.yaw_r_per_rad = -0.25;
  a.yaw_aileron_per_rad = 0.004;
  a.yaw_rudder_per_rad = -0.07;
  a.yaw_spoiler = -0.001;
  in.surfaces = {0.02, 0.03, -0.04, 0.0};
  in.propulsion = {60000.0, 12000.0};
  in.mass_properties = f111_like_inertia();
  in.dynamic_pressure_Pa = 0.5 * 0.9 * 180.0 * 180.0;
  in.weapons_drag_index = 40.0;
  return in;
}

AirframeGeometry offset_geometry() {
  AirframeGeometry g;
  g.thrust_offset_rad = 0.05;  // exercises every thrust term (0 on the F-111C)
  g.accelerometer_z_m = 0.7;
  return g;
}

AeroCoefficients zero_aero() {
  AeroCoefficients a;  // a valid polar that contributes nothing
  a.lift_break = 0.5;
  return a;
}

// Aerodynamic plus thrust force in body axes, from the returned coefficients.
Vector3d body_force(const AirframeState& x, const AirframeForcesInput& in,
                    const AirframeGeometry& geo, const AeroForceMomentCoefficients& c) {
  const double qs = in.dynamic_pressure_Pa * geo.wing_area_m2;
  const Vector3d aero_stability = qs * Vector3d(c.x_force, c.y_force, c.z_force);
  const double t = in.propulsion.thrust_N;
  const Vector3d thrust(t * std::cos(geo.thrust_offset_rad), 0.0,
                        t * std::sin(geo.thrust_offset_rad));
  return body_from_stability(x.alpha_rad) * aero_stability + thrust;
}

Vector3d body_air_velocity(const AirframeState& x) {
  return x.tas_mps * body_from_wind(x.alpha_rad, x.beta_rad) * Vector3d::UnitX();
}

Vector3d gravity_body(const AirframeState& x) {
  return earth_from_body(x).transpose() * Vector3d(0.0, 0.0, kG);
}

// Euler-angle rates by central differences of the angles extracted from a
// direction-cosine matrix at t − dt and t + dt.
Euler euler_rates_by_difference(const Matrix3d& c_minus, const Matrix3d& c_plus, double dt) {
  const Euler m = euler_from_dcm(c_minus);
  const Euler p = euler_from_dcm(c_plus);
  return {(p.phi - m.phi) / (2 * dt), (p.theta - m.theta) / (2 * dt), (p.psi - m.psi) / (2 * dt)};
}

// The attitude after rotating for dt at the constant rate omega (own axes).
Matrix3d propagate(const Matrix3d& c, const Vector3d& omega, double dt) {
  return c * Eigen::AngleAxisd(omega.norm() * dt, omega.normalized()).toRotationMatrix();
}

TEST_CASE("trimmed level flight is an equilibrium of A3-A36", "[airframe][trim]") {
  // The Appendix E trim point: V, α = θ, T, q̄ as printed or derived there.
  AirframeState x;
  x.tas_mps = 237.744;
  x.alpha_rad = deg_to_rad(2.35325);
  x.theta_rad = x.alpha_rad;
  x.mass_kg = 30000.0;
  x.altitude_m = ft_to_m(400.0);
  x.ze_m = -x.altitude_m;
  const double thrust = 40120.492;
  const double qbar = 34225.8;
  const AirframeGeometry geo;  // F-111C: δti = 0
  const double qs = qbar * geo.wing_area_m2;
  const double lift = (x.mass_kg * kG - thrust * std::sin(x.alpha_rad)) / qs;
  const double drag = thrust * std::cos(x.alpha_rad) / qs;

  AirframeForcesInput in;
  in.dynamic_pressure_Pa = qbar;
  in.propulsion = {thrust, 9000.0};
  in.mass_properties = f111_like_inertia();
  in.weapons_drag_index = 30.0;
  AeroCoefficients& a = in.aero;
  a.lift = lift;
  a.lift_elevator_zero = lift - 0.01;
  a.trim_ratio = 0.3;
  a.lift_min_drag = 0.05;
  a.lift_break = 0.4;
  a.drag_lower_bound = 0.15;
  a.drag_upper_bound = 0.4;
  // Region a by hand: √CdL = (CL_δe=0 − CLmin)·Cdlb/(CLbr − CLmin).
  const double root_cdl = (a.lift_elevator_zero - 0.05) * 0.15 / (0.4 - 0.05);
  a.drag_min = drag - root_cdl * root_cdl - 0.01 * 0.3 - 30.0e-4;
  REQUIRE(a.drag_min > 0.0);
  a.pitch = 0.0;  // Cm = 0
  a.lift_alphadot_per_rad = 2.0;
  a.lift_q_per_rad = 4.0;
  a.pitch_alphadot_per_rad = -3.0;
  a.pitch_q_per_rad = -6.0;

  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  const double rel = 1e-12;
  CHECK(std::abs(d.rates.alpha_rad) <= rel * kG / x.tas_mps);
  CHECK(std::abs(d.rates.tas_mps) <= rel * kG);
  CHECK(std::abs(d.rates.q_radps) <= rel * kG / x.tas_mps);
  CHECK(std::abs(d.rates.theta_rad) <= rel * kG / x.tas_mps);
  CHECK(std::abs(d.rates.gammaw_rad) <= rel * kG / x.tas_mps);
  CHECK(std::abs(d.rates.altitude_m) <= rel * x.tas_mps);
  CHECK(std::abs(d.rates.ze_m) <= rel * x.tas_mps);
  CHECK(std::abs(d.rates.beta_rad) <= rel * kG / x.tas_mps);
  CHECK(d.rates.p_radps == 0.0);
  CHECK(d.rates.r_radps == 0.0);
  CHECK_THAT(d.rates.xe_m, WithinAbs(x.tas_mps, 1e-12 * x.tas_mps));
  CHECK_THAT(d.rates.xew_m, WithinAbs(x.tas_mps, 1e-12 * x.tas_mps));
  CHECK_THAT(d.normal_accel_g, WithinAbs(std::cos(x.alpha_rad), 1e-12));  // 0.99916
  CHECK_THAT(d.normal_accel_g, WithinAbs(0.99916, 5e-6));
  CHECK_THAT(d.climb_angle_rad, WithinAbs(0.0, 1e-15));
  CHECK_THAT(d.climb_angle_approx_rad, WithinAbs(0.0, 1e-15));
  CHECK_THAT(d.aero_forces.lift_N, WithinAbs(lift * qs, 1e-9 * lift * qs));
  CHECK_THAT(d.aero_forces.drag_N, WithinAbs(drag * qs, 1e-9 * drag * qs));
}

TEST_CASE("without aerodynamics or thrust only gravity bends the path", "[airframe][gravity]") {
  AirframeState x = general_state();
  AirframeForcesInput in;
  in.aero = zero_aero();
  in.mass_properties = f111_like_inertia();
  in.dynamic_pressure_Pa = 0.0;
  const AirframeGeometry geo;
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);

  const Vector3d v_earth = earth_from_body(x) * body_air_velocity(x);
  const double gamma = std::asin(-v_earth.z() / x.tas_mps);
  CHECK_THAT(d.climb_angle_rad, WithinAbs(gamma, 1e-14));
  CHECK_THAT(d.rates.tas_mps, WithinAbs(-kG * std::sin(gamma), 1e-12));
  // The velocity vector turns only in the vertical plane, at g cos γ / V.
  CHECK_THAT(d.rates.gammaw_rad, WithinAbs(-kG * std::cos(gamma) / x.tas_mps, 1e-12));
  CHECK_THAT(d.rates.psiw_rad, WithinAbs(0.0, 1e-12));
  // Body-axis specific force is zero: no normal or lateral load.
  CHECK_THAT(d.normal_accel_g, WithinAbs(0.0, 1e-15));
  CHECK_THAT(d.air_path_accelerations.axw_mps2, WithinAbs(0.0, 1e-15));
  CHECK_THAT(d.air_path_accelerations.azw_mps2, WithinAbs(0.0, 1e-15));
}

TEST_CASE("rolling about the velocity vector with gravity cancelled", "[airframe][rotation]") {
  AirframeState x = general_state();
  x.theta_rad = -0.3;  // nose down, so drag (not thrust) balances gravity along x_s
  align_air_path_angles(x);
  const double roll_rate = 0.7;
  const Vector3d omega = roll_rate * body_from_wind(x.alpha_rad, x.beta_rad) * Vector3d::UnitX();
  x.p_radps = omega.x();
  x.q_radps = omega.y();
  x.r_radps = omega.z();

  // Aerodynamic force = −m g, in stability axes, through CL, CD and Dyδs.
  AirframeForcesInput in;
  in.dynamic_pressure_Pa = 20000.0;
  AirframeGeometry geo;
  const double qs = in.dynamic_pressure_Pa * geo.wing_area_m2;
  const Vector3d g_stability = body_from_stability(x.alpha_rad).transpose() * gravity_body(x);
  in.aero.lift = x.mass_kg * g_stability.z() / qs;
  in.aero.lift_elevator_zero = in.aero.lift;
  in.aero.lift_min_drag = in.aero.lift;
  in.aero.lift_break = in.aero.lift + 0.2;
  in.aero.drag_min = x.mass_kg * g_stability.x() / qs;
  in.aero.side_spoiler = -x.mass_kg * g_stability.y() / qs;
  REQUIRE(in.aero.drag_min > 0.0);
  in.mass_properties = {0.0, 3.0e5, 3.0e5, 3.0e5, 0.0, 0.0, 0.0};  // no gyroscopic coupling

  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  CHECK_THAT(d.alpha_dot_radps, WithinAbs(0.0, 1e-14));
  CHECK_THAT(d.beta_dot_radps, WithinAbs(0.0, 1e-14));
  CHECK_THAT(d.tas_dot_mps2, WithinAbs(0.0, 1e-12));
  CHECK(d.p_dot_radps2 == 0.0);
  CHECK(d.q_dot_radps2 == 0.0);
  CHECK(d.r_dot_radps2 == 0.0);
  CHECK_THAT(d.air_path_rates.pw_radps, WithinAbs(roll_rate, 1e-14));
  CHECK_THAT(d.air_path_rates.qw_radps, WithinAbs(0.0, 1e-14));
  CHECK_THAT(d.air_path_rates.rw_radps, WithinAbs(0.0, 1e-14));
  CHECK_THAT(d.rates.phiw_rad, WithinAbs(roll_rate, 1e-14));
  CHECK_THAT(d.rates.gammaw_rad, WithinAbs(0.0, 1e-14));
  CHECK_THAT(d.rates.psiw_rad, WithinAbs(0.0, 1e-14));

  // The body turns about a fixed Earth axis: R(t) = exp(ω_e t) R(0).
  const double dt = 1e-5;
  const Matrix3d c0 = earth_from_body(x);
  const Matrix3d c_minus = propagate(c0, omega, -dt);
  const Matrix3d c_plus = propagate(c0, omega, dt);
  const Euler expected = euler_rates_by_difference(c_minus, c_plus, dt);
  CHECK_THAT(d.rates.phi_rad, WithinAbs(expected.phi, 1e-8));
  CHECK_THAT(d.rates.theta_rad, WithinAbs(expected.theta, 1e-8));
  CHECK_THAT(d.rates.psi_rad, WithinAbs(expected.psi, 1e-8));
}

TEST_CASE("A3-A5 agree with body-axis Newton's law in u, v, w", "[airframe][translation]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);

  // u̇ = F/m + g − ω × v_b with the forces of the returned coefficients
  // (which contain the returned α̇ and β̇: this is the implicit fixed point).
  const Vector3d vb = body_air_velocity(x);
  const Vector3d vdot = body_force(x, in, geo, d.coefficients) / x.mass_kg + gravity_body(x) -
                        body_rates(x).cross(vb);
  const double u = vb.x(), v = vb.y(), w = vb.z(), tas = x.tas_mps;
  const double tas_dot = vb.dot(vdot) / tas;
  const double alpha_dot = (u * vdot.z() - w * vdot.x()) / (u * u + w * w);
  const double beta_dot = (tas * vdot.y() - v * tas_dot) / (tas * std::hypot(u, w));

  CHECK_THAT(d.tas_dot_mps2, WithinAbs(tas_dot, 1e-12 * kG));
  CHECK_THAT(d.alpha_dot_radps, WithinAbs(alpha_dot, 1e-12 * kG / tas));
  CHECK_THAT(d.beta_dot_radps, WithinAbs(beta_dot, 1e-12 * kG / tas));
  CHECK(std::abs(d.beta_dot_radps) > 1e-3);  // not a trivially zero comparison
}

// A3 and A4 as the report writes them (in radians), with the coefficients
// rebuilt by the public build-up at the returned α̇, β̇.
TEST_CASE("the exact alpha-dot and beta-dot satisfy the implicit A3 and A4",
          "[airframe][implicit]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);

  const AeroMotion motion{x.tas_mps, x.beta_rad,        x.p_radps,       x.q_radps,
                          x.r_radps, d.alpha_dot_radps, d.beta_dot_radps};
  const AeroForceMomentCoefficients c =
      aero_build_up(in.aero, in.surfaces, motion, in.weapons_drag_index, geo);
  const double qs = in.dynamic_pressure_Pa * geo.wing_area_m2;
  const double t = in.propulsion.thrust_N, m = x.mass_kg, tas = x.tas_mps;
  const double ca = std::cos(x.alpha_rad), sa = std::sin(x.alpha_rad);
  const double cb = std::cos(x.beta_rad), sb = std::sin(x.beta_rad);
  const double cf = std::cos(x.phi_rad), sf = std::sin(x.phi_rad);
  const double ct = std::cos(x.theta_rad), st = std::sin(x.theta_rad);
  const double at = x.alpha_rad - geo.thrust_offset_rad;
  const double a3 = (kG / tas) * (ca * cf * ct + sa * st) / cb +
                    (qs * c.z_force - t * std::sin(at)) / (m * tas * cb) + x.q_radps -
                    (x.p_radps * ca + x.r_radps * sa) * std::tan(x.beta_rad);
  const double a4 = (kG / tas) * (ca * sb * st + cb * sf * ct - sa * sb * cf * ct) +
                    (x.p_radps * sa - x.r_radps * ca) +
                    (qs * (c.y_force * cb - c.x_force * sb) - t * std::cos(at) * sb) / (m * tas);
  CHECK(std::abs(a3 - d.alpha_dot_radps) < 1e-12 * std::abs(d.alpha_dot_radps));
  CHECK(std::abs(a4 - d.beta_dot_radps) < 1e-12 * std::abs(d.beta_dot_radps));

  // Evaluating the right-hand side at α̇ = 0 instead (lagging it) would leave
  // the residual k α̇, k = q̄ S CLα̇ c̄ / (2 m V² cos β): 0.66 % here.
  AeroMotion lagged = motion;
  lagged.alpha_dot_radps = 0.0;
  const auto c_lagged = aero_build_up(in.aero, in.surfaces, lagged, in.weapons_drag_index, geo);
  const double a3_lagged = a3 + qs * (c_lagged.z_force - c.z_force) / (m * tas * cb);
  const double k = qs * in.aero.lift_alphadot_per_rad * geo.mean_chord_m / (2 * m * tas * tas * cb);
  CHECK_THAT(a3_lagged - d.alpha_dot_radps, WithinAbs(k * d.alpha_dot_radps, 1e-15));
  CHECK(k > 1e-3);
}

TEST_CASE("A6-A15 agree with Euler's equations I w' = M - w x I w", "[airframe][rotation]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  const MassProperties& mp = in.mass_properties;
  Matrix3d inertia;
  inertia << mp.ixx_kgm2, 0, -mp.ixz_kgm2, 0, mp.iyy_kgm2, 0, -mp.ixz_kgm2, 0, mp.izz_kgm2;
  const double qs = in.dynamic_pressure_Pa * geo.wing_area_m2;
  const Vector3d moment = qs * Vector3d(geo.wing_span_m * d.coefficients.rolling_moment,
                                        geo.mean_chord_m * d.coefficients.pitching_moment,
                                        geo.wing_span_m * d.coefficients.yawing_moment);
  const Vector3d w = body_rates(x);
  const Vector3d wdot = inertia.fullPivLu().solve(moment - w.cross(inertia * w));
  CHECK_THAT(d.p_dot_radps2, WithinAbs(wdot.x(), 1e-12 * std::abs(wdot.x())));
  CHECK_THAT(d.q_dot_radps2, WithinAbs(wdot.y(), 1e-12 * std::abs(wdot.y())));
  CHECK_THAT(d.r_dot_radps2, WithinAbs(wdot.z(), 1e-12 * std::abs(wdot.z())));
  CHECK(d.rates.p_radps == d.p_dot_radps2);
  CHECK(d.rates.q_radps == d.q_dot_radps2);
  CHECK(d.rates.r_radps == d.r_dot_radps2);
}

TEST_CASE("body and air-path kinematics agree with propagated rotations",
          "[airframe][kinematics]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  const double dt = 1e-5;

  SECTION("A16-A18 body Euler rates") {
    const Matrix3d c = earth_from_body(x);
    const Euler e = euler_rates_by_difference(propagate(c, body_rates(x), -dt),
                                              propagate(c, body_rates(x), dt), dt);
    CHECK_THAT(d.rates.phi_rad, WithinAbs(e.phi, 1e-8));
    CHECK_THAT(d.rates.theta_rad, WithinAbs(e.theta, 1e-8));
    CHECK_THAT(d.rates.psi_rad, WithinAbs(e.psi, 1e-8));
  }
  SECTION("A19-A21 (with A20's + cos phi cos psi) and A28-A30 are C_nb v_b") {
    const Vector3d v = earth_from_body(x) * body_air_velocity(x);
    CHECK_THAT(d.rates.xe_m, WithinAbs(v.x(), 1e-12));
    CHECK_THAT(d.rates.ye_m, WithinAbs(v.y(), 1e-12));
    CHECK_THAT(d.rates.ze_m, WithinAbs(v.z(), 1e-12));
    CHECK_THAT(d.rates.xew_m, WithinAbs(v.x(), 1e-12));
    CHECK_THAT(d.rates.yew_m, WithinAbs(v.y(), 1e-12));
    CHECK_THAT(d.rates.altitude_m, WithinAbs(-v.z(), 1e-12));
  }
  SECTION("A22-A27 air-path rates and angles") {
    // C_nw(t ± dt) from the propagated body attitude and α ± α̇ dt, β ± β̇ dt.
    auto wind_dcm = [&](double s) -> Matrix3d {
      return propagate(earth_from_body(x), body_rates(x), s * dt) *
             body_from_wind(x.alpha_rad + s * dt * d.alpha_dot_radps,
                            x.beta_rad + s * dt * d.beta_dot_radps);
    };
    const Matrix3d c_minus = wind_dcm(-1.0), c_plus = wind_dcm(1.0);
    const Matrix3d omega_skew = earth_from_wind(x).transpose() * (c_plus - c_minus) / (2 * dt);
    CHECK_THAT(d.air_path_rates.pw_radps, WithinAbs(omega_skew(2, 1), 1e-8));
    CHECK_THAT(d.air_path_rates.qw_radps, WithinAbs(omega_skew(0, 2), 1e-8));
    CHECK_THAT(d.air_path_rates.rw_radps, WithinAbs(omega_skew(1, 0), 1e-8));
    const Euler e = euler_rates_by_difference(c_minus, c_plus, dt);
    CHECK_THAT(d.rates.phiw_rad, WithinAbs(e.phi, 1e-8));
    CHECK_THAT(d.rates.gammaw_rad, WithinAbs(e.theta, 1e-8));
    CHECK_THAT(d.rates.psiw_rad, WithinAbs(e.psi, 1e-8));
  }
}

TEST_CASE("air-path accelerations A31-A33 are the stability-axis specific force / cos beta",
          "[airframe][outputs]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  const Vector3d f_stability =
      body_from_stability(x.alpha_rad).transpose() * body_force(x, in, geo, d.coefficients);
  const double scale = -1.0 / (x.mass_kg * std::cos(x.beta_rad));
  CHECK_THAT(d.air_path_accelerations.axw_mps2, WithinAbs(scale * f_stability.x(), 1e-12));
  CHECK_THAT(d.air_path_accelerations.ayw_mps2, WithinAbs(scale * f_stability.y(), 1e-12));
  CHECK_THAT(d.air_path_accelerations.azw_mps2, WithinAbs(scale * f_stability.z(), 1e-12));
  CHECK(d.air_path_accelerations.azw_mps2 > 0.0);  // lift positive along −z_w
}

TEST_CASE("A34 is the Stevens-Lewis normal load factor over cos beta", "[airframe][outputs]") {
  AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  // Stevens & Lewis: n_z = −(body z-axis aerodynamic + thrust force)/(m g).
  auto stevens_lewis = [&](const AirframeState& s, const AirframeDerivatives& d) {
    return -body_force(s, in, geo, d.coefficients).z() / (s.mass_kg * kG);
  };
  const AirframeDerivatives d = airframe_derivatives(x, in, geo);
  CHECK_THAT(d.normal_accel_g * std::cos(x.beta_rad), WithinAbs(stevens_lewis(x, d), 1e-12));
  CHECK(std::abs(d.normal_accel_g - stevens_lewis(x, d)) > 1e-4);  // the printed 1/cos β

  x.beta_rad = 0.0;
  align_air_path_angles(x);
  const AirframeDerivatives d0 = airframe_derivatives(x, in, geo);
  CHECK_THAT(d0.normal_accel_g, WithinAbs(stevens_lewis(x, d0), 1e-12));
}

TEST_CASE("C39 lateral acceleration at the accelerometer", "[airframe][outputs]") {
  AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();  // Xacc 4.56 m, Zacc 0.7 m
  // Specific force at r = (Xacc, 0, Zacc): f_cg + ω̇ × r (centripetal term dropped by C39).
  auto exact_without_centripetal = [&](const AirframeState& s, const AirframeDerivatives& d) {
    const double fy = body_force(s, in, geo, d.coefficients).y() / s.mass_kg;
    return fy + d.r_dot_radps2 * geo.accelerometer_x_m - d.p_dot_radps2 * geo.accelerometer_z_m;
  };
  SECTION("exact at zero sideslip") {
    x.beta_rad = 0.0;
    align_air_path_angles(x);
    const AirframeDerivatives d = airframe_derivatives(x, in, geo);
    CHECK_THAT(d.lateral_accel_g * kG, WithinAbs(exact_without_centripetal(x, d), 1e-11));
  }
  SECTION("with sideslip it omits V' sin beta and the (1 - cos beta) share") {
    const AirframeDerivatives d = airframe_derivatives(x, in, geo);
    const double lateral_stability_rate =
        d.beta_dot_radps - x.p_radps * std::sin(x.alpha_rad) + x.r_radps * std::cos(x.alpha_rad);
    const double difference = x.tas_mps * (1.0 - std::cos(x.beta_rad)) * lateral_stability_rate -
                              d.tas_dot_mps2 * std::sin(x.beta_rad);
    CHECK_THAT(d.lateral_accel_g * kG - exact_without_centripetal(x, d),
               WithinAbs(difference, 1e-11));
  }
}

TEST_CASE("climb angles: A35 approximation and the exact value", "[airframe][outputs]") {
  const AirframeState x = general_state();
  const AirframeDerivatives d = airframe_derivatives(x, general_input(), offset_geometry());
  CHECK_THAT(d.climb_angle_approx_rad,
             WithinAbs(0.25 - 0.15 * std::cos(0.6) - 0.08 * std::sin(0.6), 1e-15));
  CHECK_THAT(d.climb_angle_rad, WithinAbs(x.gammaw_rad, 1e-14));  // still air: = x53
}

TEST_CASE("fuel burn A36: dm/dt = -fuel flow / 7934.4", "[airframe][fuel]") {
  AirframeForcesInput in = general_input();
  in.propulsion.fuel_flow_lbph = 15868.8;  // 2 × 7934.4 lb/h
  const AirframeDerivatives d = airframe_derivatives(general_state(), in, offset_geometry());
  CHECK_THAT(d.rates.mass_kg, WithinAbs(-2.0, 1e-15));
}

std::array<double*, 19> fields(AirframeState& s) {
  static_assert(sizeof(AirframeState) == 19 * sizeof(double), "a field is missing here");
  return {&s.alpha_rad, &s.beta_rad, &s.tas_mps,    &s.p_radps,    &s.q_radps,
          &s.r_radps,   &s.phi_rad,  &s.theta_rad,  &s.psi_rad,    &s.xe_m,
          &s.ye_m,      &s.ze_m,     &s.phiw_rad,   &s.gammaw_rad, &s.psiw_rad,
          &s.xew_m,     &s.yew_m,    &s.altitude_m, &s.mass_kg};
}

TEST_CASE("add_scaled advances every field", "[airframe][state]") {
  AirframeState x, rate;
  for (std::size_t i = 0; i < 19; ++i) {
    *fields(x)[i] = static_cast<double>(i + 1);
    *fields(rate)[i] = 100.0 * static_cast<double>(i + 1);
  }
  AirframeState y = add_scaled(x, 0.5, rate);
  for (std::size_t i = 0; i < 19; ++i) {
    CHECK(*fields(y)[i] == 51.0 * static_cast<double>(i + 1));
  }
}

TEST_CASE("singular states and bad inertias are reported", "[airframe][errors]") {
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo;
  AirframeState x = general_state();
  x.tas_mps = 0.0;
  CHECK_THROWS_AS(airframe_derivatives(x, in, geo), ComputationError);
  x = general_state();
  x.theta_rad = M_PI / 2;
  CHECK_THROWS_AS(airframe_derivatives(x, in, geo), ComputationError);
  x = general_state();
  x.mass_kg = 0.0;
  CHECK_THROWS_AS(airframe_derivatives(x, in, geo), ComputationError);
  AirframeForcesInput bad = in;
  bad.mass_properties.ixz_kgm2 = 1.0e6;  // Ixx Izz − Ixz² < 0
  CHECK_THROWS_WITH(airframe_derivatives(general_state(), bad, geo), Catch::Contains("ixz_kgm2"));
}

// Moving air (docs/environment.md, "Equations of motion in moving air").

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every field bit for bit, so that a −0 turned +0 fails too.
void require_identical(AirframeState a, AirframeState b) {
  const auto fa = fields(a);
  const auto fb = fields(b);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    INFO("field " << i);
    CHECK(same_bits(*fa[i], *fb[i]));
  }
}

AirMassMotion general_motion() {
  AirMassMotion m;
  m.wind_ned_mps = {10.0, -5.0, 2.0};
  m.wind_time_rate_ned_mps2 = {0.3, -0.2, 0.1};
  m.wind_altitude_gradient_ned_per_s = {0.01, 0.02, -0.005};
  m.gust_body_mps = {3.0, -2.0, 4.0};
  m.gust_body_rate_mps2 = {0.5, 0.7, -0.4};
  m.gust_rates_radps = {0.01, -0.02, 0.03};
  return m;
}

Vector3d vec(const NedVector& v) { return {v.north, v.east, v.down}; }
Vector3d vec(const BodyVector& v) { return {v.x, v.y, v.z}; }

TEST_CASE("still air takes the report's equations bit for bit", "[airframe][wind]") {
  AirframeState x = general_state();
  x.beta_rad = -0.0;  // a signed zero that an added +0.0 would flip
  align_air_path_angles(x);
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirframeDerivatives still = airframe_derivatives(x, in, geo);
  const AirframeDerivatives calm = airframe_derivatives(x, in, geo, AirMassMotion{});
  require_identical(still.rates, calm.rates);
  CHECK(same_bits(still.lateral_accel_g, calm.lateral_accel_g));
  CHECK(same_bits(still.normal_accel_g, calm.normal_accel_g));
  CHECK(vec(calm.air_mass_velocity_ned_mps).isZero(0.0));
}

TEST_CASE("a steady uniform wind moves only the positions", "[airframe][wind]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  AirMassMotion wind;
  wind.wind_ned_mps = {-3.0, 20.0, 1.5};
  const AirframeDerivatives still = airframe_derivatives(x, in, geo);
  const AirframeDerivatives d = airframe_derivatives(x, in, geo, wind);
  AirframeState expected = still.rates;
  expected.xe_m += -3.0;
  expected.ye_m += 20.0;
  expected.ze_m += 1.5;
  expected.xew_m += -3.0;
  expected.yew_m += 20.0;
  expected.altitude_m -= 1.5;
  require_identical(d.rates, expected);
  CHECK(d.normal_accel_g == still.normal_accel_g);
  CHECK(d.lateral_accel_g == still.lateral_accel_g);
}

// Newton in an inertial frame, written independently of A3–A5: with
// v_in = v_air + W_b + u_g in body axes and d(C_bn W)/dt = −ω×W_b + C_bn Ẇ,
// dv_in/dt + ω×v_in = F/m + g.
TEST_CASE("moving air: A3-A5 satisfy Newton's law for the inertial velocity", "[airframe][wind]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirMassMotion m = general_motion();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo, m);

  const Matrix3d c_nb = earth_from_body(x);
  const Vector3d omega = body_rates(x);
  const Vector3d v_air = body_air_velocity(x);
  const Vector3d ug = vec(m.gust_body_mps);
  const Vector3d v_in_ned = c_nb * (v_air + ug) + vec(m.wind_ned_mps);
  CHECK_THAT(d.rates.xe_m, WithinAbs(v_in_ned.x(), 1e-12));
  CHECK_THAT(d.rates.ye_m, WithinAbs(v_in_ned.y(), 1e-12));
  CHECK_THAT(d.rates.ze_m, WithinAbs(v_in_ned.z(), 1e-12));
  CHECK_THAT(d.rates.xew_m, WithinAbs(v_in_ned.x(), 1e-9));
  CHECK_THAT(d.rates.yew_m, WithinAbs(v_in_ned.y(), 1e-9));
  CHECK_THAT(d.rates.altitude_m, WithinAbs(-v_in_ned.z(), 1e-9));

  const double a = x.alpha_rad, b = x.beta_rad;
  const Vector3d e(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
  const Vector3d de_da(-std::sin(a) * std::cos(b), 0.0, std::cos(a) * std::cos(b));
  const Vector3d de_db(-std::cos(a) * std::sin(b), std::cos(b), -std::sin(a) * std::sin(b));
  const Vector3d v_air_dot =
      d.tas_dot_mps2 * e + x.tas_mps * (d.alpha_dot_radps * de_da + d.beta_dot_radps * de_db);
  const Vector3d wind_b = c_nb.transpose() * vec(m.wind_ned_mps);
  const Vector3d wind_dot_ned =
      vec(m.wind_time_rate_ned_mps2) + vec(m.wind_altitude_gradient_ned_per_s) * (-v_in_ned.z());
  const Vector3d v_in_dot = v_air_dot - omega.cross(wind_b) + c_nb.transpose() * wind_dot_ned +
                            vec(m.gust_body_rate_mps2);
  const Vector3d lhs = v_in_dot + omega.cross(v_air + wind_b + ug);
  const Vector3d rhs = body_force(x, in, geo, d.coefficients) / x.mass_kg + gravity_body(x);
  CHECK_THAT(lhs.x(), WithinAbs(rhs.x(), 1e-11 * kG));
  CHECK_THAT(lhs.y(), WithinAbs(rhs.y(), 1e-11 * kG));
  CHECK_THAT(lhs.z(), WithinAbs(rhs.z(), 1e-11 * kG));

  // The wind really changed the answer (the check is not of still air).
  const AirframeDerivatives still = airframe_derivatives(x, in, geo);
  CHECK(std::abs(d.alpha_dot_radps - still.alpha_dot_radps) > 1e-4);
  CHECK(std::abs(d.beta_dot_radps - still.beta_dot_radps) > 1e-4);
  CHECK(std::abs(d.tas_dot_mps2 - still.tas_dot_mps2) > 1e-2);
}

TEST_CASE("moving air: the aerodynamics see the rates relative to the air", "[airframe][wind]") {
  const AirframeState x = general_state();
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  const AirMassMotion m = general_motion();
  const AirframeDerivatives d = airframe_derivatives(x, in, geo, m);
  const AeroMotion relative{x.tas_mps,
                            x.beta_rad,
                            x.p_radps - m.gust_rates_radps.x,
                            x.q_radps - m.gust_rates_radps.y,
                            x.r_radps - m.gust_rates_radps.z,
                            d.alpha_dot_radps,
                            d.beta_dot_radps};
  const AeroForceMomentCoefficients c =
      aero_build_up(in.aero, in.surfaces, relative, in.weapons_drag_index, geo);
  CHECK_THAT(d.coefficients.rolling_moment, WithinAbs(c.rolling_moment, 1e-14));
  CHECK_THAT(d.coefficients.pitching_moment, WithinAbs(c.pitching_moment, 1e-14));
  CHECK_THAT(d.coefficients.yawing_moment, WithinAbs(c.yawing_moment, 1e-14));
  CHECK_THAT(d.coefficients.y_force, WithinAbs(c.y_force, 1e-14));
  CHECK_THAT(d.coefficients.z_force, WithinAbs(c.z_force, 1e-14));
}

// An accelerometer feels aerodynamic and thrust force only. Without the
// unsteady α̇/β̇ derivatives a disturbance that only accelerates the air
// leaves those forces, and so both accelerometer outputs, as in still air,
// although α̇ and β̇ (from which C39 is formed) change.
TEST_CASE("moving air: the accelerometer outputs stay specific force", "[airframe][wind]") {
  const AirframeState x = general_state();
  AirframeForcesInput in = general_input();
  in.aero.lift_alphadot_per_rad = 0.0;
  in.aero.pitch_alphadot_per_rad = 0.0;
  in.aero.side_betadot_per_rad = 0.0;
  const AirframeGeometry geo = offset_geometry();
  AirMassMotion m;
  m.gust_body_rate_mps2 = {0.5, 2.0, -3.0};
  m.wind_time_rate_ned_mps2 = {0.2, -0.6, 0.4};
  const AirframeDerivatives still = airframe_derivatives(x, in, geo);
  const AirframeDerivatives d = airframe_derivatives(x, in, geo, m);
  CHECK(std::abs(d.beta_dot_radps - still.beta_dot_radps) > 1e-3);
  CHECK_THAT(d.lateral_accel_g, WithinAbs(still.lateral_accel_g, 1e-13));
  CHECK_THAT(d.normal_accel_g, WithinAbs(still.normal_accel_g, 1e-13));
  // The specific force the wind adds is what it should be, in body axes.
  const Vector3d wind_rate_b = earth_from_body(x).transpose() * vec(m.wind_time_rate_ned_mps2);
  const Vector3d expected = -wind_rate_b - vec(m.gust_body_rate_mps2);
  CHECK(vec(d.wind_specific_force_body_mps2).isApprox(expected, 1e-14));
}

// What a rates-only evaluation keeps equals the full evaluation's, bit for
// bit; the report's outputs it skips are zero.
void require_rates_only_matches(const AirframeDerivatives& full, const AirframeDerivatives& fast) {
  require_identical(full.rates, fast.rates);
  const double kept[][2] = {
      {full.alpha_dot_radps, fast.alpha_dot_radps},
      {full.beta_dot_radps, fast.beta_dot_radps},
      {full.tas_dot_mps2, fast.tas_dot_mps2},
      {full.p_dot_radps2, fast.p_dot_radps2},
      {full.q_dot_radps2, fast.q_dot_radps2},
      {full.r_dot_radps2, fast.r_dot_radps2},
      {full.air_path_rates.qw_radps, fast.air_path_rates.qw_radps},
      {full.coefficients.z_force, fast.coefficients.z_force},
      {full.coefficients.rolling_moment, fast.coefficients.rolling_moment},
      {full.trig.alpha.s, fast.trig.alpha.s},
      {full.trig.psiw.c, fast.trig.psiw.c},
      {full.wind_specific_force_body_mps2.y, fast.wind_specific_force_body_mps2.y},
      {full.air_mass_velocity_ned_mps.down, fast.air_mass_velocity_ned_mps.down}};
  for (const auto& pair : kept) {
    CHECK(same_bits(pair[0], pair[1]));
  }
  CHECK(fast.normal_accel_g == 0.0);
  CHECK(fast.climb_angle_rad == 0.0);
  CHECK(fast.lateral_accel_g == 0.0);
  CHECK(fast.aero_forces.lift_N == 0.0);
  CHECK(full.normal_accel_g != 0.0);  // the full one did compute them
}

TEST_CASE("a rates-only evaluation gives the full one's rates, still and moving air",
          "[airframe][rates]") {
  AirframeState x = general_state();
  align_air_path_angles(x);
  const AirframeForcesInput in = general_input();
  const AirframeGeometry geo = offset_geometry();
  require_rates_only_matches(airframe_derivatives(x, in, geo),
                             airframe_derivatives(x, in, geo, AirframeEvaluation::kRatesOnly));
  const AirMassMotion m = general_motion();
  require_rates_only_matches(airframe_derivatives(x, in, geo, m),
                             airframe_derivatives(x, in, geo, m, AirframeEvaluation::kRatesOnly));
}

}  // namespace
}  // namespace f111
