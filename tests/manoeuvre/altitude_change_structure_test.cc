// The altitude change's laws that are not the report's (issue 26,
// docs/controllers.md), flown on the full model with Table 6's gains: the
// climb thrust feed-forward, the climb-angle reference and the
// normal-acceleration limit feedback, each switched off from the set the
// tuned schedules fly (all three on) to show what it contributes.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

#include "f111/common/units.h"
#include "f111/control/gain_schedule.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

constexpr double kNormalAccelMax_g = 2.0;

struct ClimbResult {
  double max_speed_error_mps = 0.0;    // max |V − V_start|
  double max_altitude_error_ft = 0.0;  // max |h − h_ref|
  double max_normal_accel_g = 0.0;
  // From the reference's start to a_n within 0.05 g of a_n,max (the pull's
  // rise), s; infinite if never.
  double normal_accel_rise_s = std::numeric_limits<double>::infinity();
  double end_altitude_change_ft = 0.0;
};

// All three on, as the tuned schedules fly them.
GainScheduleStructure all_three() {
  GainScheduleStructure s;
  s.climb_thrust_feedforward = true;
  s.climb_angle_reference = true;
  s.normal_accel_limit_feedback = 1.0;
  return s;
}

// A constant-speed climb at Λ26/M0.6/10 000 ft, 25 t, with Table 6 and
// `structure`.
ClimbResult climb(const GainScheduleStructure& structure, double change_ft = 2000.0,
                  double duration_s = 60.0) {
  auto model = std::make_shared<const AircraftModel>(test::make_model("windtunnel", 26.0));
  const TrimSummary trim = test::trimmed(*model, 25000.0, 0.6, 10000.0);
  auto schedule = std::make_shared<GainSchedule>(report_gain_schedule());
  schedule->structure = structure;
  FlightOptions options;
  options.gain_schedule = schedule;
  Flight flight(model, trim, options);
  AltitudeChangeSpec spec;
  spec.altitude_change_ft = change_ft;
  spec.normal_accel_max_g = kNormalAccelMax_g;
  spec.normal_accel_min_g = 0.0;
  spec.throttle.mode = ThrottleMode::kConstantSpeed;
  spec.delay_s = 2.0;
  spec.duration_s = duration_s;
  REQUIRE(flight.command(spec, false) == FlightStatus::kFlying);
  const double v0 = flight.state().airframe.tas_mps;
  const double h0_ft = m_to_ft(flight.state().airframe.altitude_m);
  ClimbResult r;
  while (flight.step() == FlightStatus::kFlying) {
    const AirframeState& x = flight.state().airframe;
    r.max_speed_error_mps = std::max(r.max_speed_error_mps, std::abs(x.tas_mps - v0));
    const double altitude_ref_m = flight.references().altitude_m;
    if (std::isfinite(altitude_ref_m)) {
      r.max_altitude_error_ft =
          std::max(r.max_altitude_error_ft, std::abs(m_to_ft(x.altitude_m - altitude_ref_m)));
    }
    const double normal_accel_g = flight.outputs().airframe.normal_accel_g;
    r.max_normal_accel_g = std::max(r.max_normal_accel_g, normal_accel_g);
    if (!std::isfinite(r.normal_accel_rise_s) && normal_accel_g >= kNormalAccelMax_g - 0.05) {
      r.normal_accel_rise_s = flight.time_s() - spec.delay_s;
    }
    if (flight.time_s() >= spec.duration_s - 1.0) break;
  }
  r.end_altitude_change_ft = m_to_ft(flight.state().airframe.altitude_m) - h0_ft;
  return r;
}

}  // namespace

TEST_CASE("the climb thrust feed-forward holds a constant-speed climb's speed",
          "[manoeuvre][altitude_change]") {
  const ClimbResult report = climb({});
  GainScheduleStructure unfed = all_three();
  unfed.climb_thrust_feedforward = false;
  const ClimbResult without = climb(unfed);
  const ClimbResult with = climb(all_three());
  INFO("speed error: report " << report.max_speed_error_mps << " m/s, without "
                              << without.max_speed_error_mps << " m/s, with "
                              << with.max_speed_error_mps << " m/s");
  // Table 6's PI through the 2 s engine lag loses several m/s; the
  // feed-forward moves the lever with the reference's climb and the pull's
  // drag.
  CHECK(report.max_speed_error_mps > 3.0);
  CHECK(with.max_speed_error_mps < 0.5 * without.max_speed_error_mps);
  CHECK(with.max_speed_error_mps < 1.5);
  CHECK(with.end_altitude_change_ft == Approx(2000.0).margin(60.0));
}

TEST_CASE("the normal-acceleration limit feedback closes the pull-up's lag",
          "[manoeuvre][altitude_change]") {
  GainScheduleStructure unfed = all_three();
  unfed.normal_accel_limit_feedback = 0.0;
  const ClimbResult without = climb(unfed);
  const ClimbResult with = climb(all_three());
  INFO("altitude error: without " << without.max_altitude_error_ft << " ft, with "
                                  << with.max_altitude_error_ft << " ft; peak a_n "
                                  << without.max_normal_accel_g << " / " << with.max_normal_accel_g
                                  << "; rise " << without.normal_accel_rise_s << " / "
                                  << with.normal_accel_rise_s << " s");
  // Without it a_n creeps towards a_n,max behind eq. 20's stick (the pitch
  // CAS's trim integrator); with it a_n gets there seconds sooner and the
  // aircraft trails eq. 37's reference by less.
  CHECK(with.normal_accel_rise_s < without.normal_accel_rise_s - 1.0);
  CHECK(with.max_altitude_error_ft < 0.9 * without.max_altitude_error_ft);
  // It drives a_n to the limit, not past it by more than the 0.25 g the
  // report's examples allow (Tables 14–16).
  CHECK(with.max_normal_accel_g > without.max_normal_accel_g);
  CHECK(with.max_normal_accel_g <= kNormalAccelMax_g + 0.25);
}

TEST_CASE("the climb-angle reference removes the steady climb's altitude lag",
          "[manoeuvre][altitude_change]") {
  // A 4000 ft climb reaches a steady climb rate, where the report's Khγ γ
  // must be balanced by an altitude error.
  GainScheduleStructure unreferenced = all_three();
  unreferenced.climb_angle_reference = false;
  const ClimbResult without = climb(unreferenced, 4000.0, 90.0);
  const ClimbResult with = climb(all_three(), 4000.0, 90.0);
  INFO("altitude error: without " << without.max_altitude_error_ft << " ft, with "
                                  << with.max_altitude_error_ft << " ft");
  CHECK(with.max_altitude_error_ft < 0.8 * without.max_altitude_error_ft);
  CHECK(with.end_altitude_change_ft == Approx(4000.0).margin(60.0));
}

}  // namespace f111
