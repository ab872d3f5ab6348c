// Stick limits and gearing C1-C9.

#include "f111/fcs/gearing.h"

#include <catch2/catch.hpp>

#include "f111/fcs/fcs_dynamics.h"
#include "f111/fcs/pilot_inputs.h"

namespace f111 {
namespace {

FcsConfig swept(double sweep_deg) {
  FcsConfig config;
  config.sweep_deg = sweep_deg;
  return config;
}

PilotDemands lateral(double stick_lat, double sweep_deg = 16.0) {
  PilotInputs u;
  u.stick_lat = stick_lat;
  return gearing(u, swept(sweep_deg));
}

}  // namespace

TEST_CASE("stick, pedal and lever are clamped to their travel", "[fcs][gearing]") {
  const PilotInputs wild{20.0, -3.0, 1.7, -4.0};
  const PilotInputs c = clamp_pilot_inputs(wild);
  CHECK(c.throttle_lever == 15.0);
  CHECK(c.stick_lon == -1.0);
  CHECK(c.stick_lat == 1.0);
  CHECK(c.pedal == -1.0);

  const PilotInputs other = clamp_pilot_inputs({0.0, 0.9, -1.2, 1.5});
  CHECK(other.throttle_lever == 1.0);
  CHECK(other.stick_lon == 0.64);  // 14 deg forward of 22 deg full aft
  CHECK(other.stick_lat == -1.0);
  CHECK(other.pedal == 1.0);

  const PilotInputs inside{7.0, -0.3, 0.4, 0.2};
  const PilotInputs same = clamp_pilot_inputs(inside);
  CHECK(same.throttle_lever == 7.0);
  CHECK(same.stick_lon == -0.3);
  CHECK(same.stick_lat == 0.4);
  CHECK(same.pedal == 0.2);
}

TEST_CASE("pitch gearing C1-C2", "[fcs][gearing]") {
  PilotInputs u;
  u.stick_lon = -1.0;  // full aft
  PilotDemands d = gearing(u, FcsConfig{});
  CHECK(d.pitch_rate_demand_degps == Approx(-75.0));
  CHECK(d.elevator_demand_deg == Approx(-22.0));  // 22 deg of stick, trailing edge up
  u.stick_lon = 0.64;                             // full forward
  d = gearing(u, FcsConfig{});
  CHECK(d.pitch_rate_demand_degps == Approx(48.0));
  CHECK(d.elevator_demand_deg == Approx(14.08));
  u.stick_lon = 2.0;  // beyond the stop: held at full forward
  CHECK(gearing(u, FcsConfig{}).pitch_rate_demand_degps == Approx(48.0));
}

TEST_CASE("roll gearing C3-C8 at the detent and full stick", "[fcs][gearing]") {
  const PilotDemands detent = lateral(0.5);
  CHECK(detent.roll_rate_demand_degps == Approx(160.0));  // 640 * 0.25
  CHECK(detent.aileron_demand_deg == Approx(2.0));        // 4 * 0.5
  CHECK(detent.spoiler_demand_deg == Approx(45.0));       // 180 * 0.25

  const PilotDemands full = lateral(1.0);
  CHECK(full.roll_rate_demand_degps == Approx(160.0));
  CHECK(full.aileron_demand_deg == Approx(8.0));  // 12 - 4
  CHECK(full.spoiler_demand_deg == Approx(45.0));

  const PilotDemands full_right = lateral(-1.0);
  CHECK(full_right.roll_rate_demand_degps == Approx(-160.0));
  CHECK(full_right.aileron_demand_deg == Approx(-8.0));
  CHECK(full_right.spoiler_demand_deg == Approx(-45.0));

  const PilotDemands beyond = lateral(1.4);  // clamped to full stick
  CHECK(beyond.aileron_demand_deg == Approx(8.0));
}

TEST_CASE("roll gearing is quadratic inside the detent and odd", "[fcs][gearing]") {
  const PilotDemands quarter = lateral(0.25);
  CHECK(quarter.roll_rate_demand_degps == Approx(40.0));  // 640 / 16
  CHECK(quarter.aileron_demand_deg == Approx(1.0));
  CHECK(quarter.spoiler_demand_deg == Approx(11.25));  // 180 / 16
  // Doubling the stick inside the detent quadruples rate and spoiler demand.
  CHECK(lateral(0.4).roll_rate_demand_degps == Approx(4.0 * lateral(0.2).roll_rate_demand_degps));
  CHECK(lateral(0.4).spoiler_demand_deg == Approx(4.0 * lateral(0.2).spoiler_demand_deg));

  const PilotDemands left = lateral(0.3);
  const PilotDemands right = lateral(-0.3);
  CHECK(right.roll_rate_demand_degps == Approx(-left.roll_rate_demand_degps));
  CHECK(right.aileron_demand_deg == Approx(-left.aileron_demand_deg));
  CHECK(right.spoiler_demand_deg == Approx(-left.spoiler_demand_deg));
  CHECK(left.roll_rate_demand_degps == Approx(57.6));  // 640 * 0.09

  const PilotDemands outer = lateral(0.75);
  CHECK(outer.aileron_demand_deg == Approx(5.0));  // 12 * 0.75 - 4
  CHECK(lateral(-0.75).aileron_demand_deg == Approx(-5.0));
}

TEST_CASE("roll gearing is continuous at the detent", "[fcs][gearing]") {
  constexpr double kEps = 1e-9;
  for (const double side : {1.0, -1.0}) {
    const PilotDemands below = lateral(side * (0.5 - kEps));
    const PilotDemands above = lateral(side * (0.5 + kEps));
    CHECK(above.roll_rate_demand_degps == Approx(below.roll_rate_demand_degps).margin(1e-6));
    CHECK(above.aileron_demand_deg == Approx(below.aileron_demand_deg).margin(1e-6));
    CHECK(above.spoiler_demand_deg == Approx(below.spoiler_demand_deg).margin(1e-6));
  }
}

TEST_CASE("spoilers are demanded only forward of 45 deg sweep", "[fcs][gearing]") {
  CHECK(lateral(1.0, 16.0).spoiler_demand_deg == Approx(45.0));
  CHECK(lateral(1.0, 44.9).spoiler_demand_deg == Approx(45.0));
  CHECK(lateral(1.0, 45.0).spoiler_demand_deg == 0.0);
  CHECK(lateral(-0.3, 54.0).spoiler_demand_deg == 0.0);
  CHECK(lateral(1.0, 72.5).spoiler_demand_deg == 0.0);
  // The rest of the lateral gearing does not depend on sweep.
  CHECK(lateral(1.0, 72.5).roll_rate_demand_degps == Approx(160.0));
  CHECK(lateral(1.0, 72.5).aileron_demand_deg == Approx(8.0));

  // Through the state equations: the spoiler actuator is not driven at 54 deg.
  PilotInputs u;
  u.stick_lat = 1.0;
  FcsState x;
  x.x51 = u.throttle_lever;
  CHECK(fcs_derivatives(x, u, FcsSensors{}, swept(54.0)).x50 == 0.0);
  CHECK(fcs_derivatives(x, u, FcsSensors{}, swept(26.0)).x50 == Approx(45.0));
}

TEST_CASE("rudder pedal gearing C9", "[fcs][gearing]") {
  PilotInputs u;
  u.pedal = 1.0;
  CHECK(gearing(u, FcsConfig{}).rudder_demand_deg == Approx(11.25));
  u.pedal = -0.4;
  CHECK(gearing(u, FcsConfig{}).rudder_demand_deg == Approx(-4.5));
}

TEST_CASE("gearing of clamped inputs is gearing of the raw inputs", "[fcs][gearing]") {
  // fcs_signals clamps once and gears the clamped inputs: clamping again
  // (gearing) must change nothing, inside the travel or beyond it.
  const PilotInputs cases[] = {{20.0, -3.0, 1.7, -4.0}, {0.0, 0.9, -1.2, 1.5},
                               {7.0, -0.3, 0.04, 0.2},  {3.0, 0.1, -0.6, -0.9},
                               {1.0, 0.64, -1.0, 1.0},  {15.0, -1.0, 0.2, -1.0}};
  for (const PilotInputs& u : cases) {
    for (const double sweep_deg : {16.0, 26.0, 54.0}) {
      const PilotDemands once = gearing_of_clamped(clamp_pilot_inputs(u), swept(sweep_deg));
      const PilotDemands twice = gearing(u, swept(sweep_deg));
      CHECK(once.pitch_rate_demand_degps == twice.pitch_rate_demand_degps);
      CHECK(once.elevator_demand_deg == twice.elevator_demand_deg);
      CHECK(once.roll_rate_demand_degps == twice.roll_rate_demand_degps);
      CHECK(once.aileron_demand_deg == twice.aileron_demand_deg);
      CHECK(once.spoiler_demand_deg == twice.spoiler_demand_deg);
      CHECK(once.rudder_demand_deg == twice.rudder_demand_deg);
    }
  }
}

}  // namespace f111
