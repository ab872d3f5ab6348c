// A host commands manoeuvres while it clocks the flight: a 90 deg level
// turn at 3 g, aborted at t = 10 s into a 2 deg pull-up, then a 1500 ft
// altitude change, with the axes each manoeuvre leaves alone held (wings
// level, speed). Checks that every switch is bumpless, the wings end level
// and the altitude change arrives within 75 ft; exits 1 if not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/aircraft_database.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"

namespace {

using namespace f111;

LevelTurnSpec turn_90_deg_at_3_g() {
  LevelTurnSpec turn;
  turn.direction = TurnDirection::kRight;
  turn.termination = TurnTermination::kHeadingChange;
  turn.heading_change_deg = 90.0;
  turn.specification = TurnSpecification::kNormalAccel;
  turn.normal_accel_g = 3.0;
  turn.delay_s = 1.0;
  turn.duration_s = 40.0;
  return turn;
}

PullUpSpec pull_up_2_deg() {
  PullUpSpec pullup;
  pullup.throttle.mode = ThrottleMode::kConstantSpeed;
  pullup.specification = PitchSpecification::kAlphaChange;
  pullup.alpha_change_deg = 2.0;
  pullup.alpha_rate_degps = 2.0;
  pullup.hold_s = 1.0;
  pullup.delay_s = 0.5;
  pullup.duration_s = 8.0;
  return pullup;
}

AltitudeChangeSpec climb_1500_ft() {
  AltitudeChangeSpec climb;
  climb.altitude_change_ft = 1500.0;
  climb.normal_accel_max_g = 3.0;
  climb.normal_accel_min_g = 0.0;
  climb.throttle.mode = ThrottleMode::kConstantSpeed;
  climb.duration_s = 100.0;
  return climb;
}

// The largest one-step change of the stick.
struct StickTrace {
  double previous = 0.0;
  double largest_step = 0.0;
  void record(double stick) {
    largest_step = std::max(largest_step, std::abs(stick - previous));
    previous = stick;
  }
};

void report(const Flight& flight, const char* what) {
  const AirframeState& a = flight.state().airframe;
  std::printf(
      "%-28s t %6.2f s  h %7.1f ft  V %6.1f m/s  bank %6.1f deg  heading %6.1f deg  "
      "stick %+.3f  %s\n",
      what, flight.time_s(), m_to_ft(a.altitude_m), a.tas_mps, rad_to_deg(a.phi_rad),
      rad_to_deg(a.psi_rad), flight.inputs().stick_lon, to_string(flight.status()));
}

}  // namespace

int fly_the_sequence(const std::filesystem::path& data_dir) {
  const auto database = std::make_shared<const AircraftDatabase>(
      AircraftDatabase::load(data_dir / "database", "windtunnel"));
  const auto model = std::make_shared<const AircraftModel>(database, AircraftConfig{});
  TrimCondition condition;
  condition.mass_kg = 30000.0;
  condition.mach = 0.7;
  condition.altitude_ft = 5000.0;
  const TrimSummary trimmed = trim(*model, condition);
  if (!trimmed.converged()) {
    std::fprintf(stderr, "trim failed: %s\n", trimmed.message.c_str());
    return 1;
  }
  FlightOptions options;
  // The default since issue 28, spelled out: the axes a commanded manoeuvre
  // does not fly are held (wings level, the speed at the switch), not left
  // at the controls the previous manoeuvre set (kHeldControls, the report's).
  options.unflown_axes = UnflownAxes::kHoldWingsAndSpeed;
  Flight flight(model, trimmed, options);
  const double start_ft = m_to_ft(flight.state().airframe.altitude_m);
  report(flight, "trim");

  StickTrace in_turn;
  in_turn.previous = flight.inputs().stick_lon;
  flight.command(turn_90_deg_at_3_g());
  while (flight.time_s() < 10.0 - 1e-9 && flight.step() == FlightStatus::kFlying) {
    in_turn.record(flight.inputs().stick_lon);
  }
  report(flight, "turn aborted");

  StickTrace after_switch;
  after_switch.previous = flight.inputs().stick_lon;
  flight.command(pull_up_2_deg());
  while (!flight.done() && flight.step() == FlightStatus::kFlying) {
    after_switch.record(flight.inputs().stick_lon);
  }
  report(flight, "pull-up flown");

  const double climb_from_ft = m_to_ft(flight.state().airframe.altitude_m);
  flight.command(climb_1500_ft());
  while (!flight.done() && flight.step() == FlightStatus::kFlying) {
    after_switch.record(flight.inputs().stick_lon);
  }
  report(flight, "climb flown");

  if (flight.status() != FlightStatus::kFlying) {
    std::fprintf(stderr, "flight ended: %s\n", flight.failure()->reason.c_str());
    return 1;
  }
  const double climbed_ft = m_to_ft(flight.state().airframe.altitude_m) - climb_from_ft;
  const double bank_deg = rad_to_deg(flight.state().airframe.phi_rad);
  std::printf(
      "started at %.0f ft; climbed %.1f ft of 1500; bank %.2f deg; largest stick step "
      "%.4f in the turn, %.4f after the switches\n",
      start_ft, climbed_ft, bank_deg, in_turn.largest_step, after_switch.largest_step);
  const bool arrived = std::abs(climbed_ft - 1500.0) < 75.0;
  const bool wings_level = std::abs(bank_deg) < 2.0;
  const bool bumpless = after_switch.largest_step <= std::max(in_turn.largest_step, 0.02);
  return arrived && wings_level && bumpless ? 0 : 1;
}

// The data folder: the one the CMake package reported (f111sim_DATA_DIR, it
// follows a moved prefix), or the first argument.
int main(int argc, char** argv) {
  try {
    return fly_the_sequence(argc > 1 ? std::filesystem::path(argv[1])
                                     : std::filesystem::path(F111SIM_DATA_DIR));
  } catch (const std::exception& error) {
    std::fprintf(stderr, "manoeuvres_on_command: %s\n", error.what());
    return 1;
  }
}
