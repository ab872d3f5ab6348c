// The steppable Flight: a host's loop against fly(), manoeuvres on
// command, bumpless switches, holds of unflown axes, outcomes as statuses,
// snapshots, and the simulation-rate floor.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstring>
#include <memory>
#include <vector>

#include "f111/aircraft/linearize.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

std::shared_ptr<const AircraftModel> appendix_e_model(bool burn_fuel = true) {
  AircraftConfig config;
  config.sweep_deg = 26.0;
  config.burn_fuel = burn_fuel;
  return std::make_shared<const AircraftModel>(test::shipped_database("windtunnel"), config);
}

TrimSummary appendix_e_trim(const AircraftModel& model) {
  return test::trimmed(model, 30000.0, 0.7, 400.0);
}

LevelTurnSpec three_g_turn() {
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

AltitudeChangeSpec climb_2000_ft() {
  AltitudeChangeSpec climb;
  climb.altitude_change_ft = 2000.0;
  climb.normal_accel_max_g = 4.0;
  climb.normal_accel_min_g = 0.0;
  climb.throttle.mode = ThrottleMode::kConstantSpeed;
  climb.delay_s = 0.0;
  climb.duration_s = 40.0;
  return climb;
}

class Collect : public FlightObserver {
 public:
  void on_sample(const Sample& sample) override { samples.push_back(sample); }
  void on_manoeuvre_end(const ManoeuvreRecord& record) override { ends.push_back(record); }
  std::vector<Sample> samples;
  std::vector<ManoeuvreRecord> ends;
};

bool same_bits(const AircraftState& a, const AircraftState& b) {
  const AircraftStateVector va = pack(a);
  const AircraftStateVector vb = pack(b);
  for (Eigen::Index i = 0; i < va.size(); ++i) {
    if (std::memcmp(&va[i], &vb[i], sizeof(double)) != 0) return false;
  }
  return true;
}

TEST_CASE("a host's loop over Flight reproduces fly() bit for bit") {
  FlightPlan plan;
  plan.database = test::shipped_database("windtunnel");
  plan.aircraft.sweep_deg = 26.0;
  plan.trim.mass_kg = 30000.0;
  plan.trim.mach = 0.7;
  plan.trim.altitude_ft = 400.0;
  plan.options.output_rate_hz = 10.0;
  plan.manoeuvres.push_back(make_manoeuvre(three_g_turn()));
  plan.manoeuvres.push_back(make_manoeuvre(climb_2000_ft()));
  Collect by_fly;
  const FlightSummary summary = fly(plan, by_fly);
  REQUIRE(summary.ok());

  const auto model = std::make_shared<const AircraftModel>(plan.database, plan.aircraft);
  Flight flight(model, trim(*model, plan.trim), plan.options);
  Collect by_host;
  flight.set_observer(&by_host);
  for (const ManoeuvreSpec& spec :
       {ManoeuvreSpec(three_g_turn()), ManoeuvreSpec(climb_2000_ft())}) {
    REQUIRE(flight.command(spec, /*bumpless=*/false) == FlightStatus::kFlying);
    while (!flight.done()) REQUIRE(flight.step() == FlightStatus::kFlying);
  }
  flight.publish_sample();
  REQUIRE(by_host.samples.size() == by_fly.samples.size());
  for (std::size_t i = 0; i < by_fly.samples.size(); ++i) {
    INFO("sample " << i);
    REQUIRE(by_host.samples[i].time_s == by_fly.samples[i].time_s);
    REQUIRE(same_bits(by_host.samples[i].state, by_fly.samples[i].state));
    REQUIRE(by_host.samples[i].inputs.stick_lon == by_fly.samples[i].inputs.stick_lon);
  }
  CHECK(flight.steps() == summary.steps);
}

// Largest change of one control between consecutive steps.
double largest_step_change(const std::vector<PilotInputs>& history, std::size_t from,
                           std::size_t to, double PilotInputs::*control) {
  double largest = 0.0;
  for (std::size_t i = from + 1; i < to; ++i) {
    largest = std::max(largest, std::abs(history[i].*control - history[i - 1].*control));
  }
  return largest;
}

// A 3 g turn aborted at 10 s into a climb; the stick of every step.
std::vector<PilotInputs> switch_history(bool bumpless, std::size_t* switch_step) {
  const auto model = appendix_e_model();
  Flight flight(model, appendix_e_trim(*model));
  std::vector<PilotInputs> history;
  flight.command(three_g_turn());
  while (flight.time_s() < 10.0 - 1e-9) {
    REQUIRE(flight.step() == FlightStatus::kFlying);
    history.push_back(flight.inputs());
  }
  *switch_step = history.size();
  flight.command(climb_2000_ft(), bumpless);
  for (int k = 0; k < 300; ++k) {
    REQUIRE(flight.step() == FlightStatus::kFlying);
    history.push_back(flight.inputs());
  }
  return history;
}

TEST_CASE("a commanded switch is bumpless: the stick moves no more than in an ordinary step") {
  std::size_t at = 0;
  const std::vector<PilotInputs> bumpless = switch_history(true, &at);
  // Ordinary steps: the second before the switch, in the steady turn.
  const double ordinary = largest_step_change(bumpless, at - 60, at, &PilotInputs::stick_lon);
  const double across = std::abs(bumpless[at].stick_lon - bumpless[at - 1].stick_lon);
  INFO("ordinary " << ordinary << ", across the switch " << across);
  CHECK(across <= ordinary);
  CHECK(largest_step_change(bumpless, at, at + 300, &PilotInputs::stick_lon) <=
        std::max(ordinary, 0.02));
  CHECK(std::abs(bumpless[at].throttle_lever - bumpless[at - 1].throttle_lever) <=
        largest_step_change(bumpless, at - 60, at, &PilotInputs::throttle_lever) + 1e-12);

  // The report's start (no transfer) jumps: what the transfer removes.
  const std::vector<PilotInputs> jump = switch_history(false, &at);
  const double jump_across = std::abs(jump[at].stick_lon - jump[at - 1].stick_lon);
  INFO("without the transfer " << jump_across);
  CHECK(jump_across > 5.0 * ordinary);
}

TEST_CASE("axes a manoeuvre does not fly: held controls (report) or held wings and speed") {
  const auto model = appendix_e_model();
  const TrimSummary trimmed = appendix_e_trim(*model);
  PullUpSpec pullup;
  pullup.throttle.mode = ThrottleMode::kConstantThrottle;
  pullup.specification = PitchSpecification::kAlphaChange;
  pullup.alpha_change_deg = 2.0;
  pullup.alpha_rate_degps = 2.0;
  pullup.hold_s = 2.0;
  pullup.delay_s = 1.0;
  pullup.duration_s = 20.0;
  struct Outcome {
    AirframeState end;
    double start_lever = 0.0;
    double end_lever = 0.0;
  };
  auto fly_turn_then_pullup = [&](UnflownAxes policy) {
    FlightOptions options;
    options.unflown_axes = policy;
    Flight flight(model, trimmed, options);
    flight.command(three_g_turn());
    REQUIRE(flight.advance_to(8.0) == FlightStatus::kFlying);
    REQUIRE(std::abs(rad_to_deg(flight.state().airframe.phi_rad)) > 60.0);
    Outcome outcome;
    outcome.start_lever = flight.inputs().throttle_lever;
    flight.command(pullup);
    REQUIRE(flight.advance_to(28.0) == FlightStatus::kFlying);
    outcome.end = flight.state().airframe;
    outcome.end_lever = flight.inputs().throttle_lever;
    return outcome;
  };
  const Outcome held = fly_turn_then_pullup(UnflownAxes::kHeldControls);
  const Outcome levelled = fly_turn_then_pullup(UnflownAxes::kHoldWingsAndSpeed);
  INFO("bank after 20 s: held controls "
       << rad_to_deg(held.end.phi_rad) << " deg, wings held " << rad_to_deg(levelled.end.phi_rad)
       << " deg; lever " << held.start_lever << " -> " << held.end_lever << " held, "
       << levelled.start_lever << " -> " << levelled.end_lever << " speed held");
  CHECK(std::abs(rad_to_deg(levelled.end.phi_rad)) < 2.0);
  CHECK(std::abs(rad_to_deg(held.end.phi_rad)) > 10.0);
  // The pull-up holds its lever (constant_throttle). The report's held
  // controls leave it there; held speed has the velocity controller open it
  // as the wings-level climb bleeds speed.
  CHECK(held.end_lever == held.start_lever);
  CHECK(levelled.end_lever > levelled.start_lever + 5.0);
}

TEST_CASE("a climb commanded out of a 3 g turn rolls out by default (issue 28)") {
  // The issue: a host commands a climb out of a banked turn with default
  // FlightOptions. The climb flies the stick's pitch axis and the lever;
  // the lateral stick is not its to fly.
  const auto model = appendix_e_model();
  const TrimSummary trimmed = appendix_e_trim(*model);
  struct Outcome {
    FlightStatus status = FlightStatus::kFlying;
    double bank_at_switch_deg = 0.0;
    double switch_time_s = 0.0;
    double end_time_s = 0.0;
    AirframeState end;
  };
  auto turn_then_climb = [&](const FlightOptions& options) {
    Flight flight(model, trimmed, options);
    flight.command(three_g_turn());
    REQUIRE(flight.advance_to(8.0) == FlightStatus::kFlying);
    Outcome outcome;
    outcome.bank_at_switch_deg = rad_to_deg(flight.state().airframe.phi_rad);
    outcome.switch_time_s = flight.time_s();
    flight.command(climb_2000_ft());
    while (!flight.done() && flight.step() == FlightStatus::kFlying) {
    }
    outcome.status = flight.status();
    outcome.end_time_s = flight.time_s();
    outcome.end = flight.state().airframe;
    return outcome;
  };
  const Outcome by_default = turn_then_climb(FlightOptions{});
  const Outcome report = turn_then_climb(report_flight_options());
  INFO("switch at " << by_default.bank_at_switch_deg
                    << " deg of bank; default: " << to_string(by_default.status) << " at "
                    << by_default.end_time_s << " s, bank " << rad_to_deg(by_default.end.phi_rad)
                    << " deg, h " << m_to_ft(by_default.end.altitude_m) << " ft; held controls: "
                    << to_string(report.status) << " at " << report.end_time_s << " s");
  CHECK(by_default.bank_at_switch_deg > 65.0);
  // Default: wings level, the 2000 ft gained, still flying.
  CHECK(by_default.status == FlightStatus::kFlying);
  CHECK(std::abs(rad_to_deg(by_default.end.phi_rad)) < 2.0);
  CHECK(m_to_ft(by_default.end.altitude_m) == Approx(2400.0).margin(100.0));
  // The report's held controls keep the turn's lateral stick: the climb
  // is flown in a spiral into the ground, which is why hosts do not get it
  // unless they ask.
  CHECK(report.status == FlightStatus::kGroundContact);
  CHECK(report.end_time_s < report.switch_time_s + climb_2000_ft().duration_s);
}

TEST_CASE("the default holds start when the pilot lets go: until then the flight is its state") {
  const auto model = appendix_e_model();
  const TrimSummary trimmed = appendix_e_trim(*model);
  Flight flown(model, trimmed);  // default options: hold wings and speed
  CHECK(flown.holds_at_rest());
  // A turn, then the pilot takes over from it.
  flown.command(three_g_turn());
  REQUIRE(flown.advance_to(2.0) == FlightStatus::kFlying);
  CHECK_FALSE(flown.holds_at_rest());
  PilotInputs roll = flown.inputs();
  roll.stick_lat += 0.15;
  for (int k = 0; k < 60; ++k) REQUIRE(flown.step(roll) == FlightStatus::kFlying);
  CHECK(flown.holds_at_rest());
  REQUIRE(std::abs(rad_to_deg(flown.state().airframe.phi_rad)) > 5.0);
  // A flight started afresh at that state, controls and time is the same
  // flight from here on, holds included.
  Flight restarted(model, flown.state(), flown.inputs());
  restarted.reset(flown.state(), flown.inputs(), flown.time_s());
  for (int k = 0; k < 1200; ++k) {
    REQUIRE(flown.step() == FlightStatus::kFlying);
    REQUIRE(restarted.step() == FlightStatus::kFlying);
  }
  CHECK_FALSE(flown.holds_at_rest());
  CHECK(same_bits(flown.state(), restarted.state()));
  // And the holds level the wings the pilot left banked.
  CHECK(std::abs(rad_to_deg(flown.state().airframe.phi_rad)) < 2.0);
  CHECK(report_flight_options().unflown_axes == UnflownAxes::kHeldControls);
  CHECK(Flight(model, trimmed, report_flight_options()).holds_at_rest());
}

TEST_CASE("hitting the ground is a status with time, position and sink rate") {
  const auto model = appendix_e_model();
  Flight flight(model, appendix_e_trim(*model));
  PilotInputs push = flight.inputs();
  push.stick_lon = 0.1;  // forward from 400 ft
  FlightStatus status = FlightStatus::kFlying;
  for (int k = 0; k < 60 * 30 && status == FlightStatus::kFlying; ++k) {
    status = flight.step(push);
  }
  INFO(to_string(status) << ": " << (flight.failure() ? flight.failure()->reason : ""));
  REQUIRE(status == FlightStatus::kGroundContact);
  REQUIRE(flight.failure());
  INFO(flight.failure()->reason);
  CHECK_THAT(flight.failure()->reason, Catch::Contains("ground contact at t = "));
  CHECK_THAT(flight.failure()->reason, Catch::Contains("sink rate"));
  CHECK(flight.state().airframe.altitude_m > 0.0);  // the last good state
  // A failure latches: further steps change nothing.
  const double t = flight.time_s();
  CHECK(flight.step() == FlightStatus::kGroundContact);
  CHECK(flight.step(push) == FlightStatus::kGroundContact);
  CHECK(flight.time_s() == t);
  // A reset starts again.
  flight.reset(appendix_e_trim(*model).state, appendix_e_trim(*model).inputs);
  CHECK(flight.status() == FlightStatus::kFlying);
  CHECK(flight.step() == FlightStatus::kFlying);
}

TEST_CASE("fuel burns down to the empty mass and ends the flight there") {
  const auto model = appendix_e_model();
  const TrimSummary trimmed = appendix_e_trim(*model);
  const double empty_kg = model->full_database().empty_mass_kg();
  CHECK(empty_kg == 22300.0);  // the shipped mass properties' metadata
  AircraftState state = trimmed.state;
  state.airframe.mass_kg = empty_kg + 0.5;
  Flight flight(model, state, trimmed.inputs);
  FlightStatus status = FlightStatus::kFlying;
  for (int k = 0; k < 60 * 10 && status == FlightStatus::kFlying; ++k) {
    status = flight.step();
  }
  REQUIRE(status == FlightStatus::kFuelExhausted);
  CHECK_THAT(flight.failure()->reason, Catch::Contains("empty mass 22300 kg"));
  CHECK(flight.state().airframe.mass_kg > empty_kg);
}

TEST_CASE("a snapshot restores the whole flight: the branch is bit-identical") {
  const auto model = appendix_e_model();
  Flight flight(model, appendix_e_trim(*model));
  flight.command(three_g_turn());
  flight.advance_to(5.0);
  const FlightSnapshot at_5s = flight.get_state();
  CHECK(at_5s.time_s() == flight.time_s());
  flight.advance_to(12.0);
  const AircraftState first = flight.state();
  const PilotInputs first_inputs = flight.inputs();

  flight.set_state(at_5s);
  CHECK(flight.time_s() == at_5s.time_s());
  flight.advance_to(12.0);
  CHECK(same_bits(flight.state(), first));
  CHECK(flight.inputs().stick_lat == first_inputs.stick_lat);

  // A snapshot of another model is refused.
  const auto other = appendix_e_model(false);
  Flight stranger(other, appendix_e_trim(*other));
  CHECK_THROWS_AS(stranger.set_state(at_5s), InputError);
}

class RejectingStart : public Manoeuvre {
 public:
  std::string type() const override { return "rejecting"; }
  double duration_s() const override { return duration_s_; }
  void start(const ManoeuvreStart&) override {
    throw InputError({"manoeuvre rejecting", "altitude_max_ft", "18000", "above the start", ""});
  }
  ManoeuvreCommand step(const ManoeuvreContext&) override { return {}; }
  ManoeuvreAxes flown_axes() const override { return {}; }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<RejectingStart>(*this);
  }
  double duration_s_ = 10.0;
};

TEST_CASE("a manoeuvre that cannot start, or cannot be counted, ends the flight as a status") {
  const auto model = appendix_e_model();
  Flight flight(model, appendix_e_trim(*model));
  flight.advance_to(1.0);
  CHECK(flight.command(std::make_unique<RejectingStart>()) == FlightStatus::kManoeuvreRejected);
  CHECK_THAT(flight.failure()->reason,
             Catch::Contains("manoeuvre 1 (rejecting) cannot start at t"));
  CHECK_THAT(flight.failure()->reason, Catch::Contains("altitude_max_ft"));
  CHECK(flight.failure()->manoeuvre == 1);

  Flight other(model, appendix_e_trim(*model));
  auto endless = std::make_unique<RejectingStart>();
  endless->duration_s_ = 1e18;
  CHECK(other.command(std::move(endless)) == FlightStatus::kManoeuvreRejected);
  CHECK_THAT(other.failure()->reason, Catch::Contains("duration_s = 1e+18"));
  CHECK_THROWS_AS(other.advance_to(std::nan("")), InputError);
}

TEST_CASE("the host stops a flight through its observer") {
  struct StopAt : FlightObserver {
    int polls = 0;
    bool stop_requested() override { return ++polls > 30; }
  } stop;
  const auto model = appendix_e_model();
  Flight flight(model, appendix_e_trim(*model));
  flight.set_observer(&stop);
  CHECK(flight.advance_to(10.0) == FlightStatus::kInterrupted);
  CHECK(flight.steps() == 30);
}

TEST_CASE("advance_to, done and the manoeuvre records; a flight left alone after a turn") {
  const auto model = appendix_e_model();
  LevelTurnSpec turn = three_g_turn();
  turn.termination = TurnTermination::kDuration;
  turn.heading_change_deg.reset();
  turn.bank_duration_s = 3.0;
  turn.duration_s = 6.0;  // ends before the roll-out is complete
  auto fly_alone = [&](UnflownAxes policy) {
    FlightOptions options;
    options.unflown_axes = policy;
    auto flight = std::make_unique<Flight>(model, appendix_e_trim(*model), options);
    CHECK(flight->done());
    flight->command(turn);
    CHECK_FALSE(flight->done());
    flight->advance_to(100.0);
    return flight;
  };
  // The report's held controls: the stick the roll-out left rolls the
  // aircraft on, into the ground.
  const auto held = fly_alone(UnflownAxes::kHeldControls);
  INFO(held->failure()->reason);
  CHECK(held->status() == FlightStatus::kGroundContact);
  CHECK(held->time_s() < 100.0);
  // Held wings and speed: it flies on, level.
  const auto levelled = fly_alone(UnflownAxes::kHoldWingsAndSpeed);
  REQUIRE(levelled->status() == FlightStatus::kFlying);
  CHECK(levelled->time_s() == Approx(100.0).margin(1e-9));
  CHECK(levelled->steps() == 6000);
  CHECK(std::abs(rad_to_deg(levelled->state().airframe.phi_rad)) < 1.0);
  CHECK(levelled->state().airframe.tas_mps ==
        Approx(appendix_e_trim(*model).state.airframe.tas_mps).margin(2.0));
  REQUIRE(levelled->manoeuvres().size() == 1);
  CHECK(levelled->manoeuvres()[0].ended);
  CHECK(levelled->manoeuvres()[0].end_time_s == Approx(359.0 / 60.0).epsilon(1e-12));
  CHECK(levelled->done());
}

// The smallest rate at which RK4 is stable for eigenvalue λ:
// |1 + z + z²/2 + z³/6 + z⁴/24| <= 1 with z = λ/f.
double rk4_minimum_rate_hz(std::complex<double> lambda) {
  const auto stable = [&](double rate_hz) {
    const std::complex<double> z = lambda / rate_hz;
    return std::abs(1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0) <= 1.0;
  };
  if (lambda.real() >= 0.0) return 0.0;  // not a mode that limits the step
  double low = 1.0;
  double high = 10000.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (stable(mid) ? high : low) = mid;
  }
  return high;
}

TEST_CASE("the rate floor covers the fastest mode of the model over the envelope") {
  double needed_hz = 0.0;
  std::complex<double> limiting;
  for (const double sweep : {16.0, 26.0, 45.0, 72.5}) {
    AircraftConfig config;
    config.sweep_deg = sweep;
    const auto model =
        std::make_shared<const AircraftModel>(test::shipped_database("windtunnel"), config);
    for (const auto& [mach, altitude_ft] : std::vector<std::pair<double, double>>{
             {0.4, 400.0}, {0.7, 400.0}, {0.9, 10000.0}, {1.2, 40000.0}, {0.6, 30000.0}}) {
      TrimCondition condition;
      condition.mass_kg = 30000.0;
      condition.mach = mach;
      condition.altitude_ft = altitude_ft;
      const TrimSummary t = trim(*model, condition);
      if (!t.converged()) continue;
      const LinearModel linear = linearize(*model, t.state, t.inputs);
      const Eigen::VectorXcd eigenvalues = linear.a.eigenvalues();
      for (const std::complex<double> lambda : eigenvalues) {
        const double rate_hz = rk4_minimum_rate_hz(lambda);
        if (rate_hz > needed_hz) {
          needed_hz = rate_hz;
          limiting = lambda;
        }
      }
    }
  }
  INFO("limiting eigenvalue " << limiting << " rad/s: RK4 needs " << needed_hz << " Hz");
  // The floor covers the bound with its stated 12 % margin, and the bound
  // is what refuses 50 Hz (where Appendix E's ailerons are measured 30° off).
  CHECK(needed_hz * 1.12 <= kMinSimulationRate_hz);
  CHECK(needed_hz > 50.0);
  CHECK(std::abs(limiting) == Approx(kFastestModeMagnitude_radps).epsilon(0.03));
  // For a real root the bound is |λ| / 2.785: the bisection agrees.
  CHECK(needed_hz == Approx(std::abs(limiting) / kRk4StabilityLimit).epsilon(0.01));

  FlightOptions options;
  options.simulation_rate_hz = 40.0;
  std::string why;
  CHECK_FALSE(options.IsValid(&why));
  CHECK_THAT(why, Catch::Contains("RK4"));
  options.simulation_rate_hz = kMinSimulationRate_hz;
  options.output_rate_hz = 10.0;
  CHECK(options.IsValid(&why));
  options.output_rate_hz = 1.3969838619232178e-08;
  CHECK_FALSE(options.IsValid(&why));
}

}  // namespace
}  // namespace f111
