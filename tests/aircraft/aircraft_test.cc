#include "f111/aircraft/aircraft.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <limits>

#include "f111/aircraft/state_vector.h"
#include "f111/common/units.h"
#include "f111/sim/rk4.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

using test::make_model;
using test::trimmed;

constexpr double kDt = 1.0 / 60.0;

AircraftDerivative evaluated(const AircraftModel& model, const AircraftState& state,
                             const PilotInputs& inputs) {
  AircraftScratch scratch;
  AircraftDerivative d;
  evaluate(model, state, inputs, scratch, d);
  return d;
}

TEST_CASE("pack and unpack are inverse and follow the report's order") {
  AircraftState s;
  s.airframe.alpha_rad = 0.1;
  s.airframe.altitude_m = 123.0;
  s.airframe.mass_kg = 30000.0;
  s.fcs.x15 = 2.0;
  s.fcs.x51 = 3.5;
  const AircraftStateVector v = pack(s);
  CHECK(v[0] == 0.1);
  CHECK(state_name(0) == "alpha_rad");
  CHECK(state_name(kAirframeStateCount) == "x15");
  const AircraftState back = unpack(v);
  CHECK(back.airframe.altitude_m == 123.0);
  CHECK(back.fcs.x51 == 3.5);
  CHECK(pack(back) == v);
}

struct PullUpCase {
  const char* variant;
  double mass_kg;
  double sweep_deg;
  double mach;
  double altitude_ft;
  double stick_lon;
};

// eq. 20: in a steady pull-up the pitch CAS's series-trim integrator stops
// only when the composite feedback equals the stick demand, so
// δlon = −((an − cosγ cosφ)/75)(4 + g·rd/V).
TEST_CASE("a held stick gives the normal acceleration of eq. 20") {
  const PullUpCase cases[] = {
      {"windtunnel", 30000.0, 26.0, 0.7, 400.0, -0.10},
      {"flighttest", 25000.0, 45.0, 0.8, 1000.0, -0.15},
      {"flighttest", 25000.0, 26.0, 0.6, 10000.0, -0.12},
  };
  for (const PullUpCase& c : cases) {
    const AircraftModel model = make_model(c.variant, c.sweep_deg);
    const TrimSummary trim = trimmed(model, c.mass_kg, c.mach, c.altitude_ft);
    PilotInputs inputs = trim.inputs;
    inputs.stick_lon = c.stick_lon;
    AircraftScratch scratch;
    AircraftState state = trim.state;
    for (int step = 0; step < 4 * 60; ++step) {
      state = rk4_step(model, state, inputs, kDt, scratch);
    }
    const AircraftDerivative d = evaluated(model, state, inputs);
    const double an = d.outputs.airframe.normal_accel_g;
    const double gamma = state.airframe.gammaw_rad;
    const double phi = state.airframe.phi_rad;
    const double v = state.airframe.tas_mps;
    const double predicted =
        -((an - std::cos(gamma) * std::cos(phi)) / 75.0) * (4.0 + kGravity_mps2 * kDegPerRad / v);
    std::cout << fmt::format(
        "eq. 20 at {} {:g} deg M{:.2f} {:g} ft: stick {:+.4f} held 4 s → an {:.3f} g, γ {:.1f} "
        "deg; eq. 20 stick {:+.4f} ({:+.1f} %)\n",
        c.variant, c.sweep_deg, c.mach, c.altitude_ft, c.stick_lon, an, rad_to_deg(gamma),
        predicted, 100.0 * (predicted / c.stick_lon - 1.0));
    CHECK(an > 1.5);
    CHECK(predicted == Approx(c.stick_lon).epsilon(0.05));
  }
}

double steady_roll_rate_degps(const AircraftModel& model, const TrimSummary& trim, double stick_lat,
                              double* max_spoiler_rad) {
  PilotInputs inputs = trim.inputs;
  inputs.stick_lat = stick_lat;
  AircraftScratch scratch;
  AircraftState state = trim.state;
  *max_spoiler_rad = 0.0;
  for (int step = 0; step < 90; ++step) {  // 1.5 s: about 200 deg of bank
    state = rk4_step(model, state, inputs, kDt, scratch);
    *max_spoiler_rad = std::max(*max_spoiler_rad, std::abs(surfaces(state.fcs).spoiler_rad));
  }
  return rad_to_deg(state.airframe.p_radps);
}

TEST_CASE("full lateral stick rolls near the 160 deg/s demand, spoilers only forward of 45 deg") {
  struct RollCase {
    double sweep_deg;
    double mach;
    double altitude_ft;
  };
  for (const RollCase c : {RollCase{26.0, 0.7, 400.0}, RollCase{35.0, 0.8, 5000.0},
                           RollCase{45.0, 0.8, 1000.0}, RollCase{55.0, 0.8, 10000.0}}) {
    const AircraftModel model = make_model("flighttest", c.sweep_deg);
    const TrimSummary trim = trimmed(model, 25000.0, c.mach, c.altitude_ft);
    double spoiler_rad = 0.0;
    // Positive lateral stick is left (Table C1): full left gives p < 0.
    const double left = steady_roll_rate_degps(model, trim, 1.0, &spoiler_rad);
    double spoiler_right_rad = 0.0;
    const double right = steady_roll_rate_degps(model, trim, -1.0, &spoiler_right_rad);
    std::cout << fmt::format(
        "full lateral stick at {:g} deg M{:.2f} {:g} ft: roll rate left {:.1f}, right {:.1f} "
        "deg/s; largest spoiler {:.2f} deg\n",
        c.sweep_deg, c.mach, c.altitude_ft, left, right, rad_to_deg(spoiler_rad));
    CHECK(left < 0.0);
    CHECK(right > 0.0);
    CHECK(std::abs(right) == Approx(160.0).epsilon(0.2));
    CHECK(std::abs(left + right) < 0.05 * std::abs(right));  // symmetric
    if (c.sweep_deg >= 45.0) {
      CHECK(spoiler_rad == 0.0);
      CHECK(spoiler_right_rad == 0.0);
    } else {
      CHECK(rad_to_deg(spoiler_rad) > 30.0);
    }
  }
}

// Open-loop rolls and pulls: the two position integrations (body axes
// A19–A21, air-path A28–A30) must agree in still air.
TEST_CASE("body-axis and air-path kinematics agree over 60 s of manoeuvring") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 20000.0);
  AircraftScratch scratch;
  AircraftState state = trim.state;
  double worst_xy_m = 0.0;
  double worst_h_m = 0.0;
  double max_bank_deg = 0.0;
  double max_an = 0.0;
  for (int step = 0; step < 3600; ++step) {
    const double t = step * kDt;
    PilotInputs inputs = trim.inputs;
    inputs.stick_lat = (t > 2.0 && t < 2.45) ? -0.6 : (t > 20.0 && t < 20.45 ? 0.6 : 0.0);
    inputs.stick_lon = (t > 5.0 && t < 12.0) ? -0.15 : (t > 30.0 && t < 32.0 ? 0.03 : 0.0);
    inputs.pedal = (t > 40.0 && t < 41.0) ? 0.3 : 0.0;
    state = rk4_step(model, state, inputs, kDt, scratch);
    const AirframeState& a = state.airframe;
    worst_xy_m = std::max({worst_xy_m, std::abs(a.xe_m - a.xew_m), std::abs(a.ye_m - a.yew_m)});
    worst_h_m = std::max(worst_h_m, std::abs(a.altitude_m + a.ze_m));
    max_bank_deg = std::max(max_bank_deg, std::abs(rad_to_deg(a.phi_rad)));
    max_an = std::max(max_an, evaluated(model, state, inputs).outputs.airframe.normal_accel_g);
  }
  std::cout << fmt::format(
      "kinematic consistency over 60 s (bank up to {:.0f} deg, an up to {:.2f} g): |Xe−Xew|,"
      "|Ye−Yew| ≤ {:.2e} m, |h+Ze| ≤ {:.2e} m\n",
      max_bank_deg, max_an, worst_xy_m, worst_h_m);
  CHECK(max_bank_deg > 30.0);
  CHECK(max_an > 2.0);
  CHECK(worst_xy_m < 0.5);
  CHECK(worst_h_m < 0.5);
}

TEST_CASE("fuel burns at fuel flow / 7934.4 and the mass history is consistent over 100 s") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  PilotInputs inputs = trim.inputs;
  inputs.throttle_lever = 6.0;  // minimum afterburner: fuel flow changes as the engine spools
  AircraftScratch scratch;
  AircraftState state = trim.state;
  double burnt_kg = 0.0;  // trapezoidal integral of the fuel-flow history
  double previous_flow = evaluated(model, state, inputs).outputs.propulsion.fuel_flow_lbph;
  {
    const AircraftDerivative d = evaluated(model, state, inputs);
    CHECK(d.rates.airframe.mass_kg ==
          Approx(-d.outputs.propulsion.fuel_flow_lbph / 7934.4).epsilon(1e-12));
  }
  for (int step = 0; step < 6000; ++step) {
    state = rk4_step(model, state, inputs, kDt, scratch);
    const double flow = evaluated(model, state, inputs).outputs.propulsion.fuel_flow_lbph;
    burnt_kg += 0.5 * (previous_flow + flow) / 7934.4 * kDt;
    previous_flow = flow;
  }
  const double lost_kg = trim.state.airframe.mass_kg - state.airframe.mass_kg;
  std::cout << fmt::format("fuel over 100 s: mass lost {:.3f} kg, integrated fuel flow {:.3f} kg\n",
                           lost_kg, burnt_kg);
  CHECK(lost_kg > 10.0);
  CHECK(lost_kg == Approx(burnt_kg).epsilon(1e-4));
}

TEST_CASE("the derivative is a pure function of state and inputs") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  AircraftState s = trim.state;
  s.airframe.p_radps = 0.3;
  s.airframe.beta_rad = 0.02;
  AircraftScratch warm;
  for (int i = 0; i < 10; ++i) {
    (void)derivatives(model, trim.state, trim.inputs, warm);  // move the look-up hints elsewhere
  }
  AircraftScratch cold;
  CHECK(pack(derivatives(model, s, trim.inputs, warm)) ==
        pack(derivatives(model, s, trim.inputs, cold)));
}

TEST_CASE("an RK4 step reusing the outputs at its state is bit-identical to a full one") {
  // Cross-check of two algorithms: the loop's step (first stage from the
  // evaluation after the previous step, made with the previous inputs) and
  // the plain step. Rolling stick, pedal and lever inputs, both burn settings.
  for (const bool burn_fuel : {true, false}) {
    AircraftConfig config = make_model("windtunnel", 26.0).config();
    config.burn_fuel = burn_fuel;
    const AircraftModel model(test::shipped_database("windtunnel"), config);
    const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
    AircraftScratch scratch;
    AircraftState reused = trim.state;
    AircraftState full = trim.state;
    PilotInputs inputs = trim.inputs;
    AircraftDerivative after_step;
    evaluate(model, reused, inputs, scratch, after_step);
    double max_bank_rad = 0.0;
    for (int step = 0; step < 600; ++step) {
      const double t = step * kDt;
      inputs.stick_lon = trim.inputs.stick_lon - 0.05 * std::sin(1.3 * t);
      inputs.stick_lat = 0.08 * std::sin(0.7 * t);
      inputs.pedal = 0.05 * std::cos(0.9 * t);
      inputs.throttle_lever = trim.inputs.throttle_lever + 2.0 * std::sin(0.4 * t);
      reused = rk4_step(model, reused, inputs, kDt, scratch, after_step.outputs);
      full = rk4_step(model, full, inputs, kDt, scratch);
      REQUIRE(pack(reused) == pack(full));  // exactly, every one of the 53 states
      evaluate(model, reused, inputs, scratch, after_step);
      max_bank_rad = std::max(max_bank_rad, std::abs(reused.airframe.phi_rad));
    }
    CHECK(max_bank_rad > deg_to_rad(3.0));  // the inputs did move it
  }
}

TEST_CASE("all_finite gives the verdict of std::isfinite on every packed state") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const AircraftStateVector good = pack(trimmed(model, 30000.0, 0.7, 400.0).state);
  CHECK(all_finite(unpack(good)));
  AircraftStateVector extreme = good;
  extreme[3] = std::numeric_limits<double>::max();
  extreme[40] = -std::numeric_limits<double>::denorm_min();
  CHECK(all_finite(unpack(extreme)));
  for (Eigen::Index i = 0; i < good.size(); ++i) {
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      AircraftStateVector v = good;
      v[i] = bad;
      INFO("state " << state_name(static_cast<std::size_t>(i)) << " = " << bad);
      CHECK_FALSE(all_finite(unpack(v)));
    }
  }
}

// A state away from trim, where every term of the derivative is at work.
AircraftState disturbed(const AircraftState& trim, int k) {
  AircraftState s = trim;
  s.airframe.alpha_rad += 0.01 * std::sin(0.7 * k);
  s.airframe.beta_rad = 0.02 * std::cos(1.1 * k);
  s.airframe.p_radps = 0.3 * std::sin(0.3 * k);
  s.airframe.r_radps = 0.05 * std::cos(0.5 * k);
  s.airframe.phi_rad = 0.9 * std::sin(0.2 * k);
  s.airframe.theta_rad += 0.2 * std::cos(0.4 * k);
  s.airframe.psi_rad = 0.37 * k;
  s.airframe.gammaw_rad = 0.1 * std::sin(0.6 * k);
  s.fcs.x45 = 0.01 * std::sin(0.9 * k);
  return s;
}

TEST_CASE("the rates-only evaluation (RK4's later stages) equals the full one") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  AircraftScratch scratch;
  for (int k = 0; k < 40; ++k) {
    const AircraftState s = disturbed(trim.state, k);
    REQUIRE(pack(derivatives(model, s, trim.inputs, scratch)) ==
            pack(evaluated(model, s, trim.inputs).rates));
  }
  // The step through rates-only stages against the classical RK4 over
  // full evaluations (each filling every output).
  AircraftState fast = trim.state;
  AircraftState plain = trim.state;
  PilotInputs inputs = trim.inputs;
  for (int step = 0; step < 300; ++step) {
    inputs.stick_lat = 0.1 * std::sin(0.8 * step * kDt);
    inputs.stick_lon = trim.inputs.stick_lon - 0.05 * std::sin(1.7 * step * kDt);
    fast = rk4_step(model, fast, inputs, kDt, scratch);
    auto full = [&](const AircraftState& x) { return evaluated(model, x, inputs).rates; };
    plain =
        rk4_step(plain, kDt, full, [](const AircraftState& x, double h, const AircraftState& d) {
          return add_scaled(x, h, d);
        });
    REQUIRE(pack(fast) == pack(plain));
  }
}

TEST_CASE("the FCS reads the airframe's sines and cosines, equal to its own") {
  // std::sin and std::cos called apart, so that the compiler cannot merge
  // them into the sincos the airframe's pair becomes.
  double (*volatile sin_of)(double) = static_cast<double (*)(double)>(std::sin);
  double (*volatile cos_of)(double) = static_cast<double (*)(double)>(std::cos);
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  for (int k = 0; k < 200; ++k) {
    const AircraftState s = disturbed(trim.state, k);
    const AircraftOutputs o = evaluated(model, s, trim.inputs).outputs;
    const AirframeStateTrig& t = o.airframe.trig;
    REQUIRE(t.alpha.s == sin_of(s.airframe.alpha_rad));
    REQUIRE(t.alpha.c == cos_of(s.airframe.alpha_rad));
    REQUIRE(t.phi.s == sin_of(s.airframe.phi_rad));
    REQUIRE(t.phi.c == cos_of(s.airframe.phi_rad));  // the manoeuvres' eq. 47 reads it
    REQUIRE(t.theta.c == cos_of(s.airframe.theta_rad));
    REQUIRE(t.psi.s == sin_of(s.airframe.psi_rad));
    REQUIRE(t.gammaw.c == cos_of(s.airframe.gammaw_rad));
    // The plain FCS path computes its own trigonometry from the sensors.
    FcsSensors sensors;
    sensors.tas_mps = s.airframe.tas_mps;
    sensors.alpha_rad = s.airframe.alpha_rad;
    sensors.alpha_dot_radps = o.airframe.alpha_dot_radps;
    sensors.beta_dot_radps = o.airframe.beta_dot_radps;
    sensors.p_radps = s.airframe.p_radps;
    sensors.q_radps = s.airframe.q_radps;
    sensors.r_radps = s.airframe.r_radps;
    sensors.p_dot_radps2 = o.airframe.p_dot_radps2;
    sensors.q_dot_radps2 = o.airframe.q_dot_radps2;
    sensors.r_dot_radps2 = o.airframe.r_dot_radps2;
    sensors.phi_rad = s.airframe.phi_rad;
    sensors.theta_rad = s.airframe.theta_rad;
    const FcsSignals plain = fcs_signals(s.fcs, trim.inputs, sensors, o.fcs_config);
    REQUIRE(o.fcs.lateral_acceleration_g == plain.lateral_acceleration_g);
    REQUIRE(o.fcs.rudder_demand_deg == plain.rudder_demand_deg);
  }
}

}  // namespace
}  // namespace f111
