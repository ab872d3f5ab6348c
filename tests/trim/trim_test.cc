#include "f111/trim/trim.h"

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/io/summary_json.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

using test::make_model;
using test::trimmed;

TEST_CASE("Appendix E trim: 30 000 kg, 26 deg, Mach 0.7, 400 ft, wind tunnel") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  const double alpha_deg = rad_to_deg(trim.state.airframe.alpha_rad);
  const double elevator_deg = rad_to_deg(trim.outputs.surfaces.elevator_rad);
  const double thrust_N = trim.outputs.propulsion.thrust_N;
  const double throttle = trim.inputs.throttle_lever;
  std::cout << "Appendix E trim (report → ours): alpha " << 2.35325 << " → " << alpha_deg
            << " deg, elevator 0.60120 → " << elevator_deg << " deg, thrust 40120.492 → "
            << thrust_N << " N, throttle 3.08215 → " << throttle << ", V 237.744 → "
            << trim.state.airframe.tas_mps << " m/s, " << trim.iterations << " iterations\n"
            << trim.BriefReport();
  // Calibration tolerances of the database issue.
  CHECK(alpha_deg == Approx(2.35325).margin(0.1));
  CHECK(elevator_deg == Approx(0.60120).margin(0.2));
  CHECK(thrust_N == Approx(40120.492).epsilon(0.03));
  CHECK(throttle == Approx(3.08215).margin(0.1));
  CHECK(trim.state.airframe.tas_mps == Approx(237.74).margin(0.01));
  // Neutral stick, θ = α, wings level, and every state at rest.
  CHECK(std::abs(trim.inputs.stick_lon) < 1e-4);
  CHECK(trim.state.airframe.theta_rad == trim.state.airframe.alpha_rad);
  CHECK(trim.max_equilibrium_residual < 1e-8);
  CHECK(std::abs(trim.alpha_dot_residual_radps) < 1e-10);
  CHECK(std::abs(trim.tas_dot_residual_mps2) < 1e-10);
  CHECK(std::abs(trim.q_dot_residual_radps2) < 1e-10);
  // In level flight a_n = cos θ (A34), not 1.
  CHECK(trim.outputs.airframe.normal_accel_g ==
        Approx(std::cos(trim.state.airframe.theta_rad)).epsilon(1e-9));
  // C19 at rest with u6 = 0: the series trim carries the whole elevator.
  CHECK(64.8 * trim.state.fcs.x23 == Approx(20.0 * trim.state.fcs.x24).epsilon(1e-12));
}

TEST_CASE("the trim JSON carries the documented keys") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimSummary trim = trimmed(model, 30000.0, 0.7, 400.0);
  const nlohmann::json j = to_json(trim);
  for (const char* key : {"converged", "iterations", "alpha_deg", "beta_deg", "elevator_deg",
                          "thrust_N", "throttle", "tas_mps", "mach", "altitude_ft", "theta_deg",
                          "stick_lon", "mass_kg", "sweep_deg", "max_residual"}) {
    INFO(key);
    CHECK(j.contains(key));
  }
  CHECK(j["converged"] == true);
  CHECK(j["alpha_deg"].get<double>() == Approx(rad_to_deg(trim.state.airframe.alpha_rad)));
}

struct Condition {
  const char* variant;
  double mass_kg;
  double sweep_deg;
  double mach;
  double altitude_ft;
};

double drift_ft_after_60s(const AircraftModel& model, const TrimSummary& trim, double altitude_ft,
                          double* worst_v_mps) {
  AircraftScratch scratch;
  AircraftState state = trim.state;
  constexpr double kDt = 1.0 / 60.0;
  double worst_h_ft = 0.0;
  *worst_v_mps = 0.0;
  for (int step = 0; step < 3600; ++step) {
    state = rk4_step(model, state, trim.inputs, kDt, scratch);
    worst_h_ft = std::max(worst_h_ft, std::abs(m_to_ft(state.airframe.altitude_m) - altitude_ft));
    *worst_v_mps =
        std::max(*worst_v_mps, std::abs(state.airframe.tas_mps - trim.state.airframe.tas_mps));
  }
  return worst_h_ft;
}

// Trim cross-checked by simulation: with the controls fixed and the mass
// frozen the trimmed aircraft must stay where the trim put it. (With fuel
// burning it slowly climbs as it lightens; that drift is printed too.)
TEST_CASE("a trimmed aircraft flown 60 s with fixed controls stays trimmed") {
  const Condition conditions[] = {
      {"windtunnel", 30000.0, 26.0, 0.7, 400.0},   {"flighttest", 25000.0, 26.0, 0.6, 10000.0},
      {"flighttest", 25000.0, 45.0, 0.8, 25000.0}, {"flighttest", 40800.0, 16.0, 0.4, 5000.0},
      {"windtunnel", 22600.0, 72.5, 0.9, 40000.0},
  };
  for (const Condition& c : conditions) {
    const AircraftModel model = make_model(c.variant, c.sweep_deg, 0.0, /*burn_fuel=*/false);
    const TrimSummary trim = trimmed(model, c.mass_kg, c.mach, c.altitude_ft);
    double worst_v_mps = 0.0;
    const double worst_h_ft = drift_ft_after_60s(model, trim, c.altitude_ft, &worst_v_mps);
    const AircraftModel burning = make_model(c.variant, c.sweep_deg);
    double burning_v_mps = 0.0;
    const double burning_h_ft = drift_ft_after_60s(burning, trim, c.altitude_ft, &burning_v_mps);
    std::cout << fmt::format(
        "60 s fixed-control drift at {} {:.0f} kg, {:g} deg, M {:.2f}, {:.0f} ft: altitude "
        "{:.2e} ft, airspeed {:.2e} m/s (burning fuel: {:.2f} ft, {:.3f} m/s)\n",
        c.variant, c.mass_kg, c.sweep_deg, c.mach, c.altitude_ft, worst_h_ft, worst_v_mps,
        burning_h_ft, burning_v_mps);
    CHECK(worst_h_ft < 1.0);
    CHECK(worst_v_mps < 0.01);
  }
}

TEST_CASE("trim given true airspeed equals trim given the matching Mach number") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition by_tas;
  by_tas.mass_kg = 30000.0;
  by_tas.altitude_ft = 400.0;
  by_tas.tas_mps = 237.736;
  const TrimSummary a = trim(model, by_tas);
  const TrimSummary b = trimmed(model, 30000.0, 237.736 / 339.62286, 400.0);
  REQUIRE(a.converged());
  CHECK(a.state.airframe.alpha_rad == Approx(b.state.airframe.alpha_rad).epsilon(1e-6));
}

TEST_CASE("conditions outside the report's limits are refused with the numbers") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  auto attempt = [&](double mass_kg, double mach, double altitude_ft) {
    TrimCondition c;
    c.mass_kg = mass_kg;
    c.mach = mach;
    c.altitude_ft = altitude_ft;
    return trim(model, c);
  };
  const TrimSummary light = attempt(20000.0, 0.7, 400.0);
  CHECK(light.status == TrimStatus::kOutOfRange);
  CHECK_THAT(light.message, Catch::Contains("20000") && Catch::Contains("22600"));
  const TrimSummary high = attempt(30000.0, 0.7, 55000.0);
  CHECK(high.status == TrimStatus::kOutOfRange);
  CHECK_THAT(high.message, Catch::Contains("55000"));
  const TrimSummary low = attempt(30000.0, 0.7, 5.0);
  CHECK(low.status == TrimStatus::kOutOfRange);
  const TrimSummary fast = attempt(30000.0, 2.6, 40000.0);
  CHECK(fast.status == TrimStatus::kOutOfRange);
  CHECK_THAT(fast.message, Catch::Contains("2.6"));
  // Sweep is fixed by the model: outside 16..72.5 the model itself refuses.
  AircraftConfig config;
  config.sweep_deg = 80.0;
  CHECK_THROWS_AS(AircraftModel(test::shipped_database("windtunnel"), config), InputError);
  CHECK_THROWS_WITH(AircraftModel(test::shipped_database("windtunnel"), config),
                    Catch::Contains("sweep_deg = 80"));
}

TEST_CASE("trim_condition_out_of_range names the field trim() reports as out of range") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition in_range;
  in_range.mass_kg = 30000.0;
  in_range.mach = 0.7;
  in_range.altitude_ft = 400.0;
  CHECK_FALSE(trim_condition_out_of_range(in_range, 26.0).has_value());
  struct Case {
    const char* field;
    TrimCondition condition;
    double sweep_deg = 26.0;
  };
  std::vector<Case> cases;
  auto with = [&](const char* field, auto change, double sweep_deg = 26.0) {
    TrimCondition c = in_range;
    change(c);
    cases.push_back({field, c, sweep_deg});
  };
  with("mass_kg", [](TrimCondition& c) { c.mass_kg = 41000.0; });
  with("altitude_ft", [](TrimCondition& c) { c.altitude_ft = 70000.0; });
  with("altitude_ft", [](TrimCondition& c) { c.altitude_ft = 5.0; });
  with("mach", [](TrimCondition& c) { c.mach = std::nan(""); });
  with("tas_mps", [](TrimCondition& c) {
    c.mach.reset();
    c.tas_mps = 1000.0;
  });
  with(
      "sweep_deg", [](TrimCondition&) {}, 10.0);
  with("gamma_rad", [](TrimCondition& c) { c.gamma_rad = deg_to_rad(61.0); });
  with("turn_load_factor", [](TrimCondition& c) { c.turn_load_factor = 0.9; });
  with("turn_rate_radps", [](TrimCondition& c) { c.turn_rate_radps = 1.1; });
  with("bank_rad", [](TrimCondition& c) { c.bank_rad = deg_to_rad(85.0); });
  with("pullup_load_factor", [](TrimCondition& c) { c.pullup_load_factor = 11.0; });
  with("sideslip_rad", [](TrimCondition& c) { c.sideslip_rad = deg_to_rad(-21.0); });
  for (const Case& c : cases) {
    INFO(c.field);
    const auto problem = trim_condition_out_of_range(c.condition, c.sweep_deg);
    REQUIRE(problem.has_value());
    CHECK(problem->field == c.field);
    CHECK_FALSE(problem->allowed.empty());
    if (c.sweep_deg == 26.0) {  // another sweep is refused by the model first
      const TrimSummary summary = trim(model, c.condition);
      CHECK(summary.status == TrimStatus::kOutOfRange);
      CHECK(summary.message == problem->problem);
    }
  }
}

TEST_CASE("too much drag for maximum afterburner is reported as insufficient thrust") {
  // A heavy store load at high speed and sea level.
  const AircraftModel model = make_model("windtunnel", 16.0, 1500.0);
  TrimCondition c;
  c.mass_kg = 40800.0;
  c.mach = 0.9;
  c.altitude_ft = 100.0;
  const TrimSummary summary = trim(model, c);
  INFO(summary.FullReport());
  CHECK(summary.status == TrimStatus::kInsufficientThrust);
  CHECK_THAT(summary.message, Catch::Contains("drag") && Catch::Contains("thrust"));
}

TEST_CASE("a drag index whose drag overflows is reported as insufficient thrust, naming Idw") {
  // Issue 15: Idw = 1e308 made the first guess's drag infinite and the
  // Newton iterations left the model's domain with no word of the cause.
  const AircraftModel model = make_model("windtunnel", 26.0, 1e308);
  TrimCondition c;
  c.mass_kg = 30000.0;
  c.mach = 0.7;
  c.altitude_ft = 400.0;
  const TrimSummary summary = trim(model, c);
  INFO(summary.FullReport());
  CHECK(summary.status == TrimStatus::kInsufficientThrust);
  CHECK_THAT(summary.message, Catch::Contains("weapons drag index Idw = 1e+308"));
}

TEST_CASE("too little dynamic pressure for the weight is reported as a lift limit") {
  const AircraftModel model = make_model("windtunnel", 72.5);
  TrimCondition c;
  c.mass_kg = 40800.0;
  c.mach = 0.3;
  c.altitude_ft = 45000.0;
  const TrimSummary summary = trim(model, c);
  INFO(summary.FullReport());
  CHECK(summary.status == TrimStatus::kLiftLimit);
  CHECK_THAT(summary.message, Catch::Contains("CLmax") || Catch::Contains("table"));
}

TEST_CASE("an iteration limit too small to converge is reported as no convergence") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c;
  c.mass_kg = 30000.0;
  c.mach = 0.7;
  c.altitude_ft = 400.0;
  TrimOptions options;
  options.max_iterations = 1;
  const TrimSummary summary = trim(model, c, options);
  CHECK(summary.status == TrimStatus::kNoConvergence);
  CHECK_THAT(summary.message, Catch::Contains("did not converge") && Catch::Contains("residuals"));
}

TEST_CASE("invalid options and a missing speed are input errors") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c;
  c.mass_kg = 30000.0;
  c.altitude_ft = 400.0;
  CHECK_THROWS_AS(trim(model, c), InputError);
  c.mach = 0.7;
  TrimOptions options;
  options.residual_tolerance = -1.0;
  std::string why;
  CHECK_FALSE(options.IsValid(&why));
  CHECK_THAT(why, Catch::Contains("residual_tolerance"));
  CHECK_THROWS_AS(trim(model, c, options), InputError);
}

}  // namespace
}  // namespace f111
