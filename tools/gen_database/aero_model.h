#pragma once

// The aerodynamic model behind the open F-111C database: a DATCOM-style
// component build-up (wing–body, all-moving stabilator, fin, ventral fins,
// fuselage), with Helmbold/Polhamus lift slopes and Prandtl–Glauert
// compressibility, a transonic lift-divergence blend, Korn/Lock drag rise,
// a logistic stall blend to flat-plate normal force, static aeroelastic
// (flexibility) losses against dynamic pressure, and textbook damping
// estimates (Etkin; Roskam Part VI; DATCOM 7.1). Moments are about the
// datum (mass_model.h); body-axis moments, stability-axis forces, as the
// report stores them. docs/database.md lists every formula and number.

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/atmosphere/atmosphere.h"
#include "geometry.h"
#include "mass_model.h"

namespace f111::gen {

// Everything the two variants may set differently (docs/database.md,
// "The two variants").
struct VariantParameters {
  std::string name;
  double wing_body_factor = 0.75;    // K_WB: CLα_WB = K_WB · CLα_Polhamus (calibrated)
  double zero_lift_alpha_deg = 0.0;  // α0 of the wing–body (calibrated)
  double zero_lift_moment = 0.0;     // Cm_ac of the wing–body (calibrated)
  double wing_body_centre_m = 0.0;   // x_ac at Λ 26°, aft of the datum (calibrated)
  double minimum_drag_base = 0.02;   // CD0 at Λ 26°, subsonic (calibrated)
  double wing_flex_Pa = 550.0e3;     // F = 1/(1 + q̄/q_flex)
  double tail_flex_Pa = 300.0e3;
  double fin_flex_Pa = 250.0e3;
  double pitch_damping_factor = 1.0;  // on Cmq, Cmα̇
  double yaw_damping_factor = 1.0;    // on Cnr
};

// Model constants shared by both variants.
struct AeroConstants {
  static constexpr double kStallWidth_deg = 2.0;
  static constexpr double kTailStallWidth_deg = 2.5;
  static constexpr double kFlatPlateNormalForce = 1.3;  // C_N at 90°, wing–body
  static constexpr double kTailFlatPlateNormalForce = 1.2;
  static constexpr double kVortexLiftFactor = 1.5;  // Polhamus K_v, rounded leading edge
  static constexpr double kWingBodyDragForMoments = 0.012;
  static constexpr double kTailProfileDrag = 0.008;
  static constexpr double kSweepCentreShift_m = 0.55;  // wing–body ac travel, Λ 16° → 72.5°
  static constexpr double kTransonicCentreShift = 0.10;  // × c̄, at M ≥ 1.05
  static constexpr double kTipStallCentreShift = -0.12;  // × c̄, fully stalled swept wing
  static constexpr double kTailWakeLoss = 0.20;          // η_t loss behind a stalled wing
  static constexpr double kFinWakeLoss = 0.45;           // η_v loss at α ≥ 25°
  static constexpr double kFinEndPlate = 0.06;           // per unit stabilator c_L
  static constexpr double kRudderSeparation = 0.30;      // secant loss at 30°
  static constexpr double kRudderHeightRatio = 0.9;
  static constexpr double kCmqWingCorrection = 0.8;    // DATCOM K_w
  static constexpr double kWingNormalYawDrag = 0.008;  // C_D0 of the wing for Cnr
  static constexpr double kBodyDepth_m = 2.4;
  static constexpr double kMinimumSlopeFraction = 0.15;  // damping floor past the stall
  static constexpr double kSupersonicStartMach = 1.05;
  static constexpr double kTransonicDip = 0.15;
  static constexpr double kLockOffset = 0.108;  // M_dd − M_cr for ΔCD = 20 (M − M_cr)^4
  static constexpr double kSeparationDragFactor = 0.5;  // K_sep above CL_br
  static constexpr double kBreakFraction = 0.55;        // CL_br = 0.55 CL_max
};

inline double polhamus_slope(double aspect, double tan_half_chord, double beta_sq) {
  const double k = kAerofoilSlopeRatio;
  return 2.0 * kPi * aspect /
         (2.0 +
          std::sqrt(4.0 + aspect * aspect / (k * k) * (beta_sq + tan_half_chord * tan_half_chord)));
}

// Lift-curve slope per rad: Helmbold/Polhamus with Prandtl–Glauert up to the
// lift-divergence Mach number, its supersonic mirror (β² = M² − 1) from
// M 1.05, and a blend with a shock-stall dip between.
inline double lift_slope(double aspect, double tan_half_chord, double mach,
                         double lift_divergence_mach) {
  using C = AeroConstants;
  if (mach <= lift_divergence_mach) {
    return polhamus_slope(aspect, tan_half_chord, 1.0 - mach * mach);
  }
  const double m_sup = C::kSupersonicStartMach;
  const auto supersonic = [&](double m) {
    return polhamus_slope(aspect, tan_half_chord, std::max(m * m - 1.0, m_sup * m_sup - 1.0));
  };
  if (mach >= m_sup) {
    return supersonic(mach);
  }
  const double subsonic =
      polhamus_slope(aspect, tan_half_chord, 1.0 - lift_divergence_mach * lift_divergence_mach);
  const double t = (mach - lift_divergence_mach) / (m_sup - lift_divergence_mach);
  const double blend = smoothstep(0.0, 1.0, t);
  const double dip = 1.0 - C::kTransonicDip * std::sin(kPi * t);
  return ((1.0 - blend) * subsonic + blend * supersonic(m_sup)) * dip;
}

// Korn's drag-divergence Mach number of the swept wing, capped by the body.
inline double drag_divergence_mach(double quarter_chord_sweep_rad, double lift) {
  const double c = std::cos(quarter_chord_sweep_rad);
  const double korn =
      kKornTechnologyFactor / c - kWingThickness / (c * c) - lift / (10.0 * c * c * c);
  return std::min(korn, kBodyDragDivergenceMach);
}

// Oswald efficiency (Raymer), straight-wing form below 30° and swept-wing
// form above 40° of leading-edge sweep, blended between.
inline double oswald_efficiency(double aspect, double le_sweep_deg) {
  const double a = 1.0 - 0.045 * std::pow(aspect, 0.68);
  const double straight = 1.78 * a - 0.64;
  const double swept = 4.61 * a * std::pow(std::cos(deg_to_rad(le_sweep_deg)), 0.15) - 3.1;
  const double t = smoothstep(30.0, 40.0, le_sweep_deg);
  return (1.0 - t) * straight + t * swept;
}

// Where the model is evaluated: sweep, altitude, Mach (and from them q̄).
struct FlowPoint {
  double sweep_deg = 26.0;
  double altitude_ft = 0.0;
  double mach = 0.5;
};

// Positions relative to the datum, m: x aft, height up.
struct Arms {
  double tail_x = 0.0;
  double tail_height = 0.0;
  double fin_x = 0.0;
  double fin_height = 0.0;
  double ventral_x = 0.0;
  double ventral_height = 0.0;
  double wing_height = 0.0;
};

inline Arms arms_from_datum(const Datum& d) {
  return {kTailStation_m - d.station_m,       -(kTailWaterline_m - d.waterline_m),
          kFinStation_m - d.station_m,        -(kFinWaterline_m - d.waterline_m),
          kVentralStation_m - d.station_m,    -(kVentralWaterline_m - d.waterline_m),
          -(kWingWaterline_m - d.waterline_m)};
}

// Quantities fixed by (Λ, h, M).
struct FlowState {
  double sweep_deg = 0.0;
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;
  double span_m = 0.0;
  double span_ratio = 0.0;  // b(Λ)/b_ref
  double aspect = 0.0;
  double quarter_sweep_rad = 0.0;
  double panel_slope = 0.0;       // K_WB CLα of the pivoting panels, per rad, rigid
  double panel_roll_ratio = 0.0;  // roll-mode (antisymmetric) over symmetric lift slope
  double glove_slope = 0.0;       // fixed glove and forebody, per rad (stiff)
  double wing_slope_rigid = 0.0;  // CLα_WB = panel + glove, per rad
  double wing_slope_low_speed = 0.0;
  double wing_flex = 1.0;   // on the panels only
  double wing_slope = 0.0;  // CLα_WB with flexibility
  double tail_slope = 0.0;  // per rad, tail area
  double tail_flex = 1.0;
  double fin_slope = 0.0;
  double fin_flex = 1.0;
  double downwash_gradient = 0.0;
  double stall_alpha_deg = 0.0;
  double drag_critical_mach = 0.0;
  double centre_m = 0.0;  // wing–body aerodynamic centre, aft of the datum
  double induced_factor = 0.0;
};

// Wing–body lift at one angle of attack.
struct WingBodyState {
  double lift = 0.0;
  double drag = 0.0;     // for moment arms only
  double stalled = 0.0;  // logistic stall blend, 0..1
  double slope = 0.0;    // local dCL/dα per rad, floored past the stall
  double downwash_rad = 0.0;
};

// Stabilator state at one local angle (tail-area coefficients).
struct TailSection {
  double lift = 0.0;
  double drag = 0.0;
  double slope = 0.0;  // per rad
};

// Stabilator forces in freestream axes, referred to S.
struct TailForces {
  double lift = 0.0;
  double drag = 0.0;
  double local_lift = 0.0;  // tail-area c_L
  double local_slope = 0.0;
  double local_alpha_deg = 0.0;
};

class AeroModel {
 public:
  AeroModel(VariantParameters parameters, Arms arms) : p_(std::move(parameters)), arms_(arms) {}

  const VariantParameters& parameters() const { return p_; }
  VariantParameters& mutable_parameters() { return p_; }
  const Arms& arms() const { return arms_; }

  FlowState flow(const FlowPoint& point) const { return flow(point, dynamic_pressure(point)); }

  static double dynamic_pressure(const FlowPoint& point) {
    const AtmosphereSample air = standard_atmosphere(point.altitude_ft);
    return dynamic_pressure_Pa(air, point.mach);
  }

  // The rigid model (q̄ = 0) for the parameters Table D1 gives no altitude.
  FlowState flow(const FlowPoint& point, double dynamic_pressure_Pa) const {
    FlowState f;
    f.sweep_deg = point.sweep_deg;
    f.mach = point.mach;
    f.dynamic_pressure_Pa = dynamic_pressure_Pa;
    f.span_m = wing_span_m(point.sweep_deg);
    f.span_ratio = f.span_m / kSpan_m;
    f.aspect = wing_aspect(point.sweep_deg);
    const double tan_quarter = tan_sweep(point.sweep_deg, f.aspect, kWingTaper, 0.25);
    const double tan_half = tan_sweep(point.sweep_deg, f.aspect, kWingTaper, 0.5);
    f.quarter_sweep_rad = std::atan(tan_quarter);
    const double lift_divergence =
        std::min(drag_divergence_mach(f.quarter_sweep_rad, 0.3) + 0.05, 0.95);
    const double symmetric_slope = lift_slope(f.aspect, tan_half, point.mach, lift_divergence);
    f.panel_slope = p_.wing_body_factor * symmetric_slope;
    // A rolling wing's antisymmetric loading sheds twice the induced angle of
    // the symmetric one (its first Fourier term is sin 2θ), so its section
    // lift grows as on a wing of half the aspect ratio: for an elliptic wing
    // this is lifting-line theory's Clp = −(π/4) A/(A + 4) exactly.
    f.panel_roll_ratio =
        lift_slope(0.5 * f.aspect, tan_half, point.mach, lift_divergence) / symmetric_slope;
    f.glove_slope = glove_slope();
    f.wing_slope_rigid = f.panel_slope + f.glove_slope;
    f.wing_slope_low_speed =
        p_.wing_body_factor * lift_slope(f.aspect, tan_half, 0.0, 1.0) + f.glove_slope;
    const double span_26 = wing_span_m(26.0);
    const double wing_flex_q = p_.wing_flex_Pa * (span_26 * span_26) / (f.span_m * f.span_m);
    f.wing_flex = 1.0 / (1.0 + dynamic_pressure_Pa / wing_flex_q);
    f.wing_slope = f.panel_slope * f.wing_flex + f.glove_slope;

    const double tail_half = tan_sweep(kTailLeSweep_deg, kTailAspect, kTailTaper, 0.5);
    f.tail_slope = lift_slope(kTailAspect, tail_half, point.mach, 0.95);
    f.tail_flex = 1.0 / (1.0 + dynamic_pressure_Pa / p_.tail_flex_Pa);
    const double fin_half = tan_sweep(kFinLeSweep_deg, kFinEffectiveAspect, kFinTaper, 0.5);
    f.fin_slope = lift_slope(kFinEffectiveAspect, fin_half, point.mach, 0.95);
    f.fin_flex = 1.0 / (1.0 + dynamic_pressure_Pa / p_.fin_flex_Pa);

    f.centre_m = wing_body_centre(point.sweep_deg, f.quarter_sweep_rad, point.mach);
    f.downwash_gradient = downwash_gradient(f);
    f.stall_alpha_deg = stall_alpha_deg(point.sweep_deg, point.mach);
    f.drag_critical_mach = drag_divergence_mach(f.quarter_sweep_rad, minimum_drag_lift(f)) -
                           AeroConstants::kLockOffset;
    f.induced_factor = induced_factor(f);
    return f;
  }

  // α_st: later with sweep, earlier with Mach (shock-induced separation).
  static double stall_alpha_deg(double sweep_deg, double mach) {
    const double s = (std::sin(deg_to_rad(sweep_deg)) - std::sin(deg_to_rad(kMinSweep_deg))) /
                     (std::sin(deg_to_rad(kMaxSweep_deg)) - std::sin(deg_to_rad(kMinSweep_deg)));
    return (18.0 + 8.0 * s) * (1.0 - 0.25 * smoothstep(0.55, 0.95, mach));
  }

  WingBodyState wing_body(const FlowState& f, double alpha_deg) const {
    WingBodyState w = wing_body_lift(f, alpha_deg);
    const double step = 0.1;
    const double ahead = wing_body_lift(f, alpha_deg + step).lift;
    const double behind = wing_body_lift(f, alpha_deg - step).lift;
    const double slope = (ahead - behind) / deg_to_rad(2.0 * step);
    w.slope = std::max(slope, AeroConstants::kMinimumSlopeFraction * f.wing_slope);
    return w;
  }

  TailSection tail_section(const FlowState& f, double local_alpha_deg) const {
    using C = AeroConstants;
    const auto lift_at = [&](double a_deg) {
      const double a = deg_to_rad(a_deg);
      const double stalled = logistic((std::abs(a_deg) - kTailStall_deg) / C::kTailStallWidth_deg);
      return (1.0 - stalled) * f.tail_slope * f.tail_flex * a +
             stalled * C::kTailFlatPlateNormalForce * std::sin(a) * std::cos(a);
    };
    TailSection t;
    t.lift = lift_at(local_alpha_deg);
    const double a = deg_to_rad(local_alpha_deg);
    const double stalled =
        logistic((std::abs(local_alpha_deg) - kTailStall_deg) / C::kTailStallWidth_deg);
    const double induced = 1.0 / (kPi * kTailOswald * kTailAspect);
    t.drag = C::kTailProfileDrag + induced * t.lift * t.lift +
             stalled * C::kTailFlatPlateNormalForce * std::sin(a) * std::sin(a);
    const double step = 0.05;
    const double slope = (lift_at(local_alpha_deg + step) - lift_at(local_alpha_deg - step)) /
                         deg_to_rad(2.0 * step);
    t.slope = std::max(slope, C::kMinimumSlopeFraction * f.tail_slope * f.tail_flex);
    return t;
  }

  TailForces tail(const FlowState& f, const WingBodyState& w, double alpha_deg,
                  double elevator_deg) const {
    const double local = alpha_deg - rad_to_deg(w.downwash_rad) + elevator_deg;
    const TailSection s = tail_section(f, local);
    const double factor = tail_factor(w);
    const double ce = std::cos(w.downwash_rad);
    const double se = std::sin(w.downwash_rad);
    return {factor * (s.lift * ce - s.drag * se), factor * (s.drag * ce + s.lift * se), s.lift,
            s.slope, local};
  }

  // η_t S_t/S, reduced in the wake of a stalled wing.
  double tail_factor(const WingBodyState& w) const {
    return kTailDynamicPressureRatio * (1.0 - AeroConstants::kTailWakeLoss * w.stalled) *
           kTailArea_m2 / kArea_m2;
  }

  double lift(const FlowState& f, double alpha_deg, double elevator_deg) const {
    const WingBodyState w = wing_body(f, alpha_deg);
    return w.lift + tail(f, w, alpha_deg, elevator_deg).lift;
  }

  // Static pitching moment about the datum (Cm0 of Table D1).
  double pitching_moment(const FlowState& f, double alpha_deg, double elevator_deg) const {
    const WingBodyState w = wing_body(f, alpha_deg);
    const TailForces t = tail(f, w, alpha_deg, elevator_deg);
    const double a = deg_to_rad(alpha_deg);
    const double centre = f.centre_m + AeroConstants::kTipStallCentreShift * kChord_m *
                                           smoothstep(16.0, 45.0, f.sweep_deg) * w.stalled;
    const double wing_normal = w.lift * std::cos(a) + w.drag * std::sin(a);
    const double wing_axial = w.drag * std::cos(a) - w.lift * std::sin(a);
    const double tail_normal = t.lift * std::cos(a) + t.drag * std::sin(a);
    const double tail_axial = t.drag * std::cos(a) - t.lift * std::sin(a);
    // A force (normal N up, axial A aft) at x aft and height z above the
    // datum gives a nose-up moment −N x + A z.
    return p_.zero_lift_moment * f.wing_flex +
           (-wing_normal * centre + wing_axial * arms_.wing_height) / kChord_m +
           (-tail_normal * arms_.tail_x + tail_axial * arms_.tail_height) / kChord_m;
  }

  // D12's trim ratio: the drag change of the stabilator per unit of the lift
  // change that the elevator makes.
  double trim_ratio(const FlowState& f, double alpha_deg, double elevator_deg) const {
    const WingBodyState w = wing_body(f, alpha_deg);
    const TailForces zero = tail(f, w, alpha_deg, 0.0);
    double delta = elevator_deg;
    if (std::abs(delta) < 0.05) {
      delta = 0.05;  // the D12 limit at δe → 0: the local drag-to-lift slope
      const TailForces up = tail(f, w, alpha_deg, delta);
      const TailForces down = tail(f, w, alpha_deg, -delta);
      return std::clamp((up.drag - down.drag) / (up.lift - down.lift), -1.0, 1.0);
    }
    const TailForces at = tail(f, w, alpha_deg, delta);
    const double lift_change = at.lift - zero.lift;
    if (std::abs(lift_change) < 1e-5) {
      return 0.0;
    }
    return std::clamp((at.drag - zero.drag) / lift_change, -1.0, 1.0);
  }

  // Minimum drag: subsonic parasite drag with the wing's sweep form factor
  // (Raymer, cos^0.28 Λ on the 35 % of CD0 the wing carries) plus wave drag.
  double minimum_drag(const FlowState& f) const {
    const double sweep_factor =
        0.65 +
        0.35 * std::pow(std::cos(deg_to_rad(f.sweep_deg)) / std::cos(deg_to_rad(26.0)), 0.28);
    return p_.minimum_drag_base * sweep_factor + wave_drag(f);
  }

  static double wave_drag(const FlowState& f) {
    const double c = std::cos(deg_to_rad(f.sweep_deg));
    const double peak = 0.018 + 0.034 * c * c;
    const double width = std::pow(peak / 20.0, 0.25);  // so that ΔCD ≈ 20 (M − M_cr)^4 at onset
    const double u = std::max(0.0, f.mach - f.drag_critical_mach) / width;
    const double u4 = u * u * u * u;
    return peak * u4 / (1.0 + u4);
  }

  static double minimum_drag_lift(const FlowState& f) {
    const double c = std::cos(f.quarter_sweep_rad);
    return 0.05 + 0.05 * c * c;
  }

  // CL_max (δe = 0, rigid) found on the model's own lift curve.
  double maximum_lift(const FlowState& rigid) const {
    double best = 0.0;
    for (double a = 0.0; a <= 30.0; a += 0.25) {
      best = std::max(best, lift(rigid, a, 0.0));
    }
    return best;
  }

  struct Polar {
    double minimum_lift = 0.0;
    double break_lift = 0.0;
    double lower_bound = 0.0;  // √CdL at CL_br
    double upper_bound = 0.0;  // √CdL at 0.9
  };

  Polar polar(const FlowState& rigid) const {
    using C = AeroConstants;
    Polar p;
    p.minimum_lift = minimum_drag_lift(rigid);
    const double cl_max = maximum_lift(rigid);
    p.break_lift = std::clamp(C::kBreakFraction * cl_max, p.minimum_lift + 0.15, 0.80);
    const double k = rigid.induced_factor;
    const double k_sep = C::kSeparationDragFactor *
                         (1.0 + 2.0 * smoothstep(rigid.drag_critical_mach, 1.0, rigid.mach));
    p.lower_bound = std::sqrt(k) * (p.break_lift - p.minimum_lift);
    const double over = 0.9 - p.break_lift;
    const double span = 0.9 - p.minimum_lift;
    p.upper_bound = std::sqrt(k * span * span + k_sep * over * over);
    return p;
  }

  // Lateral–directional derivatives, per rad, body axes.
  struct Lateral {
    double side_beta = 0.0;
    double roll_beta = 0.0;
    double yaw_beta = 0.0;
    double side_p = 0.0;
    double side_r = 0.0;
    double roll_p = 0.0;
    double roll_r = 0.0;
    double yaw_p = 0.0;
    double yaw_r = 0.0;
  };

  Lateral lateral(const FlowState& f, double alpha_deg, double elevator_deg) const {
    using C = AeroConstants;
    const WingBodyState w = wing_body(f, alpha_deg);
    const TailForces t = tail(f, w, alpha_deg, elevator_deg);
    const double b = kSpan_m;
    const double fin = fin_side_force(f, alpha_deg) * (1.0 + C::kFinEndPlate * t.local_lift);
    const double ventral = -kVentralSlope_perrad * kVentralArea_m2 / kArea_m2 * f.fin_flex;

    // Wing and stabilator in stability axes (strip-theory sweep term with a
    // finite-span factor, DATCOM high-wing term, Etkin rate derivatives).
    const double ratio2 = f.span_ratio * f.span_ratio;
    const double sweep_term =
        dihedral_per_lift(f.aspect, std::tan(f.quarter_sweep_rad), kWingTaper) * f.span_ratio;
    const double high_wing =
        -1.2 * std::sqrt(f.aspect) * (arms_.wing_height / b) * (2.0 * C::kBodyDepth_m / b);
    // The stabilator halves sit outboard of the engines (geometry.h): their
    // sweep dihedral acts at each half's mean y, their strip-theory roll
    // damping and Clr go with its mean y².
    const PanelSpanMoments half = tail_half_moments();
    const double tail_quarter = tan_sweep(kTailLeSweep_deg, kTailAspect, kTailTaper, 0.25);
    const double factor = tail_factor(w);
    const double tail_dihedral = factor * t.local_lift *
                                 sweep_dihedral_per_arm(kTailAspect, tail_quarter) * half.mean_y_m /
                                 b;
    const double tail_inertia = half.mean_y_squared_m2 / (b * b);
    const double taper_term = (1.0 + 3.0 * kWingTaper) / (1.0 + kWingTaper);

    const double lb_s = w.lift * sweep_term + high_wing + tail_dihedral;
    const double nb_s = w.lift * w.lift / (4.0 * kPi * f.aspect);
    const double lp_s = wing_roll_damping(f, w) * taper_term * ratio2 -
                        2.0 * factor * t.local_slope * tail_inertia + glove_roll_damping(f, w);
    const double lr_s = (w.lift / 4.0) * ratio2 + 4.0 * factor * t.local_lift * tail_inertia;
    const double np_s = -(w.lift - section_drag_slope(f, alpha_deg)) / 8.0 * ratio2;
    const double nr_s = -(0.02 * w.lift * w.lift + 0.3 * C::kWingNormalYawDrag) * ratio2;

    const double a = deg_to_rad(alpha_deg);
    const double c = std::cos(a);
    const double s = std::sin(a);
    Lateral out;
    out.side_beta = fin + ventral + kBodySideForce_perrad;
    out.roll_beta = c * lb_s - s * nb_s;
    out.yaw_beta = s * lb_s + c * nb_s + kBodyYawStability_perrad;
    out.roll_p = c * c * lp_s - s * c * (lr_s + np_s) + s * s * nr_s;
    out.roll_r = c * c * lr_s - s * c * (nr_s - lp_s) - s * s * np_s;
    out.yaw_p = c * c * np_s - s * c * (nr_s - lp_s) - s * s * lr_s;
    out.yaw_r = c * c * nr_s + s * c * (lr_s + np_s) + s * s * lp_s + kBodyYawDamping_perrad;

    // Fin and ventral fins in body axes: a surface of side-force slope Y at
    // x aft and height h above the datum.
    add_vertical_surface(out, fin, arms_.fin_x, arms_.fin_height);
    add_vertical_surface(out, ventral, arms_.ventral_x, arms_.ventral_height);
    out.yaw_r *= p_.yaw_damping_factor;
    return out;
  }

  // Cyβ̇ per rad (Table D1: Λ, h, M): the sidewash lag at the fin.
  double side_betadot(const FlowState& f) const {
    return 2.0 * fin_side_force(f, 0.0) * kFinSidewashGradient * arms_.fin_x / kSpan_m;
  }

  // Rudder: side force per rad and the secant loss at large deflection.
  double rudder_side_force(const FlowState& f, double alpha_deg) const {
    return f.fin_slope * kRudderEffectiveness * fin_wake(alpha_deg) * f.fin_flex * kFinArea_m2 /
           kArea_m2;
  }
  static double rudder_secant(double rudder_deg) {
    const double r = rudder_deg / 30.0;
    return 1.0 - AeroConstants::kRudderSeparation * r * r;
  }
  double rudder_roll(const FlowState& f, double alpha_deg) const {
    return rudder_side_force(f, alpha_deg) * AeroConstants::kRudderHeightRatio * arms_.fin_height /
           kSpan_m;
  }
  double rudder_yaw(const FlowState& f, double alpha_deg, double rudder_deg) const {
    return -rudder_side_force(f, alpha_deg) * arms_.fin_x / kSpan_m * rudder_secant(rudder_deg);
  }

  // Differential stabilator: the right half at δe + δa, the left at δe − δa
  // (δe = ½(δ_s + δ_p), Figure 2). Secant derivatives per rad of δa.
  struct Aileron {
    double roll = 0.0;
    double yaw = 0.0;
    double side = 0.0;
  };

  Aileron aileron(const FlowState& f, double alpha_deg, double elevator_deg,
                  double aileron_deg) const {
    using C = AeroConstants;
    const WingBodyState w = wing_body(f, alpha_deg);
    const double base = alpha_deg - rad_to_deg(w.downwash_rad) + elevator_deg;
    const double delta = std::max(std::abs(aileron_deg), 0.01);
    const TailSection right = tail_section(f, base + delta);
    const TailSection left = tail_section(f, base - delta);
    const double half = 0.5 * tail_factor(w);
    const double arm = tail_half_moments().mean_y_m / kSpan_m;
    const double flow = deg_to_rad(alpha_deg) - w.downwash_rad;
    const double lift_difference = right.lift - left.lift;
    const double drag_difference = right.drag - left.drag;
    const double per_rad = 1.0 / deg_to_rad(delta);
    // Past the tail-half stall the secant keeps the floor of the other
    // stall-affected derivatives instead of reversing.
    const double floor = C::kMinimumSlopeFraction * f.tail_slope * f.tail_flex;
    const double lift_secant = std::max(lift_difference * per_rad, 2.0 * floor);
    Aileron out;
    out.roll = -half * arm * lift_secant;
    out.yaw = half * arm * (drag_difference * std::cos(flow) - lift_difference * std::sin(flow)) *
              per_rad;
    out.side = kAntisymmetricSideForceRatio * half * lift_difference * per_rad;
    return out;
  }

  // Spoiler increments for δs ≥ 0 on the left wing (positive δs rolls left,
  // as the gearing's signed u9); zero at Λ ≥ 45° (report §2.1).
  struct Spoiler {
    double side = 0.0;
    double roll = 0.0;
    double yaw = 0.0;
  };

  Spoiler spoiler(const FlowState& f, double alpha_deg, double spoiler_deg) const {
    if (f.sweep_deg >= kSpoilerLockoutSweep_deg || spoiler_deg <= 0.0) {
      return {};
    }
    const WingBodyState w = wing_body(f, alpha_deg);
    const double g = std::pow(std::sin(kPi * std::min(spoiler_deg, kSpoilerMaxDeflection_deg) /
                                       (2.0 * kSpoilerMaxDeflection_deg)),
                              2.0);
    const double cq = std::cos(f.quarter_sweep_rad);
    const double c16 =
        std::cos(std::atan(tan_sweep(kMinSweep_deg, wing_aspect(kMinSweep_deg), kWingTaper, 0.25)));
    const double loading =
        std::clamp(1.0 + (w.lift - kSpoilerFullEffectLift), kSpoilerMinimumEffect, 1.0) *
        (1.0 - 0.5 * w.stalled);
    const double lift_loss =
        kSpoilerMaxLiftLoss * g * (cq * cq) / (c16 * c16) * loading * f.wing_flex;
    const double arm = (kPivotSemiSpan_m +
                        kSpoilerSpanFraction * kPanelLength_m * std::cos(deg_to_rad(f.sweep_deg))) /
                       kSpan_m;
    Spoiler out;
    out.roll = -lift_loss * arm;
    out.yaw = -(kSpoilerDragPerLift * lift_loss - f.induced_factor * w.lift * lift_loss) * arm;
    out.side = kAntisymmetricSideForceRatio * lift_loss;
    return out;
  }

  // Rate derivatives of lift and pitch, per rad (DATCOM 7.1; tail by the
  // tail-volume formulae). CLα̇ is rigid: Table D1 gives it no altitude.
  struct PitchRates {
    double lift_q = 0.0;
    double pitch_q = 0.0;
    double pitch_alphadot = 0.0;
    double lift_alphadot = 0.0;
  };

  PitchRates pitch_rates(const FlowState& f, double alpha_deg) const {
    using C = AeroConstants;
    const WingBodyState w = wing_body(f, alpha_deg);
    const TailForces t = tail(f, w, alpha_deg, 0.0);
    const double tail_volume = tail_factor(w) * t.local_slope;
    const double arm = arms_.tail_x / kChord_m;
    const double x = f.centre_m / kChord_m;
    const double a = f.aspect;
    const double cq = std::cos(f.quarter_sweep_rad);
    const double tq = std::tan(f.quarter_sweep_rad);
    const double wing_cmq = -C::kCmqWingCorrection * w.slope * cq *
                            (a * (2.0 * x * x + 0.5 * x) / (a + 2.0 * cq) +
                             a * a * a * tq * tq / (24.0 * (a + 6.0 * cq)) + 0.125);
    PitchRates r;
    r.lift_q = 2.0 * tail_volume * arm + w.slope * (0.5 + 2.0 * x);
    r.pitch_q = (-2.0 * tail_volume * arm * arm + wing_cmq + kBodyPitchDamping_perrad) *
                p_.pitch_damping_factor;
    r.pitch_alphadot =
        -2.0 * tail_volume * arm * arm * f.downwash_gradient * p_.pitch_damping_factor;
    r.lift_alphadot = 2.0 * tail_volume * arm * f.downwash_gradient;
    return r;
  }

  // The fin's side-force slope per rad of β, Cyβ_v.
  double fin_side_force(const FlowState& f, double alpha_deg) const {
    return -f.fin_slope * kFinSidewashFactor * fin_wake(alpha_deg) * f.fin_flex * kFinArea_m2 /
           kArea_m2;
  }

 private:
  static double fin_wake(double alpha_deg) {
    return 1.0 - AeroConstants::kFinWakeLoss * smoothstep(10.0, 25.0, alpha_deg);
  }

  // −2 ȳ tan Λ A/(A + 4 cos Λ): strip theory of the swept wing's dihedral
  // effect, ȳ the half-wing's spanwise centre of lift as a fraction of span.
  static double dihedral_per_lift(double aspect, double tan_quarter, double taper) {
    const double centre = (1.0 + 2.0 * taper) / (6.0 * (1.0 + taper));
    return centre * sweep_dihedral_per_arm(aspect, tan_quarter);
  }

  // The same per unit lateral arm of the lift (arm / b).
  static double sweep_dihedral_per_arm(double aspect, double tan_quarter) {
    const double c = std::cos(std::atan(tan_quarter));
    return -2.0 * tan_quarter * aspect / (aspect + 4.0 * c);
  }

  // −a_roll/12 of the pivoting panels (Etkin's strip theory, times the taper
  // term and (b_w/b)² by the caller): the roll-mode slope of the panels'
  // share of the local wing–body slope. The glove's slender-wing lift is
  // excluded here; it lies within the pivots and is damped separately.
  static double wing_roll_damping(const FlowState& f, const WingBodyState& w) {
    const double panel_share = f.panel_slope * f.wing_flex / f.wing_slope;
    return -w.slope * panel_share * f.panel_roll_ratio / 12.0;
  }

  // Slender-wing theory, Clp = −π A/32 on the glove's own area and span,
  // referred to S and b; it follows the local slope through the stall.
  static double glove_roll_damping(const FlowState& f, const WingBodyState& w) {
    const double span = 2.0 * kPivotSemiSpan_m;
    const double aspect = span * span / kGloveArea_m2;
    const double own = -kPi * aspect / 32.0;
    return own * (kGloveArea_m2 / kArea_m2) * (span / kSpan_m) * (span / kSpan_m) * w.slope /
           f.wing_slope;
  }

  // dCD/dα of the wing's section (strip) drag: its lift-dependent drag less
  // the lifting-line induced drag CL²/(πA), which Etkin's −CL/8 already
  // contains. Small while the leading edge keeps its suction; large once it
  // is lost (high normal Mach number, stall), where the rolling wing's
  // down-going side drags back and Cnp turns towards positive.
  double section_drag_slope(const FlowState& f, double alpha_deg) const {
    const double step = 0.1;
    const auto section = [&](double a) {
      const WingBodyState w = wing_body_lift(f, a);
      return w.drag - w.lift * w.lift / (kPi * f.aspect);
    };
    return (section(alpha_deg + step) - section(alpha_deg - step)) / deg_to_rad(2.0 * step);
  }

  static void add_vertical_surface(Lateral& out, double side_slope, double x_aft, double height) {
    const double b = kSpan_m;
    out.roll_beta += side_slope * height / b;
    out.yaw_beta += -side_slope * x_aft / b;
    out.side_p += 2.0 * side_slope * height / b;
    out.side_r += -2.0 * side_slope * x_aft / b;
    out.roll_p += 2.0 * side_slope * height * height / (b * b);
    out.roll_r += -2.0 * side_slope * height * x_aft / (b * b);
    out.yaw_p += -2.0 * side_slope * x_aft * height / (b * b);
    out.yaw_r += 2.0 * side_slope * x_aft * x_aft / (b * b);
  }

  WingBodyState wing_body_lift(const FlowState& f, double alpha_deg) const {
    using C = AeroConstants;
    const double x_deg = alpha_deg - p_.zero_lift_alpha_deg;
    const double x = deg_to_rad(x_deg);
    const double stall_x = f.stall_alpha_deg - p_.zero_lift_alpha_deg;
    WingBodyState w;
    w.stalled = logistic((std::abs(x_deg) - stall_x) / C::kStallWidth_deg);
    const double vortex = C::kVortexLiftFactor * smoothstep(45.0, kMaxSweep_deg, f.sweep_deg) *
                          std::sin(x) * std::abs(std::sin(x)) * std::cos(x);
    const double attached = f.wing_slope * x + vortex * f.wing_flex;
    const double separated = C::kFlatPlateNormalForce * std::sin(x) * std::cos(x);
    w.lift = (1.0 - w.stalled) * attached + w.stalled * separated;
    w.drag = C::kWingBodyDragForMoments +
             f.induced_factor * attached * attached * (1.0 - w.stalled) +
             w.stalled * C::kFlatPlateNormalForce * std::sin(x) * std::sin(x);
    // Downwash in proportion to the wing–body lift, ε = (dε/dα)·CL/CLα.
    w.downwash_rad = f.downwash_gradient * w.lift / f.wing_slope_rigid;
    return w;
  }

  // Wing–body aerodynamic centre: the calibrated position at Λ 26°, moved
  // with the quarter-chord sweep (outer panels pivoting aft) and aft again
  // through the transonic range.
  double wing_body_centre(double sweep_deg, double quarter_sweep_rad, double mach) const {
    using C = AeroConstants;
    const auto quarter = [](double sweep) {
      return std::atan(tan_sweep(sweep, wing_aspect(sweep), kWingTaper, 0.25));
    };
    const double s16 = std::sin(quarter(kMinSweep_deg));
    const double s26 = std::sin(quarter(26.0));
    const double s72 = std::sin(quarter(kMaxSweep_deg));
    const double sweep_shift =
        C::kSweepCentreShift_m * (std::sin(quarter_sweep_rad) - s26) / (s72 - s16);
    const double critical = drag_divergence_mach(quarter_sweep_rad, 0.3) - C::kLockOffset;
    const double transonic =
        C::kTransonicCentreShift * kChord_m * smoothstep(critical, C::kSupersonicStartMach, mach);
    (void)sweep_deg;
    return p_.wing_body_centre_m + sweep_shift + transonic;
  }

  // Roskam's downwash-gradient correlation, scaled by the compressible lift slope.
  double downwash_gradient(const FlowState& f) const {
    const double a = f.aspect;
    const double k_a = 1.0 / a - 1.0 / (1.0 + std::pow(a, 1.7));
    const double k_lambda = (10.0 - 3.0 * kWingTaper) / 7.0;
    const double tail_below_wing = arms_.wing_height - arms_.tail_height;
    const double tail_arm = arms_.tail_x - f.centre_m;
    const double k_h =
        (1.0 - std::abs(tail_below_wing / f.span_m)) / std::cbrt(2.0 * tail_arm / f.span_m);
    const double low_speed =
        4.44 * std::pow(k_a * k_lambda * k_h * std::sqrt(std::cos(f.quarter_sweep_rad)), 1.19);
    return low_speed * f.wing_slope_rigid / f.wing_slope_low_speed;
  }

  // K of CdL = K (CL − CL_min)²: 1/(π e A) while the leading edge keeps its
  // suction, rising to 0.9/CLα (none) as the Mach number normal to the
  // leading edge approaches 1 (sonic leading edge).
  static double induced_factor(const FlowState& f) {
    const double subsonic = 1.0 / (kPi * oswald_efficiency(f.aspect, f.sweep_deg) * f.aspect);
    const double no_suction = 0.9 / f.wing_slope_rigid;
    const double normal_mach = f.mach * std::cos(deg_to_rad(f.sweep_deg));
    const double t = smoothstep(0.6, 1.0, normal_mach);
    return subsonic + std::max(0.0, no_suction - subsonic) * t;
  }

  // Slender-wing lift (π/2) A of the fixed glove and forebody strake, whose
  // span is the pivot span, referred to S. It does not pivot, so it carries
  // a growing share of the lift as the panels sweep.
  static double glove_slope() {
    const double span = 2.0 * kPivotSemiSpan_m;
    const double aspect = span * span / kGloveArea_m2;
    return kPi / 2.0 * aspect * kGloveArea_m2 / kArea_m2;
  }

  VariantParameters p_;
  Arms arms_;
};

}  // namespace f111::gen
