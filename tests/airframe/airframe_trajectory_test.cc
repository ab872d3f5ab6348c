// Kinematic consistency over 60 s of open-loop manoeuvring: the airframe
// alone, integrated with RK4 at 60 Hz, driven by a synthetic linear
// aerodynamic model (written here, not F-111 data) and prescribed surface
// inputs. Two independent kinematic chains must agree: Earth position from
// body axes (A16–A21) against air-path position (A22–A30), and air-path
// angles against those rebuilt from the body angles and α, β.

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "f111/airframe/airframe_dynamics.h"
#include "f111/common/units.h"
#include "f111/sim/rk4.h"

namespace f111 {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kAirDensity_kgpm3 = 1.1;  // constant: the test's own atmosphere
constexpr double kThrust_N = 42000.0;
constexpr double kFuelFlow_lbph = 20000.0;
constexpr double kStep_s = 1.0 / 60.0;
constexpr int kSteps = 3600;  // 60 s

// Linear stability derivatives (per rad): short period ω ≈ 2 rad/s, ζ ≈ 0.3;
// Dutch roll ω ≈ 2.4 rad/s, ζ ≈ 0.15; roll subsidence τ ≈ 0.25 s at the
// 200 m/s start.
struct LinearAero {
  double lift_0 = 0.02, lift_alpha = 4.0, lift_elevator = 0.5;
  double pitch_alpha = -0.6, pitch_elevator = -1.2, alpha_zero_moment = 0.065;
  AeroCoefficients constant_part;

  LinearAero() {
    AeroCoefficients& a = constant_part;
    a.lift_alphadot_per_rad = 1.5;
    a.lift_q_per_rad = 4.0;
    a.pitch_alphadot_per_rad = -2.0;
    a.pitch_q_per_rad = -6.0;
    a.drag_min = 0.02;
    a.lift_min_drag = 0.05;
    a.lift_break = 0.5;
    a.drag_lower_bound = 0.3;
    a.drag_upper_bound = 0.6;
    a.trim_ratio = 0.05;
    a.side_beta_per_rad = -0.8;
    a.side_betadot_per_rad = -0.1;
    a.side_r_per_rad = 0.4;
    a.side_rudder_per_rad = 0.15;
    a.roll_beta_per_rad = -0.08;
    a.roll_p_per_rad = -0.4;
    a.roll_r_per_rad = 0.1;
    a.roll_aileron_per_rad = -0.06;
    a.roll_rudder_per_rad = 0.01;
    a.yaw_beta_per_rad = 0.12;
    a.yaw_p_per_rad = -0.02;
    a.yaw_r_per_rad = -0.25;
    a.yaw_aileron_per_rad = 0.005;
    a.yaw_rudder_per_rad = -0.07;
  }

  AeroCoefficients at(double alpha_rad, double elevator_rad) const {
    AeroCoefficients a = constant_part;
    a.lift_elevator_zero = lift_0 + lift_alpha * alpha_rad;
    a.lift = a.lift_elevator_zero + lift_elevator * elevator_rad;
    a.pitch = pitch_alpha * (alpha_rad - alpha_zero_moment) + pitch_elevator * elevator_rad;
    return a;
  }
};

// Rolls left and right, pulls (negative δe is trailing edge up, nose up),
// a rudder doublet, a rolling pull: square pulses, as a pilot would not.
SurfaceDeflections surfaces_at(double t) {
  auto pulse = [t](double start, double end, double value) {
    return (t >= start && t < end) ? value : 0.0;
  };
  SurfaceDeflections s;
  s.aileron_rad = pulse(2.0, 4.5, 0.15) + pulse(14.0, 16.5, -0.15) + pulse(20.0, 22.5, -0.15) +
                  pulse(31.0, 33.5, 0.15) + pulse(44.0, 47.0, 0.1) + pulse(50.0, 53.0, -0.1);
  s.elevator_rad = pulse(5.0, 13.0, -0.035) + pulse(24.0, 30.0, -0.03) + pulse(44.0, 49.0, -0.02);
  s.rudder_rad = pulse(38.0, 39.0, 0.05) + pulse(39.0, 40.0, -0.05);
  return s;
}

MassProperties inertia() {
  MassProperties mp;
  mp.ixx_kgm2 = 1.2e5;
  mp.iyy_kgm2 = 4.0e5;
  mp.izz_kgm2 = 5.0e5;
  mp.ixz_kgm2 = 3.0e3;
  return mp;
}

AirframeDerivatives evaluate(const AirframeState& x, const SurfaceDeflections& s,
                             const LinearAero& model, const AirframeGeometry& geo) {
  AirframeForcesInput in;
  in.aero = model.at(x.alpha_rad, s.elevator_rad);
  in.surfaces = s;
  in.propulsion = {kThrust_N, kFuelFlow_lbph};
  in.mass_properties = inertia();
  in.dynamic_pressure_Pa = 0.5 * kAirDensity_kgpm3 * x.tas_mps * x.tas_mps;
  return airframe_derivatives(x, in, geo);
}

// The shared RK4 (f111/sim/rk4.h), surfaces held over the step.
AirframeState step(const AirframeState& x, const SurfaceDeflections& s, const LinearAero& model,
                   const AirframeGeometry& geo, double h) {
  return rk4_step(
      x, h, [&](const AirframeState& y) { return evaluate(y, s, model, geo).rates; },
      [](const AirframeState& y, double scale, const AirframeState& dy) {
        return add_scaled(y, scale, dy);
      });
}

Matrix3d rot(double a, const Vector3d& axis) {
  return Eigen::AngleAxisd(a, axis).toRotationMatrix();
}

// Air-path angles from the body angles and α, β: C_nw = C_nb C_bw.
Vector3d air_path_angles_from_body(const AirframeState& x) {
  const Matrix3d c = rot(x.psi_rad, Vector3d::UnitZ()) * rot(x.theta_rad, Vector3d::UnitY()) *
                     rot(x.phi_rad, Vector3d::UnitX()) * rot(-x.alpha_rad, Vector3d::UnitY()) *
                     rot(x.beta_rad, Vector3d::UnitZ());
  return {std::atan2(c(2, 1), c(2, 2)), std::asin(-c(2, 0)), std::atan2(c(1, 0), c(0, 0))};
}

double wrapped(double angle_rad) { return std::remainder(angle_rad, 2.0 * M_PI); }

TEST_CASE("60 s of rolls and pulls: body and air-path kinematics agree", "[airframe][rk4]") {
  const LinearAero model;
  const AirframeGeometry geo;
  AirframeState x;
  x.tas_mps = 200.0;
  x.alpha_rad = 0.065;
  x.theta_rad = 0.065;
  x.gammaw_rad = 0.0;
  x.altitude_m = 3000.0;
  x.ze_m = -3000.0;
  x.mass_kg = 30000.0;
  const double initial_mass_kg = x.mass_kg;

  double max_position_m = 0.0, max_altitude_m = 0.0, max_angle_rad = 0.0, max_gamma_rad = 0.0;
  double max_bank_rad = 0.0, max_beta_rad = 0.0, max_an_g = 0.0, min_an_g = 1.0;
  double heading_change_rad = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kStep_s;
    x = step(x, surfaces_at(t), model, geo, kStep_s);
    const AirframeDerivatives d = evaluate(x, surfaces_at(t + kStep_s), model, geo);

    max_position_m =
        std::max({max_position_m, std::abs(x.xe_m - x.xew_m), std::abs(x.ye_m - x.yew_m)});
    max_altitude_m = std::max(max_altitude_m, std::abs(x.altitude_m + x.ze_m));
    const Vector3d w = air_path_angles_from_body(x);
    max_angle_rad =
        std::max({max_angle_rad, std::abs(wrapped(x.phiw_rad - w.x())),
                  std::abs(x.gammaw_rad - w.y()), std::abs(wrapped(x.psiw_rad - w.z()))});
    max_gamma_rad = std::max(max_gamma_rad, std::abs(d.climb_angle_rad - x.gammaw_rad));
    max_bank_rad = std::max(max_bank_rad, std::abs(x.phi_rad));
    max_beta_rad = std::max(max_beta_rad, std::abs(x.beta_rad));
    max_an_g = std::max(max_an_g, d.normal_accel_g);
    min_an_g = std::min(min_an_g, d.normal_accel_g);
    heading_change_rad = std::max(heading_change_rad, std::abs(x.psi_rad));
  }
  std::printf(
      "airframe RK4 60 s: |Xe-Xew|,|Ye-Yew| max %.3g m, |h+Ze| max %.3g m, air-path angles "
      "max %.3g rad, exact gamma vs x53 max %.3g rad; flown: bank %.1f deg, beta %.2f deg, "
      "a_n %.2f..%.2f g, heading %.1f deg, V %.1f m/s, h %.0f m\n",
      max_position_m, max_altitude_m, max_angle_rad, max_gamma_rad, rad_to_deg(max_bank_rad),
      rad_to_deg(max_beta_rad), min_an_g, max_an_g, rad_to_deg(heading_change_rad), x.tas_mps,
      x.altitude_m);

  // The manoeuvre must really exercise the kinematics.
  CHECK(max_bank_rad > deg_to_rad(45.0));
  CHECK(max_an_g > 2.0);
  CHECK(heading_change_rad > deg_to_rad(30.0));
  CHECK(max_beta_rad > deg_to_rad(0.5));
  // Issue 4's tolerance for the two position chains.
  CHECK(max_position_m < 0.5);
  CHECK(max_altitude_m < 0.5);
  // Both angle sets describe one velocity direction; they differ only by
  // RK4 truncation, O(h^4) per unit time: far below 1e-6 rad.
  CHECK(max_angle_rad < 1e-6);
  CHECK(max_gamma_rad < 1e-6);
  // Constant fuel flow: m(60 s) = m0 − 60 ṁf/7934.4, exact for RK4.
  // Rounding of 3600 × 4 additions of ~ulp(30000 kg) stays below 1e-7 kg.
  CHECK(std::abs(x.mass_kg - (initial_mass_kg - 60.0 * kFuelFlow_lbph / 7934.4)) < 1e-7);
}

}  // namespace
}  // namespace f111
