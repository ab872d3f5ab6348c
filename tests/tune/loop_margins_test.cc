// The loops' linearised margins (loop_margins.h; docs/tuning.md, "Margins"),
// cross-checked against the closed loop's eigenvalues and against a flown
// limit cycle.

#include "f111/tune/loop_margins.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "f111/aircraft/linearize.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/gain_schedule.h"
#include "f111/manoeuvre/specs.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {

namespace {

using Gains = std::array<double, kScheduledGainCount>;

// H16 of the judge's held-out conditions (tools/gain_evaluation.py):
// Λ55, M0.55, 6000 ft, 28.5 t.
constexpr double kSweep_deg = 55.0;
constexpr double kMach = 0.55;
constexpr double kAltitude_ft = 6000.0;
constexpr double kMass_kg = 28500.0;
constexpr double kBank_deg = 60.0;

// The gains the first tuned schedule (session 7) interpolated at H16, whose
// held 60° bank limit-cycled by ±6° (docs/tuning.md): bank, airspeed and
// altitude; Table 6's for α and γ.
constexpr std::array<double, 3> kLimitCyclingBank = {-0.038495, -0.000780, -0.015508};
constexpr std::array<double, 3> kLimitCyclingVelocity = {3.790597, 0.459528, 0.000100};
constexpr std::array<double, 3> kLimitCyclingAltitude = {-0.004066, -0.030186, 0.007919};

Gains table6_at(const TrimSummary& trim, double sweep_deg, double mach, double altitude_ft) {
  GainScheduleInputs inputs;
  inputs.condition = {sweep_deg, mach, altitude_ft, trim.outputs.dynamic_pressure_Pa};
  inputs.mass_kg = trim.state.airframe.mass_kg;
  const ControllerGains g = evaluate_gain_schedule(report_gain_schedule(), inputs);
  Gains out{};
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    out[i] = scheduled_gain(g, i);
  }
  return out;
}

void set_loop(Gains& g, TunedLoop loop, const std::array<double, 3>& values) {
  const auto indices = tuned_gain_indices(loop);
  for (std::size_t k = 0; k < 3; ++k) {
    g[indices[k]] = values[k];
  }
}

TrimSummary trim_at(const AircraftModel& model, double mass_kg, double mach, double altitude_ft,
                    double bank_deg) {
  TrimCondition c;
  c.mass_kg = mass_kg;
  c.mach = mach;
  c.altitude_ft = altitude_ft;
  if (bank_deg != 0.0) {
    c.bank_rad = deg_to_rad(bank_deg);
  }
  const TrimSummary t = trim(model, c);
  REQUIRE(t.converged());
  return t;
}

struct HeldBank {
  double std_deg = 0.0;
  double frequency_radps = 0.0;  // from the mean-crossings of φ
};

// A 60° level turn by bank angle flown with the nine loop gains as
// overrides (the tuned schedules' structure), φ over 10 s of a 25 s hold
// that starts after an 11 s roll-in and settling.
HeldBank fly_held_bank(const std::shared_ptr<const AircraftModel>& model, const TrimSummary& trim,
                       const Gains& g) {
  FlightOptions options = report_flight_options();
  auto schedule = std::make_shared<GainSchedule>(report_gain_schedule());
  schedule->structure = TuneOptions{}.structure;
  options.gain_schedule = schedule;
  const auto at = [&](TunedLoop loop, std::size_t k) { return g[tuned_gain_indices(loop)[k]]; };
  options.gain_overrides.bank = {at(TunedLoop::kBank, 0), at(TunedLoop::kBank, 1),
                                 at(TunedLoop::kBank, 2), false};
  options.gain_overrides.velocity.proportional_per_mps = at(TunedLoop::kVelocity, 0);
  options.gain_overrides.velocity.integral_per_m = at(TunedLoop::kVelocity, 1);
  options.gain_overrides.velocity.derivative_per_mps2 = at(TunedLoop::kVelocity, 2);
  options.gain_overrides.altitude.proportional_per_m = at(TunedLoop::kAltitude, 0);
  options.gain_overrides.altitude.derivative_per_mps = at(TunedLoop::kAltitude, 1);
  options.gain_overrides.altitude.climb_angle_per_deg = at(TunedLoop::kAltitude, 2);
  Flight flight(model, trim, options);
  LevelTurnSpec spec;
  spec.termination = TurnTermination::kDuration;
  spec.bank_duration_s = 25.0;
  spec.specification = TurnSpecification::kBankAngle;
  spec.bank_deg = kBank_deg;
  spec.delay_s = 1.0;
  spec.duration_s = 35.0;
  REQUIRE(flight.command(spec, false) == FlightStatus::kFlying);
  std::vector<double> t, phi;
  while (flight.step() == FlightStatus::kFlying && flight.time_s() < 22.0) {
    if (flight.time_s() >= 12.0) {
      t.push_back(flight.time_s());
      phi.push_back(rad_to_deg(flight.state().airframe.phi_rad));
    }
  }
  REQUIRE(phi.size() > 100);
  const double mean =
      std::accumulate(phi.begin(), phi.end(), 0.0) / static_cast<double>(phi.size());
  HeldBank h;
  double sum = 0.0;
  std::vector<double> crossings;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    sum += (phi[i] - mean) * (phi[i] - mean);
    if (i > 0 && (phi[i - 1] < mean) != (phi[i] < mean)) {
      crossings.push_back(t[i]);
    }
  }
  h.std_deg = std::sqrt(sum / static_cast<double>(phi.size()));
  if (crossings.size() >= 3) {
    const double half_periods = static_cast<double>(crossings.size() - 1);
    h.frequency_radps = std::numbers::pi * half_periods / (crossings.back() - crossings.front());
  }
  return h;
}

}  // namespace

TEST_CASE("margin options are checked with the reason", "[tune][margins]") {
  MarginOptions o;
  std::string why;
  CHECK(o.IsValid(&why));
  o.stick_lat_amplitudes = {0.1, 0.0};
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why.find("stick_lat_amplitudes") != std::string::npos);
  o = MarginOptions{};
  o.frequencies = 3;
  CHECK_FALSE(o.IsValid(&why));
  const AircraftModel model = test::make_model("windtunnel", 26.0);
  TrimSummary not_trimmed;
  CHECK_THROWS_AS(loop_plant(model, not_trimmed), InputError);
}

TEST_CASE("a linear control's describing function is its linearised input column",
          "[tune][margins]") {
  // The lever and the longitudinal stick reach the model through linear
  // laws (C1, C2, the engine lag C46): their describing-function columns
  // must be linearize()'s B columns, whatever the amplitude.
  const AircraftModel model = test::make_model("windtunnel", 26.0);
  const TrimSummary trim = test::trimmed(model, 30000.0, 0.7, 10000.0);
  MarginOptions o;
  o.stick_lat_amplitudes = {0.01};
  const LoopPlant plant = loop_plant(model, trim, o);
  const LinearModel linear = linearize(model, trim.state, trim.inputs);
  const Eigen::VectorXd lever = plant.b.front().col(1);
  const Eigen::VectorXd stick_lon = plant.b.front().col(2);
  CHECK((lever - linear.b.col(3)).norm() <= 1e-4 * linear.b.col(3).norm());
  CHECK((stick_lon - linear.b.col(0)).norm() <= 1e-4 * linear.b.col(0).norm());
}

TEST_CASE("a loop's gain margin is where its closed loop loses stability", "[tune][margins]") {
  // Two algorithms: the Nyquist crossing of the broken bank loop, and the
  // eigenvalues of the closed loop with the bank gains scaled past it.
  const AircraftModel model = test::make_model("windtunnel", 26.0);
  const TrimSummary trim = test::trimmed(model, 30000.0, 0.75, 400.0);
  MarginOptions o;
  o.stick_lat_amplitudes = {0.5};
  const LoopPlant plant = loop_plant(model, trim, o);
  const Gains table6 = table6_at(trim, 26.0, 0.75, 400.0);
  const MarginAnalysis nominal = loop_margins(plant, table6);
  REQUIRE(nominal.stable);
  const LoopMargin bank = nominal.worst(TunedLoop::kBank);
  INFO("Table 6 bank loop at half stick: GM " << bank.gain_margin_db << " dB at "
                                              << bank.phase_crossover_radps << " rad/s");
  REQUIRE(std::isfinite(bank.gain_margin_db));
  CHECK(bank.gain_margin_db > 3.0);
  const auto scaled = [&](double factor) {
    Gains g = table6;
    for (const std::size_t i : tuned_gain_indices(TunedLoop::kBank)) {
      g[i] *= factor;
    }
    return loop_margins(plant, g);
  };
  const double critical = std::pow(10.0, bank.gain_margin_db / 20.0);
  CHECK(scaled(0.95 * critical).stable);
  CHECK_FALSE(scaled(1.05 * critical).stable);
  // At the critical gain the margin itself is gone.
  CHECK(scaled(critical).worst(TunedLoop::kBank).gain_margin_db < 0.2);
}

TEST_CASE("the describing function predicts the held bank's limit cycle", "[tune][margins]") {
  // H16's 60° hold limit-cycled with the first tuned schedule's gains
  // (issue 26): the margins about the steady 60° turn, taken over the
  // lateral stick's amplitudes, must show the loop at the edge at the
  // frequency the flight oscillates at; with the bank gains halved the
  // margin is back and the flown hold is steady.
  const auto model =
      std::make_shared<const AircraftModel>(test::make_model("windtunnel", kSweep_deg));
  const TrimSummary level = trim_at(*model, kMass_kg, kMach, kAltitude_ft, 0.0);
  const TrimSummary turn = trim_at(*model, kMass_kg, kMach, kAltitude_ft, kBank_deg);
  Gains g = table6_at(level, kSweep_deg, kMach, kAltitude_ft);
  set_loop(g, TunedLoop::kBank, kLimitCyclingBank);
  set_loop(g, TunedLoop::kVelocity, kLimitCyclingVelocity);
  set_loop(g, TunedLoop::kAltitude, kLimitCyclingAltitude);
  const LoopPlant plant = loop_plant(*model, turn);

  const LoopMargin edge = loop_margins(plant, g).worst(TunedLoop::kBank);
  const HeldBank cycling = fly_held_bank(model, level, g);
  INFO("predicted: GM " << edge.gain_margin_db << " dB at " << edge.phase_crossover_radps
                        << " rad/s, stick amplitude " << edge.stick_lat_amplitude
                        << "; flown: φ std " << cycling.std_deg << " deg at "
                        << cycling.frequency_radps << " rad/s");
  CHECK(cycling.std_deg > 2.0);
  CHECK(edge.gain_margin_db < 1.0);
  CHECK(edge.stick_lat_amplitude >= 0.3);  // reached only by a large stick swing
  CHECK(cycling.frequency_radps == Approx(edge.phase_crossover_radps).epsilon(0.2));

  std::array<double, 3> halved = kLimitCyclingBank;
  for (double& k : halved) {
    k *= 0.5;
  }
  set_loop(g, TunedLoop::kBank, halved);
  const LoopMargin kept = loop_margins(plant, g).worst(TunedLoop::kBank);
  const HeldBank steady = fly_held_bank(model, level, g);
  INFO("halved bank gains: GM " << kept.gain_margin_db << " dB; flown φ std " << steady.std_deg);
  CHECK(kept.gain_margin_db > 4.0);
  CHECK(steady.std_deg < 0.5);
}

}  // namespace f111
