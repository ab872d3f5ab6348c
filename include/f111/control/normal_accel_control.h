#pragma once

#include "f111/common/units.h"
#include "f111/control/controller_elements.h"

// Normal-acceleration control by the report's two indirect methods
// (§3.2.6) and the normal-acceleration stick limits of the manoeuvres that
// use them (eqs. 25, 47, 67).
//
// Method 1, eq. 20: the steady-state stick of the pitch command
// augmentation loop. In steady state the series trim integrator forces the
// loop error to zero, so the stick's 75 °/s per unit pitch-rate command
// balances the composite feedback 4 (V/g)(q - α̇) + rd q = (a_n - cos γ
// cos φ)(4 + g rd / V):
//   δlon = -((a_n - cos γ cos φ) / 75) (4 + g rd / V).
// Method 2, eq. 21: an α reference for the α controller,
//   α_ref = a_n,ref (V_trim / V)² (α_trim - α_zl) + α_zl.

namespace f111 {

// The composite pitch-rate feedback's weight of 4 °/s per g of incremental
// load factor (eq. C20), which sets eq. 20's "4 +".
inline constexpr double kCompositeFeedbackPerG_degps = 4.0;

// The report's approximate zero-lift angle of attack, -0.6° (§3.2.6).
inline constexpr double kReportZeroLiftAlpha_rad = -0.6 * kRadPerDeg;

// Eq. 20: the longitudinal stick that holds `normal_accel_g` in steady
// flight at climb angle γ, bank φ and true airspeed V (instantaneous values).
// Not limited. Throws InputError unless V > 0.
double steady_state_stick_lon(double normal_accel_g, double climb_angle_rad, double bank_rad,
                              double tas_mps);

// Eq. 21. With zero_lift_alpha_rad = 0 this is the push-over/pull-up's
// eq. 24. Throws InputError unless both speeds are positive.
double alpha_reference_for_normal_accel(double normal_accel_ref_g, double tas_mps,
                                        double trim_tas_mps, double trim_alpha_rad,
                                        double zero_lift_alpha_rad = kReportZeroLiftAlpha_rad);

// Eq. 25 (push-over/pull-up, wings level): the stick at which a_n would
// settle at `normal_accel_limit_g`; eq. 20 with φ = 0.
double pull_up_stick_limit(double normal_accel_limit_g, double climb_angle_rad, double tas_mps);

// Eqs. 47 (altitude change and turn) and 67 (general manoeuvres): as eq. 25
// with the bank's cos φ; equal to eq. 20 at the limit.
double banked_stick_limit(double normal_accel_limit_g, double climb_angle_rad, double bank_rad,
                          double tas_mps);

// The stick band between the limits for a_n,max (the lower, aft bound) and
// a_n,min (the upper bound): eq. 25 with bank_rad = 0, eq. 47 otherwise.
// Throws InputError if min > max.
StickLonBounds normal_accel_stick_bounds(double normal_accel_min_g, double normal_accel_max_g,
                                         double climb_angle_rad, double bank_rad, double tas_mps);

// The factors of eq. 20 set by the flight condition, not by the normal
// acceleration, which a band's two limits share.
struct SteadyStickCondition {
  double level_flight_g = 1.0;        // cos γ cos φ
  double feedback_per_g_degps = 0.0;  // 4 + g rd / V
};

// From cos γ and cos φ, for a caller that has them (the airframe's
// evaluation of the state computes both); std::cos of the angles gives the
// angle functions' values exactly. Throws InputError unless V > 0.
SteadyStickCondition steady_stick_condition(double cos_climb_angle, double cos_bank,
                                            double tas_mps);

// normal_accel_stick_bounds in a condition already formed.
StickLonBounds normal_accel_stick_bounds(double normal_accel_min_g, double normal_accel_max_g,
                                         const SteadyStickCondition& condition);

// Eq. 67's one-sided band: only the lower bound from a_n,max.
StickLonBounds normal_accel_upper_limit_bounds(double normal_accel_max_g, double climb_angle_rad,
                                               double bank_rad, double tas_mps);

}  // namespace f111
