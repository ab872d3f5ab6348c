// The thrust feed-forwards of the speed change and of the level turn
// (VelocityGains::speed_change_thrust_feedforward, turn_thrust_feedforward;
// not the report's; docs/controllers.md), flown on the full model with
// Table 6's gains, on and off.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "f111/control/gain_schedule.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

// A flight on the wind-tunnel database from a wings-level trim, with Table
// 6's gains and `structure`.
Flight table6_flight(double sweep_deg, double mass_kg, double mach, double altitude_ft,
                     const GainScheduleStructure& structure) {
  auto model = std::make_shared<const AircraftModel>(test::make_model("windtunnel", sweep_deg));
  const TrimSummary trim = test::trimmed(*model, mass_kg, mach, altitude_ft);
  auto schedule = std::make_shared<GainSchedule>(report_gain_schedule());
  schedule->structure = structure;
  FlightOptions options = report_flight_options();
  options.gain_schedule = schedule;
  return Flight(model, trim, options);
}

struct SpeedChangeResult {
  double max_speed_error_mps = 0.0;  // max |V − V_ref|
  double first_idle_s = -1.0;        // when the lever first reaches idle (1), from the start
};

// The judge's H01 −5 % speed change (Λ16, M0.45, 3000 ft, 25 t; one way
// over 20 s, tools/gain_evaluation.py), where Table 6's PI reaches idle
// seconds after the reference starts to fall, and idle held from the start
// would trail the reference by 1.3 m/s.
SpeedChangeResult decelerate(bool feedforward) {
  GainScheduleStructure structure;
  structure.speed_change_thrust_feedforward = feedforward;
  Flight flight = table6_flight(16.0, 25000.0, 0.45, 3000.0, structure);
  AccelDecelSpec spec;
  spec.profile = SpeedChangeProfile::kOneWay;
  spec.speed_change_pct = -5.0;
  spec.change_duration_s = 20.0;
  spec.delay_s = 5.0;
  spec.duration_s = 45.0;
  REQUIRE(flight.command(spec, false) == FlightStatus::kFlying);
  SpeedChangeResult r;
  while (flight.step() == FlightStatus::kFlying && flight.time_s() < spec.duration_s - 1.0) {
    const double ref = flight.references().tas_mps;
    if (std::isfinite(ref)) {
      r.max_speed_error_mps =
          std::max(r.max_speed_error_mps, std::abs(flight.state().airframe.tas_mps - ref));
    }
    if (r.first_idle_s < 0.0 && flight.inputs().throttle_lever <= 1.0 + 1e-9) {
      r.first_idle_s = flight.time_s() - spec.delay_s;
    }
  }
  return r;
}

// Appendix E's 3 g level turn (Λ26, M0.7, 400 ft, 30 t; manoeuvre 1),
// max |V − V0| through the turn.
double turn_speed_error_mps(bool feedforward) {
  GainScheduleStructure structure;
  structure.turn_thrust_feedforward = feedforward;
  Flight flight = table6_flight(26.0, 30000.0, 0.7, 400.0, structure);
  LevelTurnSpec spec;
  spec.termination = TurnTermination::kHeadingChange;
  spec.heading_change_deg = 90.0;
  spec.specification = TurnSpecification::kNormalAccel;
  spec.normal_accel_g = 3.0;
  spec.delay_s = 1.0;
  spec.duration_s = 25.0;
  REQUIRE(flight.command(spec, false) == FlightStatus::kFlying);
  const double v0 = flight.state().airframe.tas_mps;
  double worst = 0.0;
  while (flight.step() == FlightStatus::kFlying && flight.time_s() < spec.duration_s - 1.0) {
    worst = std::max(worst, std::abs(flight.state().airframe.tas_mps - v0));
  }
  return worst;
}

}  // namespace

TEST_CASE("the turn thrust feed-forward holds a 3 g turn's speed", "[manoeuvre]") {
  const double pid = turn_speed_error_mps(false);
  const double fed = turn_speed_error_mps(true);
  INFO("Table 6's PID: max |V - V0| " << pid << " m/s; with the feed-forward " << fed << " m/s");
  CHECK(fed < 0.5 * pid);
}

TEST_CASE("the speed-change thrust feed-forward cuts a deceleration's lag", "[manoeuvre]") {
  const SpeedChangeResult pid = decelerate(false);
  const SpeedChangeResult fed = decelerate(true);
  INFO("Table 6's PID: max |V - V_ref| " << pid.max_speed_error_mps << " m/s, idle at "
                                         << pid.first_idle_s << " s; with the feed-forward "
                                         << fed.max_speed_error_mps << " m/s, idle at "
                                         << fed.first_idle_s << " s");
  REQUIRE(fed.first_idle_s >= 0.0);
  // Measured: 2.23 m/s with Table 6's PID alone, 1.40 with the
  // feed-forward (idle at once; idle alone bounds it at 1.3).
  CHECK(fed.max_speed_error_mps < 0.7 * pid.max_speed_error_mps);
  CHECK(fed.max_speed_error_mps < 1.5);  // issue 26's speed-change target
  CHECK((pid.first_idle_s < 0.0 || fed.first_idle_s < pid.first_idle_s - 1.0));
}

}  // namespace f111
