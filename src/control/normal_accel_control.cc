#include "f111/control/normal_accel_control.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "f111/common/error.h"
#include "f111/fcs/gearing.h"

namespace f111 {

namespace {

void require_speed(double tas_mps, const char* field) {
  if (!(tas_mps > 0.0) || !std::isfinite(tas_mps)) {
    throw InputError({"normal-acceleration control", field, std::to_string(tas_mps),
                      "a finite true airspeed > 0 m/s", ""});
  }
}

double steady_state_stick_lon(double normal_accel_g, const SteadyStickCondition& condition) {
  const double incremental_g = normal_accel_g - condition.level_flight_g;
  return -incremental_g / kPitchRateDemandPerStick_degps *
         condition.feedback_per_g_degps;  // eq. 20
}

SteadyStickCondition condition_at(double climb_angle_rad, double bank_rad, double tas_mps) {
  return steady_stick_condition(std::cos(climb_angle_rad), std::cos(bank_rad), tas_mps);
}

void require_ordered(double normal_accel_min_g, double normal_accel_max_g) {
  if (!(normal_accel_min_g <= normal_accel_max_g)) {
    throw InputError({"normal-acceleration control", "normal_accel_min_g",
                      std::to_string(normal_accel_min_g),
                      "at most normal_accel_max_g = " + std::to_string(normal_accel_max_g), ""});
  }
}

}  // namespace

SteadyStickCondition steady_stick_condition(double cos_climb_angle, double cos_bank,
                                            double tas_mps) {
  require_speed(tas_mps, "tas_mps");
  return {cos_climb_angle * cos_bank,
          kCompositeFeedbackPerG_degps + kGravity_mps2 * kDegPerRad / tas_mps};
}

double steady_state_stick_lon(double normal_accel_g, double climb_angle_rad, double bank_rad,
                              double tas_mps) {
  return steady_state_stick_lon(normal_accel_g, condition_at(climb_angle_rad, bank_rad, tas_mps));
}

double alpha_reference_for_normal_accel(double normal_accel_ref_g, double tas_mps,
                                        double trim_tas_mps, double trim_alpha_rad,
                                        double zero_lift_alpha_rad) {
  require_speed(tas_mps, "tas_mps");
  require_speed(trim_tas_mps, "trim_tas_mps");
  const double speed_ratio = trim_tas_mps / tas_mps;
  return normal_accel_ref_g * speed_ratio * speed_ratio * (trim_alpha_rad - zero_lift_alpha_rad) +
         zero_lift_alpha_rad;  // eq. 21
}

double pull_up_stick_limit(double normal_accel_limit_g, double climb_angle_rad, double tas_mps) {
  return steady_state_stick_lon(normal_accel_limit_g, climb_angle_rad, 0.0, tas_mps);  // eq. 25
}

double banked_stick_limit(double normal_accel_limit_g, double climb_angle_rad, double bank_rad,
                          double tas_mps) {
  return steady_state_stick_lon(normal_accel_limit_g, climb_angle_rad, bank_rad,
                                tas_mps);  // eqs. 47, 67
}

StickLonBounds normal_accel_stick_bounds(double normal_accel_min_g, double normal_accel_max_g,
                                         double climb_angle_rad, double bank_rad, double tas_mps) {
  require_ordered(normal_accel_min_g, normal_accel_max_g);
  // Both limits are banked_stick_limit's eq. 20 in one condition.
  return normal_accel_stick_bounds(normal_accel_min_g, normal_accel_max_g,
                                   condition_at(climb_angle_rad, bank_rad, tas_mps));
}

StickLonBounds normal_accel_stick_bounds(double normal_accel_min_g, double normal_accel_max_g,
                                         const SteadyStickCondition& condition) {
  require_ordered(normal_accel_min_g, normal_accel_max_g);
  // More g needs more aft (negative) stick: a_n,max bounds the stick below.
  return {steady_state_stick_lon(normal_accel_max_g, condition),
          steady_state_stick_lon(normal_accel_min_g, condition)};
}

StickLonBounds normal_accel_upper_limit_bounds(double normal_accel_max_g, double climb_angle_rad,
                                               double bank_rad, double tas_mps) {
  const double lower = banked_stick_limit(normal_accel_max_g, climb_angle_rad, bank_rad, tas_mps);
  // A limit below 1 g (lower bound forward of full forward) leaves only the
  // physical travel's top: the limiter then holds full forward stick.
  return {lower, std::max(lower, kStickLonFullForward)};
}

}  // namespace f111
