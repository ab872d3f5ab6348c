#include "f111/manoeuvre/cartesian_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {

namespace {

constexpr const char* kSource = "Cartesian reference";

// The largest eq. 65 increment at zero bank, 0.2 × 90°, in radians.
constexpr double kMaxBankAugmentation_rad = kBankAugmentationWeight * std::numbers::pi / 2.0;

void require_positive_step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError({kSource, "dt_s", std::to_string(dt_s), "a finite step > 0 s", ""});
  }
}

// A heading difference brought into [-π, π], so that a track crossing
// north-south through ±180° differentiates to its true turn rate.
double wrapped_angle_rad(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

}  // namespace

SecondOrderDifferenceCoefficients cartesian_filter_coefficients(double dt_s) {
  require_positive_step(dt_s);
  // Bilinear map s = K (z - 1)/(z + 1), K = 2/T, of s² + 2ζωn s + ωn².
  const double k = 2.0 / dt_s;
  const double wn = kCartesianFilterNaturalFrequency_radps;
  const double damping_term = 2.0 * kCartesianFilterDamping * wn * k;
  const double a0 = k * k + damping_term + wn * wn;
  const double a1 = 2.0 * (k * k - wn * wn) / a0;
  const double a2 = (k * k - damping_term + wn * wn) / a0;
  const double b = (1.0 - a1 + a2) / 2.0;  // unit DC gain, as eq. 56's equal b's
  return {a1, a2, b, b};
}

bool CartesianReferenceOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why != nullptr) {
      *why = text;
    }
    return false;
  };
  if (turn_normal_accel_limit_g.has_value() &&
      !(std::isfinite(*turn_normal_accel_limit_g) && *turn_normal_accel_limit_g > 1.0)) {
    return fail("turn_normal_accel_limit_g must be finite and > 1 g (eq. 66: arccos(1/an_turn))");
  }
  if (!(std::isfinite(augmentation_time_constant_s) && augmentation_time_constant_s > 0.0)) {
    return fail("augmentation_time_constant_s must be finite and > 0 s");
  }
  return true;
}

GroundTrackError ground_track_error(double dx_north_m, double dy_east_m, double heading_rad) {
  const double s = std::sin(heading_rad);
  const double c = std::cos(heading_rad);
  return {.normal_m = -dx_north_m * s + dy_east_m * c,      // eq. 60
          .tangential_m = dx_north_m * c + dy_east_m * s};  // eq. 61
}

double speed_augmentation_mps(double tangential_error_m, double time_constant_s) {
  const double pseudo_speed_error_mps = tangential_error_m / time_constant_s;  // eq. 62
  return kSpeedAugmentationWeight_mps_per_deg * rad_to_deg(std::atan(pseudo_speed_error_mps));
}

double bank_augmentation_rad(double normal_error_m, double tas_mps, double time_constant_s,
                             double preliminary_bank_rad) {
  if (!(tas_mps > 0.0) || !std::isfinite(tas_mps)) {
    throw ComputationError("Cartesian reference: the aircraft true airspeed " +
                           std::to_string(tas_mps) +
                           " m/s is not positive, so eq. 63 has no distance flown");
  }
  // Eq. 63: the normal error over the distance flown in T_ψ, as degrees.
  const double pseudo_heading_error_deg = rad_to_deg(normal_error_m / (tas_mps * time_constant_s));
  const double cos_bank = std::cos(preliminary_bank_rad);
  // Eq. 65 is in degrees throughout; the increment is returned in radians.
  const double increment_deg = kBankAugmentationWeight * cos_bank * cos_bank *
                               rad_to_deg(std::atan(pseudo_heading_error_deg));
  return deg_to_rad(increment_deg);
}

double turn_bank_limit_rad(double turn_normal_accel_limit_g) {
  if (!(std::isfinite(turn_normal_accel_limit_g) && turn_normal_accel_limit_g > 1.0)) {
    throw InputError({kSource, "turn_normal_accel_limit_g",
                      std::to_string(turn_normal_accel_limit_g), "a finite value > 1 g",
                      "eq. 66 takes arccos(1 / an_turn)"});
  }
  return std::acos(1.0 / turn_normal_accel_limit_g);  // eq. 66
}

double preliminary_bank_limit_rad(double final_limit_rad) {
  // Newton on f(φ) = φ + k cos²φ - L; f' = 1 - k sin 2φ ≥ 1 - k > 0, so the
  // root is unique and Newton from φ = L converges in a few steps.
  double bank_rad = final_limit_rad;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double c = std::cos(bank_rad);
    const double residual = bank_rad + kMaxBankAugmentation_rad * c * c - final_limit_rad;
    const double slope = 1.0 - kMaxBankAugmentation_rad * std::sin(2.0 * bank_rad);
    const double correction = residual / slope;
    bank_rad -= correction;
    if (std::abs(correction) < 1e-14) {
      break;
    }
  }
  // Below 18° of final limit there is no room left: the final clamp bounds it.
  return std::max(bank_rad, 0.0);
}

PathNormalAcceleration path_normal_acceleration(double tas_mps, double pitch_rad,
                                                double pitch_rate_radps,
                                                double heading_rate_radps) {
  PathNormalAcceleration result;
  const double cos_pitch = std::cos(pitch_rad);
  result.vertical_g = pitch_rate_radps * tas_mps / kGravity_mps2 + cos_pitch;      // eq. 57
  result.horizontal_g = heading_rate_radps * tas_mps * cos_pitch / kGravity_mps2;  // eq. 58
  // Eq. 59; a push below zero g would otherwise ask for inverted flight.
  result.bank_rad = std::atan2(result.horizontal_g, std::max(result.vertical_g, 0.0));
  return result;
}

void CartesianReference::DelayedSecondOrderFilter::reset(double value) {
  y1_ = y2_ = u1_ = u2_ = value;
}

double CartesianReference::DelayedSecondOrderFilter::step(double input) {
  const double output = c_.a1 * y1_ - c_.a2 * y2_ + c_.b1 * u1_ + c_.b2 * u2_;  // eq. 56
  y2_ = y1_;
  y1_ = output;
  u2_ = u1_;
  u1_ = input;
  return output;
}

CartesianReference::CartesianReference(CartesianReferenceOptions options, double dt_s)
    : options_(options),
      dt_s_(dt_s),
      speed_filter_(cartesian_filter_coefficients(dt_s)),
      pitch_rate_filter_(cartesian_filter_coefficients(dt_s)),
      heading_rate_filter_(cartesian_filter_coefficients(dt_s)) {
  std::string why;
  if (!options_.IsValid(&why)) {
    throw InputError(
        {kSource, "CartesianReferenceOptions", "", "see CartesianReferenceOptions::IsValid", why});
  }
  if (options_.turn_normal_accel_limit_g.has_value()) {
    final_bank_limit_rad_ = turn_bank_limit_rad(*options_.turn_normal_accel_limit_g);
    preliminary_bank_limit_rad_ = options_.ground_track_augmentation
                                      ? preliminary_bank_limit_rad(*final_bank_limit_rad_)
                                      : *final_bank_limit_rad_;
  }
}

void CartesianReference::reset(double tas_mps, double bank_rad, double heading_rad,
                               double flight_path_angle_rad) {
  if (!(tas_mps > 0.0) || !std::isfinite(tas_mps)) {
    throw ComputationError("Cartesian reference: reset with true airspeed " +
                           std::to_string(tas_mps) + " m/s, which is not positive");
  }
  // A level turn at this bank: tan φ = ψ̇ V / g (eqs 57-59 with θ̇ = 0).
  rest_rates_ = {.tas_mps = tas_mps,
                 .pitch_rate_radps = 0.0,
                 .heading_rate_radps = kGravity_mps2 * std::tan(bank_rad) / tas_mps};
  raw_rates_ = rest_rates_;
  speed_filter_.reset(rest_rates_.tas_mps);
  pitch_rate_filter_.reset(rest_rates_.pitch_rate_radps);
  heading_rate_filter_.reset(rest_rates_.heading_rate_radps);
  previous_point_.reset();
  previous_pitch_rad_.reset();
  previous_heading_rad_.reset();
  pitch_rad_ = flight_path_angle_rad;
  heading_rad_ = heading_rad;
}

CartesianReference::PathRates CartesianReference::differentiate(const TrackPoint& reference) {
  if (!previous_point_.has_value()) {
    previous_point_ = reference;
    return raw_rates_;
  }
  const double dx_m = reference.xe_m - previous_point_->xe_m;
  const double dy_m = reference.ye_m - previous_point_->ye_m;
  const double dh_m = reference.altitude_m - previous_point_->altitude_m;
  previous_point_ = reference;
  const double horizontal_m = std::hypot(dx_m, dy_m);
  if (horizontal_m == 0.0 && dh_m == 0.0) {
    return raw_rates_;
  }
  raw_rates_.tas_mps = std::hypot(horizontal_m, dh_m) / dt_s_;  // eq. 50
  pitch_rad_ = std::atan2(dh_m, horizontal_m);                  // eq. 51
  if (horizontal_m > 0.0) {
    heading_rad_ = std::atan2(dy_m, dx_m);  // eq. 52, X north and Y east
  }
  // The first interval has no predecessor to difference against: its rates
  // stay at rest rather than jump from the aircraft's attitude.
  if (previous_pitch_rad_.has_value()) {
    raw_rates_.pitch_rate_radps = (pitch_rad_ - *previous_pitch_rad_) / dt_s_;
    raw_rates_.heading_rate_radps =
        wrapped_angle_rad(heading_rad_ - *previous_heading_rad_) / dt_s_;
  }
  previous_pitch_rad_ = pitch_rad_;
  previous_heading_rad_ = heading_rad_;
  return raw_rates_;
}

double CartesianReference::limited_bank(double bank_rad, double horizontal_g,
                                        bool* truncated) const {
  if (!preliminary_bank_limit_rad_.has_value() ||
      std::abs(bank_rad) <= *preliminary_bank_limit_rad_) {
    return bank_rad;
  }
  *truncated = true;
  // Eq. 66: the limit takes the sign of the turn, that of a_nh.
  return std::copysign(*preliminary_bank_limit_rad_, horizontal_g);
}

CartesianReferenceOutput CartesianReference::step(const TrackPoint& reference, double aircraft_xe_m,
                                                  double aircraft_ye_m, double aircraft_heading_rad,
                                                  double aircraft_tas_mps) {
  const PathRates raw = differentiate(reference);
  CartesianReferenceOutput out;
  out.preliminary_tas_ref_mps = speed_filter_.step(raw.tas_mps);                        // eq. 53
  const double pitch_rate_radps = pitch_rate_filter_.step(raw.pitch_rate_radps);        // eq. 54
  const double heading_rate_radps = heading_rate_filter_.step(raw.heading_rate_radps);  // eq. 55
  const PathNormalAcceleration normal = path_normal_acceleration(
      out.preliminary_tas_ref_mps, pitch_rad_, pitch_rate_radps, heading_rate_radps);
  out.preliminary_bank_ref_rad = normal.bank_rad;
  out.altitude_ref_m = reference.altitude_m;
  out.xe_ref_m = reference.xe_m;
  out.ye_ref_m = reference.ye_m;
  out.flight_path_angle_ref_rad = pitch_rad_;
  out.heading_ref_rad = heading_rad_;

  out.tas_ref_mps = out.preliminary_tas_ref_mps;
  out.bank_ref_rad = limited_bank(normal.bank_rad, normal.horizontal_g, &out.bank_truncated);
  if (options_.ground_track_augmentation) {
    // Reference minus aircraft, so that a track ahead raises V and a track
    // to the right banks right.
    const GroundTrackError error = ground_track_error(
        reference.xe_m - aircraft_xe_m, reference.ye_m - aircraft_ye_m, aircraft_heading_rad);
    const double time_constant_s = options_.augmentation_time_constant_s;
    out.tas_ref_mps += speed_augmentation_mps(error.tangential_m, time_constant_s);  // eq. 64
    out.bank_ref_rad += bank_augmentation_rad(error.normal_m, aircraft_tas_mps, time_constant_s,
                                              out.bank_ref_rad);  // eq. 65
  }
  if (final_bank_limit_rad_.has_value() && std::abs(out.bank_ref_rad) > *final_bank_limit_rad_) {
    out.bank_truncated = true;
    out.bank_ref_rad = std::copysign(*final_bank_limit_rad_, out.bank_ref_rad);
  }
  return out;
}

}  // namespace f111
