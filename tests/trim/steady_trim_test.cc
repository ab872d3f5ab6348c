// The general trim: turns, pull-ups, climbs and sideslips (docs/trim.md).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/trim/trim.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

using test::make_model;

TrimCondition condition_at(double mach, double altitude_ft, double mass_kg = 30000.0) {
  TrimCondition c;
  c.mass_kg = mass_kg;
  c.mach = mach;
  c.altitude_ft = altitude_ft;
  return c;
}

TrimSummary trimmed(const AircraftModel& model, const TrimCondition& c) {
  TrimSummary summary = trim(model, c);
  INFO(summary.FullReport());
  REQUIRE(summary.converged());
  return summary;
}

// Every state at rest but those the motion moves, and the FCS too.
void require_steady(const TrimSummary& s) {
  CHECK(s.max_equilibrium_residual < 1e-8);
  CHECK(s.max_residual() < 1e-8);
}

// The body angular velocity (p, q, r) expressed in earth axes through the
// attitude's rotation, built here from its three elementary rotations
// (ψ about z, θ about y, φ about x): a steady turn rotates about the vertical
// only, at ψ̇. Independent of the Euler-rate form the trim writes.
Eigen::Vector3d earth_angular_velocity(const AirframeState& a) {
  const Eigen::Matrix3d earth_from_body =
      (Eigen::AngleAxisd(a.psi_rad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(a.theta_rad, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(a.phi_rad, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return earth_from_body * Eigen::Vector3d(a.p_radps, a.q_radps, a.r_radps);
}

// A steady turn at load factor n normal to the path and climb angle γ:
// lift balances weight across the path, n cos μ = cos γ, and its
// horizontal part turns the path, n g sin μ = V ψ̇ cos γ, so that
// ψ̇ = g √(n² − cos² γ) / (V cos γ) (Stevens & Lewis §2.6).
// ISA troposphere density over its sea-level value: T = T0 − L h and
// ρ/ρ0 = (T/T0)^(g/(R L) − 1).
double isa_density_ratio(double altitude_m) {
  const double t0 = 288.15, lapse = 0.0065, r_air = 287.05287;
  const double ratio = (t0 - lapse * altitude_m) / t0;
  return std::pow(ratio, kGravity_mps2 / (r_air * lapse) - 1.0);
}

double turn_rate_oracle(double n, double gamma_rad, double v) {
  const double c = std::cos(gamma_rad);
  return kGravity_mps2 * std::sqrt(n * n - c * c) / (v * c);
}

TEST_CASE(
    "steady turn at 3 g: air-path bank arccos(1/n), load factor 3, rotation about the vertical") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c = condition_at(0.7, 10000.0);
  c.turn_load_factor = 3.0;
  const TrimSummary s = trimmed(model, c);
  require_steady(s);
  const AirframeState& a = s.state.airframe;
  // Level: n cos μ = 1 exactly (the path load factor includes thrust).
  CHECK(a.phiw_rad == Approx(std::acos(1.0 / 3.0)).margin(1e-9));
  CHECK(path_load_factor_g(s.outputs) == Approx(3.0).margin(1e-9));
  CHECK(s.turn_rate_radps == Approx(turn_rate_oracle(3.0, 0.0, a.tas_mps)).epsilon(1e-9));
  const Eigen::Vector3d w = earth_angular_velocity(a);
  CHECK(std::abs(w.x()) < 1e-12);
  CHECK(std::abs(w.y()) < 1e-12);
  CHECK(w.z() == Approx(s.turn_rate_radps).epsilon(1e-12));
  // Coordinated: no side force; level: the air path horizontal.
  CHECK(std::abs(s.outputs.airframe.aero_forces.side_N) < 1e-6);
  CHECK(std::abs(a.gammaw_rad) < 1e-12);
  // The pilot pulls (aft stick) to hold the composite pitch-rate demand.
  CHECK(s.inputs.stick_lon < -0.05);
}

TEST_CASE(
    "climbing and descending 3 g turns at ±10 deg: ψ̇ = g√(n² − cos²γ)/(V cos γ), flown open-loop") {
  // Mass frozen: burning fuel would slowly unbalance any trim.
  const AircraftModel model = make_model("windtunnel", 26.0, 0.0, /*burn_fuel=*/false);
  for (double gamma_deg : {10.0, -10.0}) {
    INFO("gamma " << gamma_deg << " deg");
    TrimCondition c = condition_at(0.7, 10000.0);
    c.turn_load_factor = 3.0;
    c.gamma_rad = deg_to_rad(gamma_deg);
    const TrimSummary s = trimmed(model, c);
    require_steady(s);
    const AirframeState& a = s.state.airframe;
    const double gamma = deg_to_rad(gamma_deg);
    const double oracle = turn_rate_oracle(3.0, gamma, a.tas_mps);
    AircraftScratch scratch;
    const AircraftState rate = derivatives(model, s.state, s.inputs, scratch);
    AircraftDerivative derivative;
    evaluate(model, s.state, s.inputs, scratch, derivative);
    CHECK(a.gammaw_rad == Approx(gamma).margin(1e-12));
    CHECK(path_load_factor_g(derivative.outputs) == Approx(3.0).margin(1e-9));
    CHECK(rate.airframe.psiw_rad == Approx(oracle).epsilon(1e-9));
    CHECK(rate.airframe.altitude_m == Approx(a.tas_mps * std::sin(gamma)).epsilon(1e-9));
    const Eigen::Vector3d w = earth_angular_velocity(a);
    CHECK(std::abs(w.x()) + std::abs(w.y()) < 1e-12);
    CHECK(w.z() == Approx(oracle).epsilon(1e-9));
    // One second open-loop. The path climbs (or descends) V sin γ ≈ 38 m
    // through air whose density changes by Δρ/ρ ≈ 0.4 %; at fixed α the lift,
    // hence n, follows the density (the FCS only opposes it), and ψ̇ moves by
    // n²/(n² − cos²γ) ≈ 1.12 times n's relative change. A level-turn ψ̇
    // (g√(n² − 1)/V) would be 1.7 % off from the start, n 0.046 g.
    AircraftState x = s.state;
    constexpr double kDt = 1.0 / 60.0;
    double worst_n = 0.0;
    for (int step = 0; step < 60; ++step) {
      x = rk4_step(model, x, s.inputs, kDt, scratch);
      evaluate(model, x, s.inputs, scratch, derivative);
      worst_n = std::max(worst_n, std::abs(path_load_factor_g(derivative.outputs) - 3.0));
    }
    const double density_change =
        std::abs(isa_density_ratio(x.airframe.altitude_m) / isa_density_ratio(a.altitude_m) - 1.0);
    const double flown_rate = x.airframe.psiw_rad - a.psiw_rad;  // over 1 s
    INFO("flown psi rate " << flown_rate << " rad/s vs " << oracle << "; worst n error " << worst_n
                           << " g; density change " << density_change);
    CHECK(std::abs(flown_rate / oracle - 1.0) < 1.2 * density_change);
    CHECK(worst_n < 3.0 * density_change);
    CHECK((x.airframe.altitude_m - a.altitude_m) / 1.0 ==
          Approx(a.tas_mps * std::sin(gamma)).epsilon(2e-3));
  }
}

TEST_CASE("a turn by bank and by rate agree with the turn by load factor") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition by_g = condition_at(0.7, 10000.0);
  by_g.turn_load_factor = 2.5;
  const TrimSummary g = trimmed(model, by_g);
  TrimCondition by_rate = condition_at(0.7, 10000.0);
  by_rate.turn_rate_radps = g.turn_rate_radps;
  TrimCondition by_bank = condition_at(0.7, 10000.0);
  by_bank.bank_rad = g.state.airframe.phi_rad;
  const TrimSummary r = trimmed(model, by_rate);
  const TrimSummary b = trimmed(model, by_bank);
  CHECK(r.state.airframe.phi_rad == Approx(g.state.airframe.phi_rad).margin(1e-9));
  CHECK(b.turn_rate_radps == Approx(g.turn_rate_radps).margin(1e-9));
  CHECK(b.load_factor_g == Approx(2.5).margin(1e-6));
  // A left turn mirrors a right one.
  by_g.turn_load_factor = -2.5;
  const TrimSummary left = trimmed(model, by_g);
  CHECK(left.state.airframe.phi_rad == Approx(-g.state.airframe.phi_rad).margin(1e-7));
  CHECK(left.inputs.stick_lon == Approx(g.inputs.stick_lon).margin(1e-7));
}

TEST_CASE("a turn trim flown open-loop for 30 s stays in the turn") {
  // Mass frozen: burning fuel would slowly unbalance any trim.
  const AircraftModel model = make_model("windtunnel", 26.0, 0.0, /*burn_fuel=*/false);
  TrimCondition c = condition_at(0.7, 10000.0);
  c.turn_load_factor = 3.0;
  const TrimSummary s = trimmed(model, c);
  AircraftScratch scratch;
  AircraftState x = s.state;
  constexpr double kDt = 1.0 / 60.0;  // the loop's 60 Hz
  double max_bank_error = 0.0, max_rate_error = 0.0, max_altitude_error = 0.0;
  for (int step = 0; step < 30 * 60; ++step) {
    x = rk4_step(model, x, s.inputs, kDt, scratch);
    const AircraftState rate = derivatives(model, x, s.inputs, scratch);
    max_bank_error =
        std::max(max_bank_error, std::abs(x.airframe.phi_rad - s.state.airframe.phi_rad));
    max_rate_error = std::max(max_rate_error, std::abs(rate.airframe.psi_rad - s.turn_rate_radps));
    max_altitude_error =
        std::max(max_altitude_error, std::abs(x.airframe.altitude_m - s.state.airframe.altitude_m));
  }
  INFO("bank " << max_bank_error << " rad, turn rate " << max_rate_error << " rad/s, altitude "
               << max_altitude_error << " m");
  // The trim leaves residuals of ~1e-11 and RK4 at 60 Hz holds a steady
  // state to rounding: measured 1e-11 rad, 3e-12 rad/s and 1e-7 m; the
  // bounds are a thousand times that.
  CHECK(max_bank_error < 1e-8);
  CHECK(max_rate_error < 1e-9);
  CHECK(max_altitude_error < 1e-4);
  // The air-path heading (not wrapped) has turned through ψ̇ t.
  CHECK(x.airframe.psiw_rad - s.state.airframe.psiw_rad ==
        Approx(s.turn_rate_radps * 30.0).margin(1e-6));
}

TEST_CASE("pull-up at 2 g: q = g (N - 1) / V, wings level") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c = condition_at(0.7, 10000.0);
  c.pullup_load_factor = 2.0;
  const TrimSummary s = trimmed(model, c);
  require_steady(s);
  const AirframeState& a = s.state.airframe;
  CHECK(a.q_radps == Approx(kGravity_mps2 / a.tas_mps).epsilon(1e-12));
  CHECK(s.load_factor_g == Approx(2.0).margin(1e-6));
  CHECK(a.theta_rad == Approx(a.alpha_rad).margin(1e-12));
  CHECK(std::abs(a.phi_rad) < 1e-9);
  CHECK(std::abs(a.beta_rad) < 1e-9);
  CHECK(std::abs(s.inputs.stick_lat) < 1e-9);
}

TEST_CASE("steady climb at 5 deg: θ = α + γ wings level, altitude rate V sin γ") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c = condition_at(0.7, 10000.0);
  c.gamma_rad = deg_to_rad(5.0);
  const TrimSummary s = trimmed(model, c);
  require_steady(s);
  const AirframeState& a = s.state.airframe;
  CHECK(a.theta_rad == Approx(a.alpha_rad + c.gamma_rad).margin(1e-12));
  CHECK(a.gammaw_rad == Approx(c.gamma_rad).margin(1e-12));
  const TrimSummary level = trimmed(model, condition_at(0.7, 10000.0));
  CHECK(s.outputs.propulsion.thrust_N > level.outputs.propulsion.thrust_N);
}

TEST_CASE("steady-heading sideslip of 5 deg: bank, aileron and rudder found") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition c = condition_at(0.7, 10000.0);
  c.sideslip_rad = deg_to_rad(5.0);
  const TrimSummary s = trimmed(model, c);
  require_steady(s);
  const AirframeState& a = s.state.airframe;
  CHECK(a.beta_rad == deg_to_rad(5.0));
  CHECK(std::abs(a.p_radps) + std::abs(a.q_radps) + std::abs(a.r_radps) == 0.0);
  CHECK(std::abs(a.phi_rad) > deg_to_rad(1.0));  // banked to hold the side force
  CHECK(std::abs(s.outputs.surfaces.rudder_rad) > deg_to_rad(1.0));
  CHECK(std::abs(s.inputs.pedal) > 0.05);
}

TEST_CASE("general trim failures name the limit with its numbers") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  TrimCondition slip = condition_at(0.4, 10000.0);
  slip.sideslip_rad = deg_to_rad(15.0);
  const TrimSummary pedal = trim(model, slip);
  CHECK(pedal.status == TrimStatus::kPedalAtStop);
  CHECK_THAT(pedal.message, Catch::Contains("pedal is at its stop"));
  TrimCondition hard = condition_at(0.9, 10000.0);
  hard.turn_load_factor = 4.0;
  const TrimSummary thrust = trim(model, hard);
  CHECK(thrust.status == TrimStatus::kInsufficientThrust);
  CHECK_THAT(thrust.message, Catch::Contains("maximum afterburner thrust"));
  TrimCondition stall = condition_at(0.5, 10000.0);
  stall.pullup_load_factor = 4.0;
  const TrimSummary lift = trim(model, stall);
  CHECK(lift.status == TrimStatus::kLiftLimit);
  CHECK_THAT(lift.message, Catch::Contains("4.000 g normal to the path"));
  TrimCondition steep = condition_at(0.7, 10000.0);
  steep.bank_rad = deg_to_rad(88.0);
  CHECK(trim(model, steep).status == TrimStatus::kOutOfRange);
  TrimCondition both = condition_at(0.7, 10000.0);
  both.turn_load_factor = 2.0;
  both.sideslip_rad = 0.05;
  CHECK_THROWS_AS(trim(model, both), InputError);
}

TEST_CASE("the wings-level condition takes the original path") {
  const AircraftModel model = make_model("windtunnel", 26.0);
  const TrimCondition c = condition_at(0.7, 400.0);
  CHECK(c.wings_level());
  const TrimSummary s = trimmed(model, c);
  CHECK(s.state.airframe.theta_rad == s.state.airframe.alpha_rad);
  CHECK(s.inputs.stick_lon == 0.0);
  CHECK(s.load_factor_g == Approx(1.0).margin(0.02));
}

}  // namespace
}  // namespace f111
