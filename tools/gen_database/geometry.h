#pragma once

// Geometry of the open F-111C model behind the generated database. Report
// Table 1 gives the reference values; everything else is an estimate from
// published three-view proportions and is listed, with its reasoning, in
// docs/database.md ("Geometry").

#include <algorithm>
#include <cmath>
#include <numbers>

#include "f111/airframe/airframe_geometry.h"
#include "f111/common/units.h"

namespace f111::gen {

inline constexpr double kPi = std::numbers::pi;

// Report Table 1 (reference values of the Λ = 16° planform, used at every sweep).
inline constexpr double kArea_m2 = kF111WingArea_m2;
inline constexpr double kChord_m = kF111MeanChord_m;
inline constexpr double kSpan_m = kF111WingSpan_m;
inline constexpr double kMinSweep_deg = 16.0;
inline constexpr double kMaxSweep_deg = 72.5;

// Outer-panel pivot model: the span is b(Λ) = 2 (y_pivot + L cos Λ). With the
// spread span of Table 1 and the published swept span of the F-111C wing
// (33 ft 11 in = 10.34 m at 72.5°) the two unknowns follow.
inline constexpr double kSweptSpan_m = 10.34;
inline constexpr double kPanelLength_m =
    (kSpan_m - kSweptSpan_m) / 2.0 /
    (0.96126169593831889 - 0.30070579950427312);  // cos 16°, cos 72.5°
inline constexpr double kPivotSemiSpan_m = kSpan_m / 2.0 - kPanelLength_m * 0.96126169593831889;

// Fixed glove with the forebody strake ahead of the pivots (both sides and
// the body between), estimated from three-view drawings.
inline constexpr double kGloveArea_m2 = 12.0;
inline constexpr double kWingTaper = 0.30;             // tip/root chord, assumed
inline constexpr double kWingThickness = 0.10;         // mean t/c, assumed (64A-series class)
inline constexpr double kAerofoilSlopeRatio = 0.95;    // κ = c_lα / 2π (DATCOM)
inline constexpr double kKornTechnologyFactor = 0.87;  // conventional sections (Korn)
// Fuselage/glove drag-divergence Mach: the F-111 body is not area ruled.
inline constexpr double kBodyDragDivergenceMach = 0.89;

// Positions: fuselage stations (m aft of the nose) and waterlines (m below
// the fuselage reference line). The generator expresses them relative to the
// datum (the centre of gravity at 30 000 kg, Λ = 26°, see mass_model.h).
inline constexpr double kPivotStation_m = 10.4;
inline constexpr double kWingWaterline_m = -0.9;  // high wing

// All-moving horizontal stabilator (both halves).
inline constexpr double kTailArea_m2 = 13.0;
inline constexpr double kTailAspect = 3.0;
inline constexpr double kTailLeSweep_deg = 57.0;
inline constexpr double kTailTaper = 0.30;
inline constexpr double kTailOswald = 0.80;
inline constexpr double kTailDynamicPressureRatio = 0.90;  // η_t
inline constexpr double kTailStation_m = 19.0;             // aerodynamic centre
inline constexpr double kTailWaterline_m = 0.1;
inline constexpr double kTailStall_deg = 22.0;  // local angle of the swept all-moving tail
// Each half pivots on the aft-fuselage boom outboard of the twin TF30
// nozzles (engine centres ±0.75 m, radius 0.6 m in mass_model.h), so its
// root lies 1.4 m from the centreline; kTailArea_m2 and kTailAspect describe
// the two exposed halves joined.
inline constexpr double kTailRootSemiSpan_m = 1.4;

// Vertical tail and ventral fins.
inline constexpr double kFinArea_m2 = 10.7;
inline constexpr double kFinEffectiveAspect = 1.4;  // 1.55 × geometric (fuselage end plate)
inline constexpr double kFinLeSweep_deg = 55.0;
inline constexpr double kFinTaper = 0.35;
inline constexpr double kFinStation_m = 18.4;
inline constexpr double kFinWaterline_m = -1.9;
inline constexpr double kFinSidewashFactor = 1.0;     // (1 + dσ/dβ) η_v, Roskam's correlation
inline constexpr double kFinSidewashGradient = 0.10;  // dσ/dβ, for Cyβ̇
inline constexpr double kRudderEffectiveness = 0.42;  // τ × span factor, c_r/c_v ≈ 0.3
inline constexpr double kVentralArea_m2 = 1.6;
inline constexpr double kVentralSlope_perrad = 1.5;
inline constexpr double kVentralStation_m = 17.6;
inline constexpr double kVentralWaterline_m = 0.9;

// Fuselage contributions (DATCOM-style estimates, per rad).
inline constexpr double kBodySideForce_perrad = -0.21;     // −2 K_i S_0/S, K_i 1.5, S_0 3.6 m²
inline constexpr double kBodyYawStability_perrad = -0.04;  // Munk moment of the long body
inline constexpr double kBodyYawDamping_perrad = -0.03;
inline constexpr double kBodyPitchDamping_perrad = -1.0;

// Spoilers (one wing's panels, 0–45°, locked out at Λ ≥ 45°, report §2.1).
inline constexpr double kSpoilerLockoutSweep_deg = 45.0;
inline constexpr double kSpoilerMaxDeflection_deg = 45.0;
inline constexpr double kSpoilerMaxLiftLoss = 0.060;  // ΔCL of one wing at 45°, Λ = 16°
inline constexpr double kSpoilerDragPerLift = 0.20;
inline constexpr double kSpoilerSpanFraction = 0.55;  // spanwise centre on the panel
// A deflected spoiler (projection about 0.1 c at 45°) separates the flow
// behind it at any incidence in the linear lift range, so its decrement is
// nearly constant there; it falls as the upper surface unloads at negative
// lift (by 1 per unit CL_WB below 0.1, to at most half) and halves in the stall.
inline constexpr double kSpoilerFullEffectLift = 0.1;
inline constexpr double kSpoilerMinimumEffect = 0.5;

// Side force induced on the fin by antisymmetric lift (differential tail, spoilers).
inline constexpr double kAntisymmetricSideForceRatio = 0.02;

// Area-weighted spanwise moments of a straight-tapered panel that runs from
// y_root to y_root + s: the mean of y (the lateral arm of a uniformly loaded
// panel) and of y² (its strip-theory roll inertia, ∫c y² dy / area).
struct PanelSpanMoments {
  double mean_y_m = 0.0;
  double mean_y_squared_m2 = 0.0;
};

inline PanelSpanMoments tapered_panel_moments(double root_y_m, double semi_span_m, double taper) {
  const double first = semi_span_m * (1.0 + 2.0 * taper) / (3.0 * (1.0 + taper));
  const double second = semi_span_m * semi_span_m * (1.0 + 3.0 * taper) / (6.0 * (1.0 + taper));
  return {root_y_m + first, root_y_m * root_y_m + 2.0 * root_y_m * first + second};
}

// One exposed stabilator half: s = √(A_t S_t)/2 = 3.12 m from the root at
// 1.4 m, so the tail spans 9.0 m and each half's lift acts 2.68 m out.
inline PanelSpanMoments tail_half_moments() {
  return tapered_panel_moments(kTailRootSemiSpan_m, 0.5 * std::sqrt(kTailAspect * kTailArea_m2),
                               kTailTaper);
}

// Wing outer panel span, m (pivot model).
inline double wing_span_m(double sweep_deg) {
  return 2.0 * (kPivotSemiSpan_m + kPanelLength_m * std::cos(deg_to_rad(sweep_deg)));
}

// Aspect ratio of the swept planform with the lifting area kept at S.
inline double wing_aspect(double sweep_deg) {
  const double span = wing_span_m(sweep_deg);
  return span * span / kArea_m2;
}

// tan of the sweep of the chord line at chord_fraction (0 = leading edge)
// for a straight-tapered planform.
inline double tan_sweep(double le_sweep_deg, double aspect, double taper, double chord_fraction) {
  return std::tan(deg_to_rad(le_sweep_deg)) -
         4.0 * chord_fraction * (1.0 - taper) / (aspect * (1.0 + taper));
}

inline double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

inline double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace f111::gen
