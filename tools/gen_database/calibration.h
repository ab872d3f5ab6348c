#pragma once

// Calibration of the few free model constants to the numbers the report
// prints (docs/database.md, "Calibration"): the Appendix E trim (wind-tunnel
// database) and the Table 13 trim with eq. 21's zero-lift angle (flight-test
// database). Each constant is solved for here, at generation time, from its
// target, so that the targets, not the constants, are the documented input.

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "aero_model.h"
#include "f111/common/units.h"
#include "mass_model.h"
#include "propulsion_model.h"

namespace f111::gen {

// Appendix E: the wind-tunnel trim printout.
struct AppendixETrim {
  static constexpr double kMass_kg = 30000.0;
  static constexpr double kSweep_deg = 26.0;
  static constexpr double kMach = 0.7;
  static constexpr double kAltitude_ft = 400.0;
  static constexpr double kAlpha_deg = 2.35325;
  static constexpr double kElevator_deg = 0.60120;
  static constexpr double kThrust_N = 40120.492;
  static constexpr double kThrottle = 3.08215;
};

// Table 13 (flight-test database) with eq. 21's zero-lift angle; Table 13's
// α_ref = 9.9° giving 2.7 g is the same straight trimmed lift line.
struct Table13Trim {
  static constexpr double kMass_kg = 25000.0;
  static constexpr double kSweep_deg = 26.0;
  static constexpr double kMach = 0.6;
  static constexpr double kAltitude_ft = 10000.0;
  static constexpr double kAlpha_deg = 3.3;
  static constexpr double kZeroLiftAlpha_deg = -0.6;
};

// Assumed, not printed in the report.
struct CalibrationAssumptions {
  static constexpr double kStaticMargin = 0.10;  // × c̄, wind tunnel at the Appendix E point
  static constexpr double kFlightDragIncrement = 0.0008;  // excrescence drag found in flight
  static constexpr double kFlightFlexScale = 0.8;  // flight-identified flexibility 25 % stronger
  static constexpr double kFlightPitchDamping = 1.10;
  static constexpr double kFlightYawDamping = 1.10;
};

// D13–D16 with the polar parameters of the model.
inline double lift_dependent_drag(const AeroModel::Polar& p, double lift_elevator_zero) {
  if (lift_elevator_zero <= p.break_lift) {
    const double ka = p.lower_bound / (p.break_lift - p.minimum_lift);
    const double root = (lift_elevator_zero - p.minimum_lift) * ka;
    return root * root;
  }
  const double kb = (p.upper_bound - p.lower_bound) / (0.9 - p.break_lift);
  const double root = p.lower_bound + (lift_elevator_zero - p.break_lift) * kb;
  return root * root;
}

struct ModelCoefficients {
  double lift = 0.0;
  double drag = 0.0;
  double pitch = 0.0;  // about the datum
};

// Lift, drag (D6 without weapons) and pitching moment about the datum.
inline ModelCoefficients model_coefficients(const AeroModel& model, const FlowPoint& point,
                                            double alpha_deg, double elevator_deg) {
  const FlowState f = model.flow(point);
  const FlowState rigid = model.flow(point, 0.0);
  const double lift = model.lift(f, alpha_deg, elevator_deg);
  const double lift_zero = model.lift(f, alpha_deg, 0.0);
  const double drag = model.minimum_drag(rigid) +
                      lift_dependent_drag(model.polar(rigid), lift_zero) +
                      (lift - lift_zero) * model.trim_ratio(f, alpha_deg, elevator_deg);
  return {lift, drag, model.pitching_moment(f, alpha_deg, elevator_deg)};
}

// Pitching moment about the cg of a mass (the transfer the accessor applies).
inline double pitch_about_cg(const ModelCoefficients& c, double alpha_deg, double mass_kg,
                             double sweep_deg) {
  const Datum d = datum();
  const ComponentTotals at = aircraft_totals(mass_kg, sweep_deg);
  const double dx = at.station_m - d.station_m;
  const double dz = at.waterline_m - d.waterline_m;
  const double a = deg_to_rad(alpha_deg);
  return c.pitch + dx / kChord_m * (c.lift * std::cos(a) + c.drag * std::sin(a)) +
         dz / kChord_m * (c.drag * std::cos(a) - c.lift * std::sin(a));
}

inline double secant_solve(const std::function<double(double)>& residual, double x0, double x1,
                           const char* what) {
  double f0 = residual(x0);
  double f1 = residual(x1);
  for (int i = 0; i < 60 && f1 != 0.0 && f1 != f0; ++i) {
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1;
    f0 = f1;
    x1 = x2;
    f1 = residual(x1);
    if (std::abs(x1 - x0) <= 1e-13 * std::max(1.0, std::abs(x1))) {
      break;
    }
  }
  if (!std::isfinite(x1) || std::abs(f1) > 1e-6 * std::max(1.0, std::abs(residual(x0)))) {
    throw std::runtime_error(std::string("calibration did not converge: ") + what);
  }
  return x1;
}

// Elevator that balances the pitching moment about the cg (bisection: Cm
// falls monotonically with δe over the stabilator range).
inline double trim_elevator(const AeroModel& model, const FlowPoint& point, double alpha_deg,
                            double mass_kg) {
  double low = -25.0;
  double high = 15.0;
  const auto moment = [&](double e) {
    return pitch_about_cg(model_coefficients(model, point, alpha_deg, e), alpha_deg, mass_kg,
                          point.sweep_deg);
  };
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (low + high);
    (moment(mid) > 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

inline double trimmed_lift(const AeroModel& model, const FlowPoint& point, double alpha_deg,
                           double mass_kg) {
  const double e = trim_elevator(model, point, alpha_deg, mass_kg);
  return model.lift(model.flow(point), alpha_deg, e);
}

// Level-flight lift coefficient from A3 and A5 with T = D / cos α.
inline double level_flight_lift(double mass_kg, double dynamic_pressure_Pa, double drag,
                                double alpha_deg) {
  return mass_kg * kGravity_mps2 / (dynamic_pressure_Pa * kArea_m2) -
         drag * std::tan(deg_to_rad(alpha_deg));
}

struct AppendixETargets {
  double dynamic_pressure_Pa = 0.0;
  double lift = 0.0;
  double drag = 0.0;
};

inline AppendixETargets appendix_e_targets() {
  using E = AppendixETrim;
  const double q = AeroModel::dynamic_pressure({E::kSweep_deg, E::kAltitude_ft, E::kMach});
  const double a = deg_to_rad(E::kAlpha_deg);
  return {q, (E::kMass_kg * kGravity_mps2 - E::kThrust_N * std::sin(a)) / (q * kArea_m2),
          E::kThrust_N * std::cos(a) / (q * kArea_m2)};
}

struct Calibration {
  VariantParameters windtunnel;
  VariantParameters flighttest;
  double dry_throttle_exponent = 1.0;
  // Reached values, for the printout and the file metadata.
  double windtunnel_static_margin = 0.0;
  double flighttest_static_margin = 0.0;
  double flighttest_trim_alpha_deg = 0.0;
  double flighttest_zero_lift_alpha_deg = 0.0;
};

inline double static_margin(const AeroModel& model, const FlowPoint& point, double alpha_deg,
                            double elevator_deg) {
  const FlowState f = model.flow(point);
  const double step = 0.05;
  const double dcm = model.pitching_moment(f, alpha_deg + step, elevator_deg) -
                     model.pitching_moment(f, alpha_deg - step, elevator_deg);
  const double dcl =
      model.lift(f, alpha_deg + step, elevator_deg) - model.lift(f, alpha_deg - step, elevator_deg);
  return -dcm / dcl;
}

inline VariantParameters flighttest_from(const VariantParameters& wt, double zero_lift_alpha_deg) {
  using A = CalibrationAssumptions;
  VariantParameters ft = wt;
  ft.name = "flighttest";
  ft.zero_lift_alpha_deg = zero_lift_alpha_deg;
  // Thin-aerofoil camber relation: Δα0 = −2Δm and ΔCm_ac = −(π/2)Δm, so
  // ΔCm_ac = (π/4) Δα0.
  ft.zero_lift_moment =
      wt.zero_lift_moment + kPi / 4.0 * deg_to_rad(zero_lift_alpha_deg - wt.zero_lift_alpha_deg);
  ft.minimum_drag_base = wt.minimum_drag_base + A::kFlightDragIncrement;
  ft.wing_flex_Pa = wt.wing_flex_Pa * A::kFlightFlexScale;
  ft.tail_flex_Pa = wt.tail_flex_Pa * A::kFlightFlexScale;
  ft.fin_flex_Pa = wt.fin_flex_Pa * A::kFlightFlexScale;
  ft.pitch_damping_factor = A::kFlightPitchDamping;
  ft.yaw_damping_factor = A::kFlightYawDamping;
  return ft;
}

inline Calibration calibrate() {
  using E = AppendixETrim;
  using T13 = Table13Trim;
  const Arms arms = arms_from_datum(datum());
  const FlowPoint e_point{E::kSweep_deg, E::kAltitude_ft, E::kMach};
  const FlowPoint t13_point{T13::kSweep_deg, T13::kAltitude_ft, T13::kMach};
  const AppendixETargets targets = appendix_e_targets();

  VariantParameters wt;
  wt.name = "windtunnel";
  double ft_zero_lift = T13::kZeroLiftAlpha_deg;
  for (int pass = 0; pass < 12; ++pass) {
    wt.zero_lift_alpha_deg = secant_solve(
        [&](double a0) {
          VariantParameters p = wt;
          p.zero_lift_alpha_deg = a0;
          const AeroModel m(p, arms);
          return m.lift(m.flow(e_point), E::kAlpha_deg, E::kElevator_deg) - targets.lift;
        },
        wt.zero_lift_alpha_deg, wt.zero_lift_alpha_deg + 0.1, "wind-tunnel zero-lift angle");
    wt.wing_body_centre_m = secant_solve(
        [&](double x) {
          VariantParameters p = wt;
          p.wing_body_centre_m = x;
          return static_margin(AeroModel(p, arms), e_point, E::kAlpha_deg, E::kElevator_deg) -
                 CalibrationAssumptions::kStaticMargin;
        },
        wt.wing_body_centre_m, wt.wing_body_centre_m + 0.05, "wing-body aerodynamic centre");
    {
      // Cm is linear in Cm_ac (its coefficient is the wing flexibility factor).
      const AeroModel m(wt, arms);
      const FlowState f = m.flow(e_point);
      const double cm =
          pitch_about_cg(model_coefficients(m, e_point, E::kAlpha_deg, E::kElevator_deg),
                         E::kAlpha_deg, E::kMass_kg, E::kSweep_deg);
      wt.zero_lift_moment -= cm / f.wing_flex;
    }
    {
      // Cdmin is linear in CD0 with unit coefficient at Λ 26° and M 0.7 (no wave drag).
      const AeroModel m(wt, arms);
      const ModelCoefficients c = model_coefficients(m, e_point, E::kAlpha_deg, E::kElevator_deg);
      wt.minimum_drag_base += targets.drag - c.drag;
    }
    // Flight test: the wing–body lift factor and zero-lift angle that put the
    // trimmed lift line through (α_zl, 0) and (α_trim, CL_1g) of Table 13.
    const auto residuals = [&](double factor, double zero_lift, double& r_trim, double& r_zero) {
      VariantParameters p = wt;
      p.wing_body_factor = factor;
      const AeroModel m(flighttest_from(p, zero_lift), arms);
      const double q = AeroModel::dynamic_pressure(t13_point);
      const double e = trim_elevator(m, t13_point, T13::kAlpha_deg, T13::kMass_kg);
      const ModelCoefficients c = model_coefficients(m, t13_point, T13::kAlpha_deg, e);
      r_trim = c.lift - level_flight_lift(T13::kMass_kg, q, c.drag, T13::kAlpha_deg);
      r_zero = trimmed_lift(m, t13_point, T13::kZeroLiftAlpha_deg, T13::kMass_kg);
    };
    double factor = wt.wing_body_factor;
    for (int i = 0; i < 20; ++i) {
      double r1 = 0.0;
      double r2 = 0.0;
      residuals(factor, ft_zero_lift, r1, r2);
      if (std::abs(r1) + std::abs(r2) < 1e-12) {
        break;
      }
      const double hf = 1e-4;
      const double ha = 1e-3;
      double r1f = 0.0, r2f = 0.0, r1a = 0.0, r2a = 0.0;
      residuals(factor + hf, ft_zero_lift, r1f, r2f);
      residuals(factor, ft_zero_lift + ha, r1a, r2a);
      const double j11 = (r1f - r1) / hf;
      const double j21 = (r2f - r2) / hf;
      const double j12 = (r1a - r1) / ha;
      const double j22 = (r2a - r2) / ha;
      const double det = j11 * j22 - j12 * j21;
      factor -= (r1 * j22 - r2 * j12) / det;
      ft_zero_lift -= (j11 * r2 - j21 * r1) / det;
    }
    wt.wing_body_factor = factor;
  }

  Calibration cal;
  cal.windtunnel = wt;
  cal.flighttest = flighttest_from(wt, ft_zero_lift);
  cal.windtunnel_static_margin =
      static_margin(AeroModel(cal.windtunnel, arms), e_point, E::kAlpha_deg, E::kElevator_deg);
  cal.flighttest_static_margin =
      static_margin(AeroModel(cal.flighttest, arms), e_point, E::kAlpha_deg, E::kElevator_deg);
  cal.flighttest_trim_alpha_deg = T13::kAlpha_deg;
  cal.flighttest_zero_lift_alpha_deg = ft_zero_lift;

  cal.dry_throttle_exponent = secant_solve(
      [&](double k) {
        return lbf_to_N(engine_point(E::kAltitude_ft, E::kMach, E::kThrottle, k).thrust_lbf) -
               E::kThrust_N;
      },
      0.9, 1.0, "dry throttle exponent");
  return cal;
}

}  // namespace f111::gen
