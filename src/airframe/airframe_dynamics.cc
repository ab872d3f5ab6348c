#include "f111/airframe/airframe_dynamics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

// Below this |cos| an Euler-angle set (A16–A18, A25–A27) or the 1/cos β of
// A3 is singular; below this |1 + ...| the implicit α̇/β̇ equations are.
constexpr double kSingularCosine = 1e-9;
constexpr double kSingularImplicitFactor = 1e-9;

SinCos sin_cos(double angle_rad) { return {std::sin(angle_rad), std::cos(angle_rad)}; }

using StateTrig = AirframeStateTrig;

StateTrig state_trig(const AirframeState& x) {
  return {sin_cos(x.alpha_rad), sin_cos(x.beta_rad), sin_cos(x.phi_rad),    sin_cos(x.theta_rad),
          sin_cos(x.psi_rad),   sin_cos(x.phiw_rad), sin_cos(x.gammaw_rad), sin_cos(x.psiw_rad)};
}

// Earth-axes velocity relative to the air mass. The position rates are this
// plus the wind, which is zero in the report's still air (see the header).
struct NedVelocity {
  double north_mps;
  double east_mps;
  double down_mps;
};

// A body-axes vector rotated to Earth axes with the body Euler angles: the
// direction cosines C_nb of A19–A21.
NedVelocity body_to_ned(double u, double v, double w, const StateTrig& t) {
  const SinCos& f = t.phi;
  const SinCos& h = t.theta;
  const SinCos& y = t.psi;
  return {u * h.c * y.c + v * (f.s * h.s * y.c - f.c * y.s) + w * (f.c * h.s * y.c + f.s * y.s),
          // A20: the OCR prints "− cφ cψ"; the DCM row (and a level sideslip
          // with ψ = 0 moving East) needs "+".
          u * h.c * y.s + v * (f.s * h.s * y.s + f.c * y.c) + w * (f.c * h.s * y.s - f.s * y.c),
          -u * h.s + v * f.s * h.c + w * f.c * h.c};
}

// Body-axes air velocity V(cα cβ, sβ, sα cβ) rotated to Earth axes with the
// body Euler angles (A19–A21).
NedVelocity air_velocity_from_body(double tas_mps, const StateTrig& t) {
  const NedVelocity unit = body_to_ned(t.alpha.c * t.beta.c, t.beta.s, t.alpha.s * t.beta.c, t);
  return {tas_mps * unit.north_mps, tas_mps * unit.east_mps, tas_mps * unit.down_mps};
}

// An Earth-axes vector in body axes: C_bn = C_nbᵀ.
BodyVector ned_to_body(const NedVelocity& n, const StateTrig& t) {
  const SinCos& f = t.phi;
  const SinCos& h = t.theta;
  const SinCos& y = t.psi;
  return {n.north_mps * h.c * y.c + n.east_mps * h.c * y.s - n.down_mps * h.s,
          n.north_mps * (f.s * h.s * y.c - f.c * y.s) + n.east_mps * (f.s * h.s * y.s + f.c * y.c) +
              n.down_mps * f.s * h.c,
          n.north_mps * (f.c * h.s * y.c + f.s * y.s) + n.east_mps * (f.c * h.s * y.s - f.s * y.c) +
              n.down_mps * f.c * h.c};
}

// The air velocity along x_w with the air-path angles (A28–A30).
NedVelocity air_velocity_from_air_path(double tas_mps, const StateTrig& t) {
  return {tas_mps * t.gammaw.c * t.psiw.c, tas_mps * t.gammaw.c * t.psiw.s, -tas_mps * t.gammaw.s};
}

// Gravity per unit mass on x_w (A5), y_w (A4) and z_s (A3, before 1/cos β).
struct GravityComponents {
  double along_xw;
  double along_yw;
  double along_zs;
};

GravityComponents gravity_components(const StateTrig& t) {
  const SinCos& a = t.alpha;
  const SinCos& b = t.beta;
  const double gx = -t.theta.s;  // gravity direction in body axes
  const double gy = t.phi.s * t.theta.c;
  const double gz = t.phi.c * t.theta.c;
  // A4: the OCR prints "− cos x1 sin x2 sin x8" and "sin x7" in the last term;
  // the projection on y_w = (−sβ cα, cβ, −sβ sα) gives "+" and cos φ.
  return {kGravity_mps2 * (a.c * b.c * gx + b.s * gy + a.s * b.c * gz),
          kGravity_mps2 * (-a.c * b.s * gx + b.c * gy - a.s * b.s * gz),
          kGravity_mps2 * (-a.s * gx + a.c * gz)};
}

// What a moving air mass adds to the still-air equations at one instant
// (docs/environment.md, "Equations of motion in moving air").
struct MovingAir {
  GravityComponents specific_force;  // f_w = −ω×u_g − C_bn Ẇ − u̇_g on x_w, y_w, z_s
  BodyVector specific_force_body;    // the same in body axes
  BodyVector rates_radps;            // p_g, q_g, r_g: the aerodynamics see ω − ω_g
  NedVelocity velocity;              // W_n + C_nb u_g, added to both position rates
};

// A body-axes specific force on the axes A5 (x_w), A4 (y_w) and A3 (z_s)
// project gravity on (the rows of C_wb and of C_sb).
GravityComponents wind_axes_projection(const BodyVector& f, const StateTrig& t) {
  const SinCos& a = t.alpha;
  const SinCos& b = t.beta;
  return {a.c * b.c * f.x + b.s * f.y + a.s * b.c * f.z,
          -a.c * b.s * f.x + b.c * f.y - a.s * b.s * f.z, -a.s * f.x + a.c * f.z};
}

// dv_air/dt = F/m − ω×v_air − ω×u_g − C_bn Ẇ − u̇_g: the last three terms.
// Ẇ = ∂W/∂t + (∂W/∂h) ḣ along the path, with ḣ the inertial climb rate
// (x57's rate: air velocity plus the air mass's own).
MovingAir moving_air(const AirframeState& x, const StateTrig& t, const AirMassMotion& m) {
  const BodyVector& ug = m.gust_body_mps;
  const NedVelocity gust_ned = body_to_ned(ug.x, ug.y, ug.z, t);
  const NedVelocity air_mass{m.wind_ned_mps.north + gust_ned.north_mps,
                             m.wind_ned_mps.east + gust_ned.east_mps,
                             m.wind_ned_mps.down + gust_ned.down_mps};
  const double climb_rate_mps =
      -(air_velocity_from_air_path(x.tas_mps, t).down_mps + air_mass.down_mps);
  const NedVector& dw_dt = m.wind_time_rate_ned_mps2;
  const NedVector& dw_dh = m.wind_altitude_gradient_ned_per_s;
  const BodyVector wind_rate = ned_to_body(
      {dw_dt.north + dw_dh.north * climb_rate_mps, dw_dt.east + dw_dh.east * climb_rate_mps,
       dw_dt.down + dw_dh.down * climb_rate_mps},
      t);
  const double p = x.p_radps, q = x.q_radps, r = x.r_radps;
  const BodyVector& ug_dot = m.gust_body_rate_mps2;
  const BodyVector f{-(q * ug.z - r * ug.y) - wind_rate.x - ug_dot.x,
                     -(r * ug.x - p * ug.z) - wind_rate.y - ug_dot.y,
                     -(p * ug.y - q * ug.x) - wind_rate.z - ug_dot.z};
  return {wind_axes_projection(f, t), f, m.gust_rates_radps, air_mass};
}

void require_nonsingular(const AirframeState& x, const StateTrig& t) {
  auto check = [](bool ok, const char* what, double value) {
    if (!ok) {
      throw ComputationError(fmt::format("airframe equations of motion: {} ({})", what, value));
    }
  };
  check(x.tas_mps > 0.0, "true airspeed is not positive, m/s", x.tas_mps);
  check(x.mass_kg > 0.0, "mass is not positive, kg", x.mass_kg);
  check(t.beta.c > kSingularCosine, "|sideslip| reaches 90 deg, rad", x.beta_rad);
  check(std::abs(t.theta.c) > kSingularCosine, "pitch attitude at +-90 deg, rad", x.theta_rad);
  check(std::abs(t.gammaw.c) > kSingularCosine, "air-path climb angle at +-90 deg, rad",
        x.gammaw_rad);
}

void require_valid_inertia(const MassProperties& mp) {
  const double c0 = mp.ixx_kgm2 * mp.izz_kgm2 - mp.ixz_kgm2 * mp.ixz_kgm2;
  if (mp.ixx_kgm2 > 0.0 && mp.iyy_kgm2 > 0.0 && mp.izz_kgm2 > 0.0 && c0 > 0.0) {
    return;
  }
  throw InputError(InputErrorDetail{
      "mass properties", "ixx_kgm2, iyy_kgm2, izz_kgm2, ixz_kgm2",
      fmt::format("{}, {}, {}, {}", mp.ixx_kgm2, mp.iyy_kgm2, mp.izz_kgm2, mp.ixz_kgm2),
      "Ixx, Iyy, Izz > 0 and Ixx Izz - Ixz^2 > 0", "the inertia matrix must be positive definite"});
}

[[noreturn]] void throw_singular_implicit(const char* what, double implicit_factor) {
  throw ComputationError(
      fmt::format("airframe equations of motion: the implicit {} equation is singular "
                  "(factor {})",
                  what, implicit_factor));
}

// The check inlines; the message is built out of line.
double solve_linear(double explicit_part, double implicit_factor, const char* what) {
  if (!(std::abs(implicit_factor) > kSingularImplicitFactor)) [[unlikely]] {
    throw_singular_implicit(what, implicit_factor);
  }
  return explicit_part / implicit_factor;
}

struct BodyAngularAcceleration {
  double p_dot, q_dot, r_dot;
};

// A6–A15: Euler's equations with Ixz = ∫ x z dm, solved for ṗ and ṙ.
BodyAngularAcceleration angular_acceleration(const AirframeState& x, const MassProperties& mp,
                                             const AeroForceMomentCoefficients& c, double qs,
                                             const AirframeGeometry& geometry) {
  const double ixx = mp.ixx_kgm2, iyy = mp.iyy_kgm2, izz = mp.izz_kgm2, ixz = mp.ixz_kgm2;
  const double p = x.p_radps, q = x.q_radps, r = x.r_radps;
  const double c0 = ixx * izz - ixz * ixz;                                  // A11
  const double c1 = ixx / c0, c2 = iyy / c0, c3 = izz / c0, c4 = ixz / c0;  // A12–A15
  const double roll =
      c4 * p * q + (c2 - c3) * q * r + qs * geometry.wing_span_m * c.rolling_moment / c0;  // A9
  const double yaw =
      -c4 * q * r + (c1 - c2) * p * q + qs * geometry.wing_span_m * c.yawing_moment / c0;  // A10
  return {izz * roll + ixz * yaw,                                                          // A6
          (ixz * (r * r - p * p) + (izz - ixx) * p * r +
           qs * geometry.mean_chord_m * c.pitching_moment) /
              iyy,                  // A7
          ixx * yaw + ixz * roll};  // A8
}

// The thrust vector (cos δti, 0, sin δti) T in stability axes (A3–A5, A34).
struct ThrustComponents {
  double along_xs;  // T cos(α − δti)
  double along_zs;  // −T sin(α − δti)
  double along_zb;  // T sin δti
};

ThrustComponents thrust_components(double thrust_N, const StateTrig& t,
                                   const AirframeGeometry& geometry) {
  // δti = 0 on the F-111C: skip its trigonometry on the hot path.
  const SinCos offset =
      geometry.thrust_offset_rad == 0.0 ? SinCos{0.0, 1.0} : sin_cos(geometry.thrust_offset_rad);
  const double cos_alpha_minus_offset = t.alpha.c * offset.c + t.alpha.s * offset.s;
  const double sin_alpha_minus_offset = t.alpha.s * offset.c - t.alpha.c * offset.s;
  return {thrust_N * cos_alpha_minus_offset, -thrust_N * sin_alpha_minus_offset,
          thrust_N * offset.s};
}

// The air-relative motion of A3–A5 with the coefficients that include the
// α̇ and β̇ terms.
struct FlowRates {
  double alpha_dot_radps;
  double beta_dot_radps;
  double tas_dot_mps2;
  AeroForceMomentCoefficients coefficients;
};

// A3–A5 with their coefficients. A3 has α̇ on both sides through
// Cz = Cz(α̇ = 0) + (∂Cz/∂α̇) α̇ and A4 has β̇ through Cy; both are linear and
// uncoupled (Cx holds neither), so each is solved exactly, not lagged a step.
//
// In moving air the wind's specific force enters each equation the way
// gravity does, and the quasi-steady coefficients take the rates relative to
// the air, ω − ω_g; the kinematic q, p, r terms stay inertial.
FlowRates flow_rates(const AirframeState& x, const AirframeForcesInput& in,
                     const AirframeGeometry& geometry, const StateTrig& t,
                     const ThrustComponents& thrust, const MovingAir* air) {
  const double v = x.tas_mps;
  const double m = x.mass_kg;
  const double qs = in.dynamic_pressure_Pa * geometry.wing_area_m2;
  const double p = x.p_radps, q = x.q_radps, r = x.r_radps;
  const SinCos& a = t.alpha;
  const SinCos& b = t.beta;
  GravityComponents g = gravity_components(t);
  AeroMotion quasi_steady_motion{v, x.beta_rad, p, q, r, 0.0, 0.0};
  if (air != nullptr) {  // a branch, not an added zero: still air stays bit-identical
    g.along_xw += air->specific_force.along_xw;
    g.along_yw += air->specific_force.along_yw;
    g.along_zs += air->specific_force.along_zs;
    quasi_steady_motion.p_radps = p - air->rates_radps.x;
    quasi_steady_motion.q_radps = q - air->rates_radps.y;
    quasi_steady_motion.r_radps = r - air->rates_radps.z;
  }
  const AeroForceMomentCoefficients c0 =
      aero_build_up(in.aero, in.surfaces, quasi_steady_motion, in.weapons_drag_index, geometry);
  const UnsteadyAeroSlopes slopes = unsteady_aero_slopes(in.aero, v, geometry);

  const double alpha_force_scale = 1.0 / (m * v * b.c);
  const double alpha_dot = solve_linear(
      g.along_zs / (v * b.c) + (qs * c0.z_force + thrust.along_zs) * alpha_force_scale + q -
          (p * a.c + r * a.s) * (b.s / b.c),
      1.0 - qs * slopes.z_force_per_alpha_dot_s * alpha_force_scale, "alpha-dot (A3)");
  // Thrust projects on y_w as −T cos(α − δti) sin β (the OCR lost the sin β).
  const double beta_force_scale = 1.0 / (m * v);
  const double beta_dot = solve_linear(
      g.along_yw / v + (p * a.s - r * a.c) +
          (qs * (c0.y_force * b.c - c0.x_force * b.s) - thrust.along_xs * b.s) * beta_force_scale,
      1.0 - qs * slopes.y_force_per_beta_dot_s * b.c * beta_force_scale, "beta-dot (A4)");

  FlowRates flow{alpha_dot, beta_dot, 0.0, with_unsteady_terms(c0, slopes, alpha_dot, beta_dot)};
  const AeroForceMomentCoefficients& c = flow.coefficients;
  flow.tas_dot_mps2 =
      g.along_xw + (qs * (c.x_force * b.c + c.y_force * b.s) + thrust.along_xs * b.c) / m;  // A5
  return flow;
}

// Euler angle rates and an Earth position rate, of either attitude set.
struct AngleKinematics {
  double bank_rate;
  double climb_rate;  // θ̇ or θ̇w
  double heading_rate;
  NedVelocity air;
};

// A16–A21: body Euler angles and the Earth position they imply.
AngleKinematics body_kinematics(const AirframeState& x, const StateTrig& t) {
  const double q_sin_phi_r_cos_phi = x.q_radps * t.phi.s + x.r_radps * t.phi.c;
  return {x.p_radps + q_sin_phi_r_cos_phi * (t.theta.s / t.theta.c),  // A16
          x.q_radps * t.phi.c - x.r_radps * t.phi.s,                  // A17
          q_sin_phi_r_cos_phi / t.theta.c,                            // A18
          air_velocity_from_body(x.tas_mps, t)};                      // A19–A21
}

// A22–A24: ω_w = C_ws C_sb (ω_b − α̇ y_b) + β̇ z_w.
AirPathRates air_path_rates(const AirframeState& x, const StateTrig& t, double alpha_dot_radps,
                            double beta_dot_radps) {
  const SinCos& a = t.alpha;
  const SinCos& b = t.beta;
  const double p = x.p_radps, r = x.r_radps;
  const double q_minus_alpha_dot = x.q_radps - alpha_dot_radps;
  return {p * a.c * b.c + q_minus_alpha_dot * b.s + r * a.s * b.c,
          q_minus_alpha_dot * b.c - p * a.c * b.s - r * a.s * b.s,
          beta_dot_radps - p * a.s + r * a.c};
}

// A25–A30: air-path angles and the Earth position along the air velocity.
AngleKinematics air_path_kinematics(const AirframeState& x, const StateTrig& t,
                                    const AirPathRates& w) {
  const double qw_sin_rw_cos = w.qw_radps * t.phiw.s + w.rw_radps * t.phiw.c;
  return {w.pw_radps + qw_sin_rw_cos * (t.gammaw.s / t.gammaw.c),  // A25
          w.qw_radps * t.phiw.c - w.rw_radps * t.phiw.s,           // A26
          qw_sin_rw_cos / t.gammaw.c,                              // A27
          air_velocity_from_air_path(x.tas_mps, t)};               // A28–A30
}

// A31–A35 and C39.
struct ReportOutputs {
  AirPathAccelerations air_path_accelerations;
  double normal_accel_g;
  double climb_angle_approx_rad;
  double climb_angle_rad;
  double lateral_accel_g;
  AeroForces aero_forces;
};

// Read from the rates already computed.
ReportOutputs report_outputs(const AirframeState& x, const AirframeForcesInput& in,
                             const AirframeGeometry& geometry, const StateTrig& t,
                             const ThrustComponents& thrust, const FlowRates& flow,
                             const BodyAngularAcceleration& omega_dot, double ze_rate_mps,
                             const MovingAir* air) {
  const double m = x.mass_kg;
  const double qs = in.dynamic_pressure_Pa * geometry.wing_area_m2;
  const AeroForceMomentCoefficients& c = flow.coefficients;
  const SinCos& a = t.alpha;
  const SinCos& b = t.beta;

  // A31–A33; A33's thrust sign follows A3 (the OCR prints "+ T sin").
  const double path_scale = 1.0 / (m * b.c);
  // C39 with "x6 cos x1" for the OCR's "+ x6": V times the stability-axis
  // lateral acceleration, the offset accelerometer's ω̇ × r term, less gravity.
  // In moving air V(β̇ − p sα + r cα) also holds the wind's specific force on
  // y_w, which an accelerometer does not feel: it is taken out.
  const double stability_lateral_rate = flow.beta_dot_radps - x.p_radps * a.s + x.r_radps * a.c;
  const double wind_lateral_g = air != nullptr ? air->specific_force.along_yw / kGravity_mps2 : 0.0;
  ReportOutputs out{
      {-(qs * c.x_force + thrust.along_xs) * path_scale, -qs * c.y_force * path_scale,
       -(qs * c.z_force + thrust.along_zs) * path_scale},
      // A34: body z-force (the OCR's second "Cz" is Cx) over m g cos β, as printed.
      -(qs * (c.z_force * a.c + c.x_force * a.s) + thrust.along_zb) / (m * kGravity_mps2 * b.c),
      x.theta_rad - x.alpha_rad * t.phi.c - x.beta_rad * t.phi.s,  // A35
      std::asin(std::clamp(-ze_rate_mps / x.tas_mps, -1.0, 1.0)),
      (x.tas_mps * stability_lateral_rate - geometry.accelerometer_z_m * omega_dot.p_dot +
       geometry.accelerometer_x_m * omega_dot.r_dot) /
              kGravity_mps2 -
          t.theta.c * t.phi.s,
      {qs * c.lift, qs * c.drag.total, qs * c.y_force}};
  if (air != nullptr) {
    out.lateral_accel_g -= wind_lateral_g;
  }
  return out;
}

// Assembled in one initialisation from the parts (no zero-filling of the
// whole result first, which would cost as much as a look-up).
// `air` is null in still air.
AirframeDerivatives derivatives_in(const AirframeState& state, const AirframeForcesInput& input,
                                   const AirframeGeometry& geometry, const StateTrig& t,
                                   const MovingAir* air, AirframeEvaluation what) {
  require_valid_inertia(input.mass_properties);
  const ThrustComponents thrust = thrust_components(input.propulsion.thrust_N, t, geometry);

  const FlowRates flow = flow_rates(state, input, geometry, t, thrust, air);
  const double qs = input.dynamic_pressure_Pa * geometry.wing_area_m2;
  const BodyAngularAcceleration omega_dot =
      angular_acceleration(state, input.mass_properties, flow.coefficients, qs, geometry);
  const AngleKinematics body = body_kinematics(state, t);
  const AirPathRates w = air_path_rates(state, t, flow.alpha_dot_radps, flow.beta_dot_radps);
  const AngleKinematics path = air_path_kinematics(state, t, w);
  const ReportOutputs report = what == AirframeEvaluation::kFull
                                   ? report_outputs(state, input, geometry, t, thrust, flow,
                                                    omega_dot, body.air.down_mps, air)
                                   : ReportOutputs{};

  return {.rates = {.alpha_rad = flow.alpha_dot_radps,
                    .beta_rad = flow.beta_dot_radps,
                    .tas_mps = flow.tas_dot_mps2,
                    .p_radps = omega_dot.p_dot,
                    .q_radps = omega_dot.q_dot,
                    .r_radps = omega_dot.r_dot,
                    .phi_rad = body.bank_rate,
                    .theta_rad = body.climb_rate,
                    .psi_rad = body.heading_rate,
                    .xe_m = body.air.north_mps,  // A19 (+ the air mass's, in moving air)
                    .ye_m = body.air.east_mps,   // A20
                    .ze_m = body.air.down_mps,   // A21
                    .phiw_rad = path.bank_rate,
                    .gammaw_rad = path.climb_rate,
                    .psiw_rad = path.heading_rate,
                    .xew_m = path.air.north_mps,       // A28 (+ the air mass's, in moving air)
                    .yew_m = path.air.east_mps,        // A29
                    .altitude_m = -path.air.down_mps,  // A30, m/s (the report integrates ft/s)
                    .mass_kg = -lbph_to_kgps(input.propulsion.fuel_flow_lbph)},  // A36
          .alpha_dot_radps = flow.alpha_dot_radps,
          .beta_dot_radps = flow.beta_dot_radps,
          .tas_dot_mps2 = flow.tas_dot_mps2,
          .p_dot_radps2 = omega_dot.p_dot,
          .q_dot_radps2 = omega_dot.q_dot,
          .r_dot_radps2 = omega_dot.r_dot,
          .air_path_rates = w,
          .air_path_accelerations = report.air_path_accelerations,
          .normal_accel_g = report.normal_accel_g,
          .climb_angle_approx_rad = report.climb_angle_approx_rad,
          .climb_angle_rad = report.climb_angle_rad,
          .lateral_accel_g = report.lateral_accel_g,
          .aero_forces = report.aero_forces,
          .coefficients = flow.coefficients,
          .air_mass_velocity_ned_mps = {},
          .wind_specific_force_body_mps2 = {},
          .trig = t};
}

// The position rates are the inertial velocity: air velocity plus the air
// mass's (A19–A21, A28–A30 generalised).
void add_air_mass_velocity(AirframeDerivatives& d, const MovingAir& air) {
  const NedVelocity& w = air.velocity;
  d.rates.xe_m += w.north_mps;
  d.rates.ye_m += w.east_mps;
  d.rates.ze_m += w.down_mps;
  d.rates.xew_m += w.north_mps;
  d.rates.yew_m += w.east_mps;
  d.rates.altitude_m -= w.down_mps;
  d.air_mass_velocity_ned_mps = {w.north_mps, w.east_mps, w.down_mps};
  d.wind_specific_force_body_mps2 = air.specific_force_body;
}

}  // namespace

AirframeDerivatives airframe_derivatives(const AirframeState& state,
                                         const AirframeForcesInput& input,
                                         const AirframeGeometry& geometry,
                                         AirframeEvaluation what) {
  const StateTrig t = state_trig(state);
  require_nonsingular(state, t);
  return derivatives_in(state, input, geometry, t, nullptr, what);
}

AirframeDerivatives airframe_derivatives(const AirframeState& state,
                                         const AirframeForcesInput& input,
                                         const AirframeGeometry& geometry,
                                         const AirMassMotion& motion, AirframeEvaluation what) {
  if (is_still(motion)) {
    return airframe_derivatives(state, input, geometry, what);
  }
  const StateTrig t = state_trig(state);
  require_nonsingular(state, t);
  const MovingAir air = moving_air(state, t, motion);
  AirframeDerivatives d = derivatives_in(state, input, geometry, t, &air, what);
  add_air_mass_velocity(d, air);
  return d;
}

AirframeState add_scaled(const AirframeState& state, double h, const AirframeState& rate) {
  AirframeState y;
  y.alpha_rad = state.alpha_rad + h * rate.alpha_rad;
  y.beta_rad = state.beta_rad + h * rate.beta_rad;
  y.tas_mps = state.tas_mps + h * rate.tas_mps;
  y.p_radps = state.p_radps + h * rate.p_radps;
  y.q_radps = state.q_radps + h * rate.q_radps;
  y.r_radps = state.r_radps + h * rate.r_radps;
  y.phi_rad = state.phi_rad + h * rate.phi_rad;
  y.theta_rad = state.theta_rad + h * rate.theta_rad;
  y.psi_rad = state.psi_rad + h * rate.psi_rad;
  y.xe_m = state.xe_m + h * rate.xe_m;
  y.ye_m = state.ye_m + h * rate.ye_m;
  y.ze_m = state.ze_m + h * rate.ze_m;
  y.phiw_rad = state.phiw_rad + h * rate.phiw_rad;
  y.gammaw_rad = state.gammaw_rad + h * rate.gammaw_rad;
  y.psiw_rad = state.psiw_rad + h * rate.psiw_rad;
  y.xew_m = state.xew_m + h * rate.xew_m;
  y.yew_m = state.yew_m + h * rate.yew_m;
  y.altitude_m = state.altitude_m + h * rate.altitude_m;
  y.mass_kg = state.mass_kg + h * rate.mass_kg;
  return y;
}

}  // namespace f111
