#pragma once

#include <optional>
#include <string>

#include "f111/control/second_order_filter.h"
#include "f111/track/track.h"

// The conversion of a Cartesian reference trajectory Xe, Ye, h (report
// §5.3) into the true airspeed and bank references the velocity and bank
// controllers fly: differencing (eqs 50-52), Butterworth smoothing (eqs
// 53-56), the bank that aligns the normal force with the path curvature
// (eqs 57-59), the optional ground-track augmentation (eqs 60-65) and the
// optional turn bank limit (eq. 66). docs/cartesian_reference.md records
// how the OCR-damaged equations were reconstructed.

namespace f111 {

// Eqs 53-55: ωn²/(s² + √2 ωn s + ωn²) on V, θ̇ and ψ̇, with ωn = 2π rad/s.
inline constexpr double kCartesianFilterNaturalFrequency_radps = 6.283185307179586;
inline constexpr double kCartesianFilterDamping = 0.7071067811865476;  // 1/√2, Butterworth
// Eq. 64: metres per second of airspeed per degree of arctan(ΔV); 0.05 × 90° = 4.5 m/s.
inline constexpr double kSpeedAugmentationWeight_mps_per_deg = 0.05;
// Eq. 65: degrees of bank per degree of arctan(Δψ) at zero bank; 0.2 × 90° = 18°.
inline constexpr double kBankAugmentationWeight = 0.2;
// Eqs 62-63: the report's T_V = T_ψ.
inline constexpr double kAugmentationTimeConstant_s = 10.0;

// Eq. 56 at step dt_s: y(k) = a1 y(k-1) - a2 y(k-2) + b1 u(k-1) + b2 u(k-2).
// The poles are the bilinear (Tustin) images of the Butterworth's, the
// numerator is split equally over the two delayed inputs for unit DC gain
// (b1 = b2 = (1 - a1 + a2) / 2). At 1/60 s: 1.8523, 0.8625, 0.005092
// (the report prints 0.005100, the unit-DC value of its rounded a's).
// Throws InputError unless dt_s is finite and > 0.
SecondOrderDifferenceCoefficients cartesian_filter_coefficients(double dt_s);

struct CartesianReferenceOptions {
  bool ground_track_augmentation = false;                             // eqs 60-65
  std::optional<double> turn_normal_accel_limit_g;                    // an_turn, eq. 66
  double augmentation_time_constant_s = kAugmentationTimeConstant_s;  // T_V = T_ψ (eqs 62-63)
  // an_turn > 1 g and finite when set; the time constant finite and > 0.
  bool IsValid(std::string* why) const;
};

struct CartesianReferenceOutput {
  double tas_ref_mps = 0.0;               // after augmentation (eq. 64)
  double bank_ref_rad = 0.0;              // after augmentation and the eq. 66 limit
  double preliminary_tas_ref_mps = 0.0;   // eq. 53 (filtered), before augmentation
  double preliminary_bank_ref_rad = 0.0;  // eq. 59, before truncation and augmentation
  double altitude_ref_m = 0.0;            // the track's h (passed through)
  double xe_ref_m = 0.0;
  double ye_ref_m = 0.0;
  // Additions to the agreed API:
  double flight_path_angle_ref_rad = 0.0;  // eq. 51 of the latest track interval
  double heading_ref_rad = 0.0;            // eq. 52 of the latest track interval
  bool bank_truncated = false;             // eq. 66 cut the bank reference this step
};

// Eqs 60-61: the reference-minus-aircraft ground position (north dx, east
// dy) resolved along the aircraft heading: tangential > 0 with the
// reference ahead, normal > 0 with it to the right.
struct GroundTrackError {
  double normal_m = 0.0;
  double tangential_m = 0.0;
};
GroundTrackError ground_track_error(double dx_north_m, double dy_east_m, double heading_rad);

// Eqs 62 and 64: the airspeed increment, 0.05 · arctan(Δd_t / T_V) with the
// arctangent in degrees (bounded by ±4.5 m/s).
double speed_augmentation_mps(double tangential_error_m, double time_constant_s);

// Eqs 63 and 65: the bank increment 0.2 cos²φ̃ · arctan(Δψ), Δψ = rd Δd_n /
// (V T_ψ) in degrees and the arctangent in degrees (bounded by ±18° cos²φ̃).
// Throws ComputationError unless tas_mps is finite and > 0.
double bank_augmentation_rad(double normal_error_m, double tas_mps, double time_constant_s,
                             double preliminary_bank_rad);

// Eq. 66: |φ_ref,max| = arccos(1 / an_turn). Throws InputError unless
// an_turn is finite and > 1 g.
double turn_bank_limit_rad(double turn_normal_accel_limit_g);

// With augmentation on, the bound on the preliminary bank that leaves room
// for the largest eq. 65 increment: the φ with φ + 0.2 cos²φ · π/2 =
// final_limit_rad (a monotonic function of φ, so the final bank, preliminary
// plus increment, stays within final_limit_rad). Requires 0 < limit < π/2.
double preliminary_bank_limit_rad(double final_limit_rad);

// Eqs 57-59: the vertical and horizontal components of the normal
// acceleration that flies the path (in g) and the bank that aligns the
// normal force with them.
struct PathNormalAcceleration {
  double vertical_g = 0.0;    // eq. 57: θ̇ V / g + cos θ
  double horizontal_g = 0.0;  // eq. 58: ψ̇ V cos θ / g
  double bank_rad = 0.0;      // eq. 59: arctan(a_h / a_v), ±90° when a_v ≤ 0
};
PathNormalAcceleration path_normal_acceleration(double tas_mps, double pitch_rad,
                                                double pitch_rate_radps, double heading_rate_radps);

// The Cartesian-to-V/φ converter of §5.3 for one manoeuvre, stepped at a
// fixed dt_s. Call reset at the manoeuvre start, then step once per
// simulation step with the track point at that step's time.
class CartesianReference {
 public:
  // Throws InputError if the options are invalid or dt_s is not finite and > 0.
  CartesianReference(CartesianReferenceOptions options, double dt_s);

  // At the manoeuvre start: the aircraft's TAS, bank, heading, flight path
  // angle. The filters start at rest there: V at tas_mps, θ̇ at zero and ψ̇
  // at the rate of a level turn at that bank, g tan φ / V, so that a trimmed
  // start on a track matching the aircraft gives no transient.
  void reset(double tas_mps, double bank_rad, double heading_rad, double flight_path_angle_rad);

  // One simulation step: the track point at t, and the aircraft's ground
  // position, heading (ψ of eqs 60-61) and TAS (V of eq. 63). A repeated
  // point (e.g. the track clamped past its end) holds the last derivatives.
  CartesianReferenceOutput step(const TrackPoint& reference, double aircraft_xe_m,
                                double aircraft_ye_m, double aircraft_heading_rad,
                                double aircraft_tas_mps);

 private:
  // y(k) = a1 y(k-1) - a2 y(k-2) + b1 u(k-1) + b2 u(k-2), eq. 56.
  class DelayedSecondOrderFilter {
   public:
    explicit DelayedSecondOrderFilter(SecondOrderDifferenceCoefficients coefficients)
        : c_(coefficients) {}
    void reset(double value);
    double step(double input);

   private:
    SecondOrderDifferenceCoefficients c_;
    double y1_ = 0.0, y2_ = 0.0, u1_ = 0.0, u2_ = 0.0;
  };

  struct PathRates {
    double tas_mps = 0.0;
    double pitch_rate_radps = 0.0;
    double heading_rate_radps = 0.0;
  };
  PathRates differentiate(const TrackPoint& reference);
  double limited_bank(double bank_rad, double horizontal_g, bool* truncated) const;

  CartesianReferenceOptions options_;
  double dt_s_;
  std::optional<double> final_bank_limit_rad_;
  std::optional<double> preliminary_bank_limit_rad_;
  DelayedSecondOrderFilter speed_filter_;
  DelayedSecondOrderFilter pitch_rate_filter_;
  DelayedSecondOrderFilter heading_rate_filter_;

  PathRates rest_rates_;
  PathRates raw_rates_;  // the latest unfiltered derivatives, held over repeated points
  std::optional<TrackPoint> previous_point_;
  std::optional<double> previous_pitch_rad_, previous_heading_rad_;
  double pitch_rad_ = 0.0, heading_rad_ = 0.0;
};

}  // namespace f111
