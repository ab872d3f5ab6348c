// The Cartesian reference conversion (report §5.3, eqs 50-66) against
// closed-form flight paths (straight lines, circles, helices, climbs),
// force balance, the report's printed 60 Hz filter (eq. 56) and the
// augmentation magnitudes the report states in §5.3.1.

#include "f111/manoeuvre/cartesian_reference.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

constexpr double kDt60_s = 1.0 / 60.0;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

// Half a unit in the last printed digit.
Approx printed(double value, double last_digit) { return Approx(value).margin(0.5 * last_digit); }

TrackPoint cartesian_point(double xe_m, double ye_m, double altitude_m) {
  return {.tas_mps = kNan,
          .bank_rad = kNan,
          .altitude_m = altitude_m,
          .normal_accel_g = kNan,
          .xe_m = xe_m,
          .ye_m = ye_m};
}

// Options built field by field (designated initializers leaving fields
// out trip -Wmissing-field-initializers).
CartesianReferenceOptions make_options(bool augmentation, std::optional<double> turn_limit_g,
                                       double time_constant_s = kAugmentationTimeConstant_s) {
  CartesianReferenceOptions options;
  options.ground_track_augmentation = augmentation;
  options.turn_normal_accel_limit_g = turn_limit_g;
  options.augmentation_time_constant_s = time_constant_s;
  return options;
}

using PathFunction = std::function<TrackPoint(double time_s)>;

// Steps the converter along `path` with the aircraft exactly on it (zero
// ground-track error), heading along the path and at `tas_mps`.
std::vector<CartesianReferenceOutput> fly_on_track(CartesianReference& converter,
                                                   const PathFunction& path, double tas_mps,
                                                   double duration_s) {
  std::vector<CartesianReferenceOutput> outputs;
  const int steps = static_cast<int>(std::lround(duration_s / kDt60_s));
  double heading_rad = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const TrackPoint point = path(k * kDt60_s);
    const CartesianReferenceOutput out =
        converter.step(point, point.xe_m, point.ye_m, heading_rad, tas_mps);
    heading_rad = out.heading_ref_rad;
    outputs.push_back(out);
  }
  return outputs;
}

// A level circle of radius R flown at V from the origin with initial
// heading ψ0 (X north, Y east); turning right (clockwise seen from above)
// when `right` is true.
PathFunction level_circle(double radius_m, double tas_mps, double initial_heading_rad, bool right,
                          double altitude_m = 3000.0) {
  return [=](double time_s) {
    const double sign = right ? 1.0 : -1.0;
    const double heading_rad = initial_heading_rad + sign * tas_mps * time_s / radius_m;
    // The centre lies 90° to the turn side of the initial heading.
    const double centre_x = radius_m * std::cos(initial_heading_rad + sign * kPi / 2.0);
    const double centre_y = radius_m * std::sin(initial_heading_rad + sign * kPi / 2.0);
    return cartesian_point(centre_x + radius_m * std::cos(heading_rad - sign * kPi / 2.0),
                           centre_y + radius_m * std::sin(heading_rad - sign * kPi / 2.0),
                           altitude_m);
  };
}

// Bank for a coordinated level turn: tan φ = V² / (g R).
double level_turn_bank_rad(double radius_m, double tas_mps) {
  return std::atan(tas_mps * tas_mps / (kGravity_mps2 * radius_m));
}

TEST_CASE("eq. 56: the Butterworth filters' printed 60 Hz coefficients", "[manoeuvre][cartesian]") {
  const SecondOrderDifferenceCoefficients c = cartesian_filter_coefficients(kDt60_s);
  CHECK(c.a1 == printed(1.8523, 1e-4));
  CHECK(c.a2 == printed(0.8625, 1e-4));
  // The report's 0.005100 is the unit-DC numerator of its rounded a's.
  CHECK((1.0 - 1.8523 + 0.8625) / 2.0 == Approx(0.005100).margin(1e-12));
  CHECK(c.b1 == c.b2);
  CHECK((c.b1 + c.b2) / (1.0 - c.a1 + c.a2) == Approx(1.0).margin(1e-12));
  CHECK(c.b1 == Approx(0.005100).epsilon(0.002));  // within 0.2 % of the printed value

  // Independently: the bilinear images z = (1 + sT/2)/(1 - sT/2) of the
  // Butterworth poles s = ωn e^(±j3π/4) give a1 = 2 Re z, a2 = |z|².
  const std::complex<double> pole =
      2.0 * kPi * std::complex<double>(-1.0 / std::sqrt(2.0), 1.0 / std::sqrt(2.0));
  const std::complex<double> z = (1.0 + pole * kDt60_s / 2.0) / (1.0 - pole * kDt60_s / 2.0);
  CHECK(c.a1 == Approx(2.0 * z.real()).margin(1e-12));
  CHECK(c.a2 == Approx(std::norm(z)).margin(1e-12));

  // The exact (pole-matched or zero-order-hold) images of the same poles
  // are eq. 18's 1.8522 and 0.8623, which eq. 56 does not print.
  const std::complex<double> matched = std::exp(pole * kDt60_s);
  CHECK_FALSE(2.0 * matched.real() == printed(1.8523, 1e-4));
  CHECK_FALSE(std::norm(matched) == printed(0.8625, 1e-4));
  WARN("eq. 56 at 60 Hz: a1 = " << c.a1 << ", a2 = " << c.a2 << ", b = " << c.b1
                                << " (matched poles would give " << 2.0 * matched.real() << ", "
                                << std::norm(matched) << ")");
}

TEST_CASE("eq. 53: the speed filter follows the printed eq. 56 recursion",
          "[manoeuvre][cartesian]") {
  // A straight northward track at 220 m/s, the filter started at rest at
  // 200 m/s: the raw speed is 200 at the first step and 220 afterwards.
  CartesianReference converter({}, kDt60_s);
  converter.reset(200.0, 0.0, 0.0, 0.0);
  const auto outputs = fly_on_track(
      converter, [](double t) { return cartesian_point(220.0 * t, 0.0, 1000.0); }, 200.0, 5.0);
  double y1 = 200.0, y2 = 200.0, u1 = 200.0, u2 = 200.0;
  double worst_mps = 0.0;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const double y = 1.8523 * y1 - 0.8625 * y2 + 0.005100 * (u1 + u2);
    worst_mps = std::max(worst_mps, std::abs(outputs[k].preliminary_tas_ref_mps - y));
    y2 = y1;
    y1 = y;
    u2 = u1;
    u1 = k == 0 ? 200.0 : 220.0;
  }
  WARN("eq. 53 against the printed eq. 56, 20 m/s step: worst difference " << worst_mps << " m/s");
  // The printed coefficients are rounded: the poles by under 4e-5, the
  // numerator by 0.16 % (0.005100 against the exact 0.005092), so the
  // printed recursion may lead ours by up to 0.16 % of the 20 m/s step.
  CHECK(worst_mps < 0.0016 * 20.0);
  CHECK(outputs.back().preliminary_tas_ref_mps == Approx(220.0).margin(1e-3));
}

TEST_CASE("a straight level track at the trimmed speed gives no transient",
          "[manoeuvre][cartesian]") {
  const double tas_mps = 230.0;
  const double heading_rad = deg_to_rad(30.0);
  CartesianReference converter({}, kDt60_s);
  converter.reset(tas_mps, 0.0, heading_rad, 0.0);
  const auto outputs = fly_on_track(
      converter,
      [=](double t) {
        return cartesian_point(tas_mps * t * std::cos(heading_rad),
                               tas_mps * t * std::sin(heading_rad), 2000.0);
      },
      tas_mps, 20.0);
  double worst_speed_mps = 0.0, worst_bank_rad = 0.0;
  for (const CartesianReferenceOutput& out : outputs) {
    worst_speed_mps = std::max(worst_speed_mps, std::abs(out.tas_ref_mps - tas_mps));
    worst_bank_rad = std::max(worst_bank_rad, std::abs(out.bank_ref_rad));
    CHECK(out.altitude_ref_m == 2000.0);
  }
  WARN("straight level track: worst |V_ref - V| = " << worst_speed_mps << " m/s, worst |φ_ref| = "
                                                    << worst_bank_rad << " rad");
  CHECK(worst_speed_mps < 1e-9);
  CHECK(worst_bank_rad < 1e-9);
  CHECK(outputs.back().heading_ref_rad == Approx(heading_rad).margin(1e-12));
}

TEST_CASE("a steady level circle gives the coordinated-turn bank, right and left",
          "[manoeuvre][cartesian]") {
  const double radius_m = 4000.0;
  const double tas_mps = 200.0;
  const double expected_rad = level_turn_bank_rad(radius_m, tas_mps);  // 45.55°
  for (const bool right : {true, false}) {
    CartesianReference converter({}, kDt60_s);
    converter.reset(tas_mps, 0.0, 0.0, 0.0);  // from straight flight: the filters settle
    const auto outputs =
        fly_on_track(converter, level_circle(radius_m, tas_mps, 0.0, right), tas_mps, 10.0);
    const double sign = right ? 1.0 : -1.0;
    const CartesianReferenceOutput& last = outputs.back();
    WARN("level circle R = 4000 m, V = 200 m/s, "
         << (right ? "right" : "left") << ": φ_ref = " << rad_to_deg(last.bank_ref_rad)
         << "°, expected " << rad_to_deg(sign * expected_rad) << "°");
    CHECK(last.bank_ref_rad == Approx(sign * expected_rad).margin(1e-6));
    CHECK(last.tas_ref_mps == Approx(tas_mps).margin(1e-4));
    CHECK_FALSE(last.bank_truncated);
  }
}

TEST_CASE("a steady climb gives the total speed and wings level", "[manoeuvre][cartesian]") {
  const double tas_mps = 180.0;
  const double climb_rad = deg_to_rad(12.0);
  CartesianReference converter({}, kDt60_s);
  converter.reset(tas_mps, 0.0, 0.0, climb_rad);
  const auto outputs = fly_on_track(
      converter,
      [=](double t) {
        return cartesian_point(0.0, tas_mps * t * std::cos(climb_rad),
                               500.0 + tas_mps * t * std::sin(climb_rad));
      },
      tas_mps, 10.0);
  double worst_speed_mps = 0.0;
  for (const CartesianReferenceOutput& out : outputs) {
    worst_speed_mps = std::max(worst_speed_mps, std::abs(out.tas_ref_mps - tas_mps));
    CHECK(out.bank_ref_rad == Approx(0.0).margin(1e-12));
  }
  WARN("12° climb at 180 m/s: worst |V_ref - V| = " << worst_speed_mps << " m/s");
  CHECK(worst_speed_mps < 1e-9);
  CHECK(outputs.back().flight_path_angle_ref_rad == Approx(climb_rad).margin(1e-12));
  CHECK(outputs.back().heading_ref_rad == Approx(kPi / 2.0).margin(1e-12));  // due east
}

TEST_CASE("a climbing helix banks for the force balance normal to the path",
          "[manoeuvre][cartesian]") {
  // Horizontal radius R, path angle θ, speed V: the horizontal speed is
  // V cos θ, so L sin φ = m V² cos²θ / R and L cos φ = m g cos θ, giving
  // tan φ = V² cos θ / (g R).
  const double radius_m = 3000.0;
  const double tas_mps = 200.0;
  const double climb_rad = deg_to_rad(8.0);
  const double horizontal_mps = tas_mps * std::cos(climb_rad);
  const double expected_rad =
      std::atan(tas_mps * tas_mps * std::cos(climb_rad) / (kGravity_mps2 * radius_m));
  const PathFunction circle = level_circle(radius_m, horizontal_mps, 0.0, true, 0.0);
  CartesianReference converter({}, kDt60_s);
  converter.reset(tas_mps, 0.0, 0.0, climb_rad);
  const auto outputs = fly_on_track(
      converter,
      [&](double t) {
        TrackPoint p = circle(t);
        p.altitude_m = 1000.0 + tas_mps * std::sin(climb_rad) * t;
        return p;
      },
      tas_mps, 10.0);
  WARN("helix R = 3000 m, θ = 8°, V = 200 m/s: φ_ref = " << rad_to_deg(outputs.back().bank_ref_rad)
                                                         << "°, expected "
                                                         << rad_to_deg(expected_rad) << "°");
  CHECK(outputs.back().bank_ref_rad == Approx(expected_rad).margin(1e-6));
  CHECK(outputs.back().tas_ref_mps == Approx(tas_mps).margin(1e-4));
}

TEST_CASE("a trimmed start in the track's turn gives no transient", "[manoeuvre][cartesian]") {
  const double radius_m = 5000.0;
  const double tas_mps = 220.0;
  const double bank_rad = level_turn_bank_rad(radius_m, tas_mps);
  CartesianReference converter({}, kDt60_s);
  converter.reset(tas_mps, bank_rad, 0.0, 0.0);
  const auto outputs =
      fly_on_track(converter, level_circle(radius_m, tas_mps, 0.0, true), tas_mps, 5.0);
  double worst_rad = 0.0;
  for (const CartesianReferenceOutput& out : outputs) {
    worst_rad = std::max(worst_rad, std::abs(out.bank_ref_rad - bank_rad));
  }
  WARN("trimmed turn start: worst |φ_ref - φ0| = " << worst_rad << " rad");
  CHECK(worst_rad < 1e-6);
}

TEST_CASE("a turn through ±180° of heading has no spike", "[manoeuvre][cartesian]") {
  const double radius_m = 3000.0;
  const double tas_mps = 200.0;
  const double bank_rad = level_turn_bank_rad(radius_m, tas_mps);
  for (const bool right : {true, false}) {
    const double sign = right ? 1.0 : -1.0;
    // Start 10° short of south; the turn crosses ±180° after about 2.6 s.
    const double initial_heading_rad = sign * deg_to_rad(170.0);
    CartesianReference converter({}, kDt60_s);
    converter.reset(tas_mps, sign * bank_rad, initial_heading_rad, 0.0);
    const auto outputs = fly_on_track(
        converter, level_circle(radius_m, tas_mps, initial_heading_rad, right), tas_mps, 10.0);
    double worst_rad = 0.0;
    bool crossed = false;
    for (std::size_t k = 1; k < outputs.size(); ++k) {
      worst_rad = std::max(worst_rad, std::abs(outputs[k].bank_ref_rad - sign * bank_rad));
      crossed =
          crossed || std::abs(outputs[k].heading_ref_rad - outputs[k - 1].heading_ref_rad) > kPi;
    }
    WARN("heading through ±180°, " << (right ? "right" : "left")
                                   << ": worst |φ_ref - φ| = " << worst_rad << " rad");
    CHECK(crossed);
    CHECK(worst_rad < 1e-6);
  }
}

TEST_CASE("a track clamped past its end holds the last derivatives", "[manoeuvre][cartesian]") {
  const double tas_mps = 210.0;
  CartesianReference converter({}, kDt60_s);
  converter.reset(tas_mps, 0.0, 0.0, 0.0);
  const auto outputs = fly_on_track(
      converter, [=](double t) { return cartesian_point(tas_mps * std::min(t, 3.0), 0.0, 1000.0); },
      tas_mps, 6.0);
  CHECK(outputs.back().tas_ref_mps == Approx(tas_mps).margin(1e-9));
  CHECK(outputs.back().bank_ref_rad == Approx(0.0).margin(1e-12));
}

TEST_CASE("eqs 60-61: the ground-track error is restoring", "[manoeuvre][cartesian]") {
  // Heading north: a reference 100 m north is ahead, 50 m east is right.
  GroundTrackError e = ground_track_error(100.0, 50.0, 0.0);
  CHECK(e.tangential_m == Approx(100.0).margin(1e-12));
  CHECK(e.normal_m == Approx(50.0).margin(1e-12));
  // Heading east: a reference to the south is to the right.
  e = ground_track_error(-80.0, 0.0, kPi / 2.0);
  CHECK(e.normal_m == Approx(80.0).margin(1e-12));
  CHECK(e.tangential_m == Approx(0.0).margin(1e-12));
  // Heading south-west: a reference further south-west is ahead.
  e = ground_track_error(-30.0, -30.0, deg_to_rad(-135.0));
  CHECK(e.tangential_m == Approx(30.0 * std::sqrt(2.0)).margin(1e-12));
  CHECK(e.normal_m == Approx(0.0).margin(1e-12));
}

TEST_CASE("eq. 64: the airspeed augmentation reaches 4.5 m/s", "[manoeuvre][cartesian]") {
  CHECK(speed_augmentation_mps(1e9, 10.0) == Approx(4.5).margin(1e-6));
  CHECK(speed_augmentation_mps(-1e9, 10.0) == Approx(-4.5).margin(1e-6));
  // ΔV = 1 m/s (10 m in 10 s): arctan 1 = 45°, 0.05 × 45 = 2.25 m/s.
  CHECK(speed_augmentation_mps(10.0, 10.0) == Approx(2.25).margin(1e-12));
  CHECK(speed_augmentation_mps(0.0, 10.0) == 0.0);
}

TEST_CASE("eq. 65: the bank augmentation magnitudes the report states", "[manoeuvre][cartesian]") {
  const double far_m = 1e9;  // saturates arctan(Δψ)
  const double tas_mps = 200.0;
  CHECK(rad_to_deg(bank_augmentation_rad(far_m, tas_mps, 10.0, 0.0)) == Approx(18.0).margin(1e-6));
  CHECK(rad_to_deg(bank_augmentation_rad(-far_m, tas_mps, 10.0, 0.0)) ==
        Approx(-18.0).margin(1e-6));
  // The report's nominal banks are those of a level turn at n g, arccos(1/n);
  // each increment is worth about 0.33 g more (1/cos(φ + Δφ) - n).
  struct Case {
    double load_factor_g, report_bank_deg, report_increment_deg;
  };
  for (const Case& c : {Case{4.0, 75.5, 1.125}, Case{3.0, 70.5, 2.0}, Case{2.0, 60.0, 4.5}}) {
    const double bank_rad = std::acos(1.0 / c.load_factor_g);
    CHECK(rad_to_deg(bank_rad) == Approx(c.report_bank_deg).margin(0.05));
    const double increment_rad = bank_augmentation_rad(far_m, tas_mps, 10.0, bank_rad);
    const double extra_g = 1.0 / std::cos(bank_rad + increment_rad) - c.load_factor_g;
    WARN(c.load_factor_g << " g (" << rad_to_deg(bank_rad) << "°): max increment "
                         << rad_to_deg(increment_rad) << "° (report ±" << c.report_increment_deg
                         << "°), worth +" << extra_g << " g (report 0.33 g)");
    CHECK(rad_to_deg(increment_rad) == Approx(c.report_increment_deg).margin(1e-6));
    CHECK(extra_g == Approx(0.33).margin(0.01));
  }
  // Threshold: Δψ = 1° when Δd_n is the distance flown in 10 s over rd; then
  // arctan 1 = 45° and the increment at zero bank is 0.2 × 45° = 9°.
  const double one_degree_m = tas_mps * 10.0 / kDegPerRad;
  CHECK(rad_to_deg(bank_augmentation_rad(one_degree_m, tas_mps, 10.0, 0.0)) ==
        Approx(9.0).margin(1e-9));
  CHECK_THROWS_AS(bank_augmentation_rad(1.0, 0.0, 10.0, 0.0), ComputationError);
}

TEST_CASE("augmentation through the converter: a track ahead and to the right",
          "[manoeuvre][cartesian]") {
  // Straight north at 200 m/s; the aircraft 100 m behind and 50 m to the
  // left (west) of the reference point, heading north.
  const double tas_mps = 200.0;
  CartesianReference converter(make_options(true, std::nullopt), kDt60_s);
  converter.reset(tas_mps, 0.0, 0.0, 0.0);
  CartesianReferenceOutput out;
  for (int k = 0; k < 120; ++k) {
    const double t = k * kDt60_s;
    out = converter.step(cartesian_point(tas_mps * t, 0.0, 1000.0), tas_mps * t - 100.0, -50.0, 0.0,
                         tas_mps);
  }
  // Hand values: 0.05 · atan(100/10) [deg] = 0.05 × 84.2894° and
  // 0.2 · atan(rd · 50 / 2000) [deg] = 0.2 × atan(1.43239) = 0.2 × 55.0799°.
  CHECK(out.preliminary_tas_ref_mps == Approx(tas_mps).margin(1e-9));
  CHECK(out.tas_ref_mps - out.preliminary_tas_ref_mps == Approx(4.214470).margin(1e-6));
  CHECK(out.preliminary_bank_ref_rad == Approx(0.0).margin(1e-12));
  CHECK(rad_to_deg(out.bank_ref_rad) == Approx(11.015977).margin(1e-6));
}

// A point-mass aircraft flying the augmented references of a straight
// north track whose reference point runs `offset_m` east of it: bank and
// speed followed exactly, or the bank through a first-order lag of
// `bank_lag_s`. Returns the cross-track error (east, reference minus
// aircraft) at each 60 Hz step.
std::vector<double> augmented_offset_flight(double offset_m, double tas_mps, double duration_s,
                                            double bank_lag_s) {
  CartesianReference converter(make_options(true, std::nullopt), kDt60_s);
  converter.reset(tas_mps, 0.0, 0.0, 0.0);
  double xe_m = 0.0, ye_m = 0.0, heading_rad = 0.0, bank_rad = 0.0, speed_mps = tas_mps;
  std::vector<double> cross_track_m;
  for (int k = 0; k * kDt60_s < duration_s; ++k) {
    const double t = k * kDt60_s;
    const CartesianReferenceOutput out = converter.step(
        cartesian_point(tas_mps * t, offset_m, 1000.0), xe_m, ye_m, heading_rad, speed_mps);
    cross_track_m.push_back(offset_m - ye_m);
    bank_rad = bank_lag_s > 0.0 ? bank_rad + (out.bank_ref_rad - bank_rad) * kDt60_s / bank_lag_s
                                : out.bank_ref_rad;
    speed_mps = out.tas_ref_mps;
    // Symplectic Euler: the heading first, then the position with it.
    heading_rad += kGravity_mps2 * std::tan(bank_rad) / speed_mps * kDt60_s;
    xe_m += speed_mps * std::cos(heading_rad) * kDt60_s;
    ye_m += speed_mps * std::sin(heading_rad) * kDt60_s;
  }
  return cross_track_m;
}

// The half period of ÿ = -a(y), a(y) = g tan Δφ(y) with eqs 63 and 65 at
// zero bank written out by hand (Δφ = 0.2 · rd·atan(rd · y / (V T_ψ)) deg),
// swinging between ±amplitude: 2 ∫ dy / √(2 (U(A) - U(y))), U' = a, by the
// substitution y = A sin θ (which removes the end singularity).
double conservative_half_period_s(double amplitude_m, double tas_mps) {
  const auto accel = [tas_mps](double y_m) {
    const double bank_deg =
        0.2 * rad_to_deg(std::atan(rad_to_deg(y_m / (tas_mps * kAugmentationTimeConstant_s))));
    return kGravity_mps2 * std::tan(deg_to_rad(bank_deg));
  };
  const auto potential = [&accel](double y_m) {
    constexpr int kSteps = 2000;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) sum += accel((i + 0.5) * y_m / kSteps);
    return sum * y_m / kSteps;
  };
  const double top = potential(amplitude_m);
  constexpr int kAngles = 400;
  double half_period_s = 0.0;
  for (int i = 0; i < kAngles; ++i) {
    const double theta = (i + 0.5) * (kPi / 2.0) / kAngles;
    const double y_m = amplitude_m * std::sin(theta);
    half_period_s += amplitude_m * std::cos(theta) / std::sqrt(2.0 * (top - potential(y_m)));
  }
  return 2.0 * half_period_s * (kPi / 2.0) / kAngles;
}

// Zero crossings (interpolated times) and the largest |e| between them.
struct Swings {
  std::vector<double> crossings_s;
  std::vector<double> extremes_m;
};
Swings swings(const std::vector<double>& e) {
  Swings s;
  double extreme = 0.0;
  for (std::size_t k = 1; k < e.size(); ++k) {
    extreme = std::max(extreme, std::abs(e[k]));
    if (e[k - 1] > 0.0 && e[k] <= 0.0) {
      const double fraction = e[k - 1] / (e[k - 1] - e[k]);
      s.crossings_s.push_back((static_cast<double>(k - 1) + fraction) * kDt60_s);
    } else if (e[k - 1] < 0.0 && e[k] >= 0.0) {
      const double fraction = -e[k - 1] / (e[k] - e[k - 1]);
      s.crossings_s.push_back((static_cast<double>(k - 1) + fraction) * kDt60_s);
    } else {
      continue;
    }
    s.extremes_m.push_back(extreme);
    extreme = 0.0;
  }
  return s;
}

TEST_CASE("eqs 60-65 feed back position only: an ideal aircraft swings about the track",
          "[manoeuvre][cartesian]") {
  // With bank and speed followed exactly, the cross-track error obeys
  // ÿ = -g tan Δφ(y), a conservative oscillator: the offset is crossed and
  // the swing keeps its amplitude. This is why the augmented Table 18
  // flights keep swinging by about the first turn's offset
  // (docs/cartesian_reference.md).
  const double offset_m = 150.0;
  const double tas_mps = 230.0;
  const Swings ideal = swings(augmented_offset_flight(offset_m, tas_mps, 200.0, 0.0));
  REQUIRE(ideal.crossings_s.size() >= 6);
  const double expected_half_period_s = conservative_half_period_s(offset_m, tas_mps);
  // The swing decays by under 1 % a half period: only the pursuit geometry
  // damps (the aircraft, flying at an angle to the track, drops behind the
  // reference point, and eq. 60 along its own heading then leads the
  // error a little). Its envelope halves in about 90 half periods.
  CHECK(ideal.extremes_m[1] == Approx(offset_m).epsilon(0.01));
  for (std::size_t i = 1; i < ideal.crossings_s.size(); ++i) {
    CHECK(ideal.crossings_s[i] - ideal.crossings_s[i - 1] ==
          Approx(expected_half_period_s).epsilon(0.03));
    if (i > 1) {
      CHECK(ideal.extremes_m[i] <= ideal.extremes_m[i - 1]);
      CHECK(ideal.extremes_m[i] > 0.99 * ideal.extremes_m[i - 1]);
    }
  }
  // A bank lag only adds energy (the bank comes late on each swing): with
  // 0.25 s, about our aircraft's measured lag, the swing grows.
  const Swings lagged = swings(augmented_offset_flight(offset_m, tas_mps, 200.0, 0.25));
  REQUIRE(lagged.extremes_m.size() >= 6);
  WARN("augmented loop, ideal aircraft: half period "
       << expected_half_period_s << " s (quadrature), swings " << ideal.extremes_m[1] << " .. "
       << ideal.extremes_m.back() << " m; with a 0.25 s bank lag " << lagged.extremes_m.back()
       << " m");
  CHECK(lagged.extremes_m[5] > ideal.extremes_m[5]);
}

TEST_CASE("eq. 66: the turn limit truncates the bank with the turn's sign",
          "[manoeuvre][cartesian]") {
  CHECK(rad_to_deg(turn_bank_limit_rad(3.0)) == Approx(70.5288).margin(1e-4));
  CHECK(rad_to_deg(turn_bank_limit_rad(4.0)) == Approx(75.5225).margin(1e-4));
  CHECK_THROWS_AS(turn_bank_limit_rad(1.0), InputError);

  // A level 4 g circle (tan φ = √15) with a 3 g turn limit.
  const double tas_mps = 220.0;
  const double radius_m = tas_mps * tas_mps / (kGravity_mps2 * std::sqrt(15.0));
  const double limit_rad = std::acos(1.0 / 3.0);
  for (const bool right : {true, false}) {
    const double sign = right ? 1.0 : -1.0;
    CartesianReference converter(make_options(false, 3.0), kDt60_s);
    converter.reset(tas_mps, 0.0, 0.0, 0.0);
    const auto outputs =
        fly_on_track(converter, level_circle(radius_m, tas_mps, 0.0, right), tas_mps, 10.0);
    double worst_rad = 0.0;
    for (const CartesianReferenceOutput& out : outputs) {
      worst_rad = std::max(worst_rad, std::abs(out.bank_ref_rad));
    }
    const CartesianReferenceOutput& last = outputs.back();
    CHECK(last.preliminary_bank_ref_rad == Approx(sign * std::acos(0.25)).margin(1e-6));
    CHECK(last.bank_ref_rad == Approx(sign * limit_rad).margin(1e-12));
    CHECK(last.bank_truncated);
    CHECK(worst_rad <= limit_rad);
  }
}

TEST_CASE("eq. 66 with augmentation: room is left for the increment", "[manoeuvre][cartesian]") {
  const double limit_rad = std::acos(1.0 / 3.0);
  const double room_rad = preliminary_bank_limit_rad(limit_rad);
  // Independent check of the defining identity: φ_t + 0.2 cos²φ_t · 90° = limit.
  CHECK(rad_to_deg(room_rad) + 0.2 * std::pow(std::cos(room_rad), 2) * 90.0 ==
        Approx(rad_to_deg(limit_rad)).margin(1e-9));
  WARN("3 g turn limit 70.53°: the preliminary bank is truncated at " << rad_to_deg(room_rad)
                                                                      << "° with augmentation");

  const double tas_mps = 220.0;
  const double radius_m = tas_mps * tas_mps / (kGravity_mps2 * std::sqrt(15.0));  // 4 g
  for (const double offset_m : {0.0, 1e6, -1e6}) {
    CartesianReference converter(make_options(true, 3.0), kDt60_s);
    converter.reset(tas_mps, 0.0, 0.0, 0.0);
    const PathFunction circle = level_circle(radius_m, tas_mps, 0.0, true);
    CartesianReferenceOutput out;
    double worst_rad = 0.0;
    for (int k = 0; k <= 600; ++k) {
      const TrackPoint p = circle(k * kDt60_s);
      // The aircraft displaced along the local outward normal (west of a
      // right-hand circle's centre side): +offset puts the track to its right.
      const double heading_rad = tas_mps * k * kDt60_s / radius_m;
      out = converter.step(p, p.xe_m + offset_m * std::sin(heading_rad),
                           p.ye_m - offset_m * std::cos(heading_rad), heading_rad, tas_mps);
      worst_rad = std::max(worst_rad, std::abs(out.bank_ref_rad));
    }
    CHECK(worst_rad <= limit_rad);
    if (offset_m == 0.0) {
      CHECK(out.bank_ref_rad == Approx(room_rad).margin(1e-12));
    } else if (offset_m > 0.0) {
      CHECK(out.bank_ref_rad == Approx(limit_rad).margin(1e-5));
    } else {
      const double expected_rad = room_rad - deg_to_rad(18.0) * std::pow(std::cos(room_rad), 2);
      CHECK(out.bank_ref_rad == Approx(expected_rad).margin(1e-5));
    }
  }
}

TEST_CASE("options are validated", "[manoeuvre][cartesian]") {
  std::string why;
  CHECK(CartesianReferenceOptions{}.IsValid(&why));
  CHECK_FALSE(make_options(false, 1.0).IsValid(&why));
  CHECK(why.find("turn_normal_accel_limit_g") != std::string::npos);
  CHECK_FALSE(make_options(false, kNan).IsValid(nullptr));
  CHECK_FALSE(make_options(false, std::nullopt, 0.0).IsValid(&why));
  CHECK_THROWS_AS(CartesianReference(make_options(false, std::nullopt, -1.0), kDt60_s), InputError);
  CHECK_THROWS_AS(CartesianReference({}, 0.0), InputError);
}

}  // namespace
}  // namespace f111
