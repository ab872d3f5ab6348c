// Flights in moving air (issue 19; docs/environment.md, "Equations of
// motion in moving air"): a steady wind only drifts the flight, still air
// is the report's flight bit for bit, a vertical 1−cos gust gives the
// quasi-steady load increment, a climb through the shear gains the
// airspeed the headwind gains, and turbulence is reproducible from a seed
// and a snapshot.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "f111/common/units.h"
#include "f111/environment/environment.h"
#include "f111/io/sample.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/sim/flight.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

const std::filesystem::path kScenarios =
    std::filesystem::path(F111_TEST_SOURCE_DIR) / "data/scenarios";

class Collect : public FlightObserver {
 public:
  void on_sample(const Sample& sample) override { samples.push_back(sample); }
  std::vector<Sample> samples;
};

// Appendix E (a 3 g level turn, then a climbing turn) in the given air.
std::vector<Sample> fly_appendix_e(const EnvironmentOptions& environment) {
  const Scenario scenario = load_scenario(kScenarios / "appendix_e.json");
  FlightPlan plan = make_flight_plan(scenario, test::shipped_database(scenario.aircraft.database));
  plan.options.environment = environment;
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  REQUIRE(summary.ok());
  return collect.samples;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::shared_ptr<const AircraftModel> model_at_26_deg() {
  AircraftConfig config;
  config.sweep_deg = 26.0;
  return std::make_shared<const AircraftModel>(test::shipped_database("windtunnel"), config);
}

TEST_CASE("a steady 20 m/s westerly drifts the flight east and changes nothing air-relative",
          "[sim][environment]") {
  EnvironmentOptions westerly;
  westerly.wind = SteadyWind{20.0, deg_to_rad(270.0), 0.0};
  const std::vector<Sample> still = fly_appendix_e({});
  const std::vector<Sample> windy = fly_appendix_e(westerly);
  REQUIRE(still.size() == windy.size());
  REQUIRE(still.size() > 700);
  // Everything the air-relative motion decides: flow angles, speed, rates,
  // both attitude sets, the load factor, the controls and surfaces.
  const char* air_relative[] = {
      "tas_mps",      "mach",        "alpha_deg",   "beta_deg",  "gamma_deg", "theta_deg",
      "phi_deg",      "psi_deg",     "heading_deg", "p_radps",   "q_radps",   "r_radps",
      "an_g",         "h_ft",        "stick_lon",   "stick_lat", "pedal",     "throttle",
      "elevator_deg", "aileron_deg", "rudder_deg",  "thrust_N",  "drag_N",    "mass_kg"};
  double worst_ye_error_m = 0.0;
  for (std::size_t i = 0; i < still.size(); ++i) {
    const Sample& a = still[i];
    const Sample& b = windy[i];
    for (const char* column : air_relative) {
      INFO(column << " at t = " << a.time_s);
      CHECK(column_value(a, column) == column_value(b, column));
    }
    CHECK(b.state.airframe.xe_m == a.state.airframe.xe_m);  // a westerly has no north part
    worst_ye_error_m =
        std::max(worst_ye_error_m,
                 std::abs(b.state.airframe.ye_m - a.state.airframe.ye_m - 20.0 * a.time_s));
    CHECK(column_value(b, "wind_e_mps") == Approx(20.0).epsilon(1e-15));
    CHECK(std::abs(column_value(b, "wind_n_mps")) < 1e-14);
  }
  // 20 m/s times the flight time, to the round-off of ~5000 RK4 sums.
  CHECK(worst_ye_error_m < 1e-8);
  CHECK(still.back().time_s > 79.9);
  // The ground track is the inertial velocity's direction, not the heading.
  const Sample& first = windy.front();
  CHECK(column_value(first, "track_deg") ==
        Approx(rad_to_deg(std::atan2(20.0, first.state.airframe.tas_mps))).margin(1e-3));
  CHECK(column_value(first, "heading_deg") == 0.0);
}

TEST_CASE("an environment that moves no air flies the still-air flight bit for bit",
          "[sim][environment]") {
  // Wind and gust present (the moving-air code path: advance, motion_at,
  // the per-stage provider) but all zero.
  EnvironmentOptions zero;
  zero.wind = SteadyWind{0.0, deg_to_rad(270.0), 0.0};
  zero.gusts.push_back(DiscreteGust{5.0, 100.0, 0.0, GustAxis::kW});
  REQUIRE(!zero.still());
  const std::vector<Sample> still = fly_appendix_e({});
  const std::vector<Sample> calm = fly_appendix_e(zero);
  REQUIRE(still.size() == calm.size());
  for (std::size_t i = 0; i < still.size(); ++i) {
    for (const Column& column : all_columns()) {
      INFO(column.name << " at t = " << still[i].time_s);
      const double a = column.value(still[i]);
      const double b = column.value(calm[i]);
      CHECK((same_bits(a, b) || (std::isnan(a) && std::isnan(b))));
    }
  }
}

// CLα at the trim condition, from the database by central differences.
double lift_slope_per_rad(const AircraftModel& model, const Flight& flight) {
  const AircraftOutputs& o = flight.outputs();
  auto lift_at = [&](double alpha_rad) {
    FlightCondition c = o.condition;
    c.alpha_rad = alpha_rad;
    AeroCoefficients aero;
    LookupScratch scratch;
    model.database().evaluate(c, o.mass_properties, aero, scratch);
    return aero.lift;
  };
  const double h = deg_to_rad(0.05);
  return (lift_at(o.condition.alpha_rad + h) - lift_at(o.condition.alpha_rad - h)) / (2.0 * h);
}

struct GustResponse {
  double peak_increment_g;
  double quasi_steady_g;
  double plunge_loss;  // first-order estimate of the fraction the response takes off
};

// A 1−cos updraft of peak 3 m/s; controls held, 600 Hz to resolve the peak.
GustResponse updraft_response(double gust_length_m) {
  const auto model = model_at_26_deg();
  const TrimSummary trim = test::trimmed(*model, 30000.0, 0.7, 2000.0);
  FlightOptions options = report_flight_options();  // the aircraft's own response
  options.simulation_rate_hz = 600.0;
  options.output_rate_hz = 600.0;
  const double amplitude_mps = -3.0;  // w < 0: the air moves up
  options.environment.gusts.push_back(
      DiscreteGust{0.5, gust_length_m, amplitude_mps, GustAxis::kW});
  Flight flight(model, trim, options);
  const double an0 = flight.outputs().airframe.normal_accel_g;
  const double v = trim.state.airframe.tas_mps;
  const double qs = flight.outputs().dynamic_pressure_Pa * model->config().geometry.wing_area_m2;
  const double cl_alpha = lift_slope_per_rad(*model, flight);
  const double weight_N = trim.state.airframe.mass_kg * kGravity_mps2;
  double peak = 0.0;
  while (flight.time_s() < 0.5 + 2.0 * gust_length_m / v + 0.5) {
    REQUIRE(flight.step() == FlightStatus::kFlying);
    peak = std::max(peak, flight.outputs().airframe.normal_accel_g - an0);
  }
  // Plunge: Δα decays as the aircraft accelerates upwards at Δn g, with time
  // constant τ = m V/(q̄ S CLα); by the peak (dm/V after the start) it has
  // lost about (dm/V)/(2τ) of the gust's Δα.
  const double tau_s = trim.state.airframe.mass_kg * v / (qs * cl_alpha);
  return {peak, qs * cl_alpha * (-amplitude_mps / v) / weight_N, gust_length_m / v / (2.0 * tau_s)};
}

TEST_CASE("a vertical 1-cos gust gives the quasi-steady load increment", "[sim][environment]") {
  // dm = 15 m: five chords, so the quasi-steady aerodynamics of the model
  // hold, and 0.07 s to the peak, short against the plunge (τ ~ 1 s) and
  // the short period. The estimate q̄ S CLα Δα/W ignores that response;
  // the first-order plunge loss (a few %) is what separates the two, so
  // the flown peak must match the estimate reduced by it to 1 % of the
  // estimate (pitch response, CLq and the FCS's elevator make the rest).
  const GustResponse short_gust = updraft_response(15.0);
  INFO("peak " << short_gust.peak_increment_g << " g, estimate " << short_gust.quasi_steady_g
               << " g, plunge loss " << short_gust.plunge_loss);
  CHECK(short_gust.quasi_steady_g > 0.1);
  CHECK(short_gust.plunge_loss < 0.05);
  CHECK(short_gust.peak_increment_g ==
        Approx(short_gust.quasi_steady_g * (1.0 - short_gust.plunge_loss))
            .margin(0.01 * short_gust.quasi_steady_g));
  // A longer gust is alleviated more by the aircraft's response.
  const GustResponse long_gust = updraft_response(120.0);
  CHECK(long_gust.peak_increment_g < short_gust.peak_increment_g);
}

TEST_CASE("a climb into the low-altitude shear gains the airspeed the headwind gains",
          "[sim][environment]") {
  const auto model = model_at_26_deg();
  const TrimSummary trim = test::trimmed(*model, 30000.0, 0.7, 100.0);
  FlightOptions sheared;
  // From the North, the trim heading: a headwind growing with height.
  sheared.environment.shear = WindShear{ShearModel::kMilF8785cLog, 10.0, 0.0};
  Flight still(model, trim);
  Flight shear(model, trim, sheared);
  PilotInputs pull = trim.inputs;
  pull.stick_lon -= 0.25;  // aft stick (negative): a pull-up into a steep climb
  const double h0_m = trim.state.airframe.altitude_m;
  auto headwind = [&](double h_m) {
    return wind_shear_profile(*sheared.environment.shear, h_m).speed_mps;
  };
  double worst = 0.0;
  double gained = 0.0;
  while (shear.time_s() < 3.0) {
    REQUIRE(still.step(pull) == FlightStatus::kFlying);
    REQUIRE(shear.step(pull) == FlightStatus::kFlying);
    const double h_m = shear.state().airframe.altitude_m;
    // The inertial speed is kept, so the air speed changes by the change in
    // headwind; the still-air run removes what the climb itself does.
    gained = headwind(h_m) - headwind(h0_m);
    const double dv = shear.state().airframe.tas_mps - still.state().airframe.tas_mps;
    worst = std::max(worst, std::abs(dv - gained));
  }
  INFO("headwind gained " << gained << " m/s, worst mismatch " << worst << " m/s");
  CHECK(gained > 2.0);  // 100 ft to about 600 ft: W(h) grows by a quarter
  // Drag and thrust act on the extra airspeed (2D/(mV) ~ 0.01/s) and the
  // climbs differ slightly: a few per cent of the gain over 3 s.
  CHECK(worst < 0.05 * gained);
}

EnvironmentOptions moderate_turbulence(std::uint64_t seed) {
  EnvironmentOptions e;
  TurbulenceOptions t;
  t.intensity = TurbulenceIntensity::kModerate;
  t.wind_20ft_mps = nominal_wind_20ft_mps(t.intensity);
  t.seed = seed;
  e.turbulence = t;
  return e;
}

TEST_CASE("turbulence: the same seed flies the same air, another seed other air",
          "[sim][environment]") {
  const std::vector<Sample> a = fly_appendix_e(moderate_turbulence(11));
  const std::vector<Sample> b = fly_appendix_e(moderate_turbulence(11));
  const std::vector<Sample> c = fly_appendix_e(moderate_turbulence(12));
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() == c.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const Column& column : all_columns()) {
      const double x = column.value(a[i]);
      CHECK((same_bits(x, column.value(b[i])) || std::isnan(x)));
    }
    differs = differs || a[i].turbulence_mps.z != c[i].turbulence_mps.z;
  }
  CHECK(differs);
  // The turbulence is really in the flight (and in the outputs).
  double largest_w = 0.0;
  for (const Sample& s : a) largest_w = std::max(largest_w, std::abs(s.turbulence_mps.z));
  CHECK(largest_w > 0.5);
}

TEST_CASE("turbulence: a snapshot restores the air mass with the flight", "[sim][environment]") {
  const auto model = model_at_26_deg();
  const TrimSummary trim = test::trimmed(*model, 30000.0, 0.7, 1500.0);
  FlightOptions options;
  options.environment = moderate_turbulence(5);
  options.environment.wind = SteadyWind{15.0, deg_to_rad(200.0), 0.0};
  Flight flight(model, trim, options);
  for (int i = 0; i < 120; ++i) REQUIRE(flight.step() == FlightStatus::kFlying);
  const FlightSnapshot snapshot = flight.get_state();
  std::vector<AircraftState> first;
  for (int i = 0; i < 240; ++i) {
    REQUIRE(flight.step() == FlightStatus::kFlying);
    first.push_back(flight.state());
  }
  flight.set_state(snapshot);
  for (int i = 0; i < 240; ++i) {
    REQUIRE(flight.step() == FlightStatus::kFlying);
    const AirframeState& x = flight.state().airframe;
    const AirframeState& y = first[static_cast<std::size_t>(i)].airframe;
    CHECK(same_bits(x.alpha_rad, y.alpha_rad));
    CHECK(same_bits(x.beta_rad, y.beta_rad));
    CHECK(same_bits(x.tas_mps, y.tas_mps));
    CHECK(same_bits(x.ye_m, y.ye_m));
    CHECK(same_bits(x.altitude_m, y.altitude_m));
  }
  // A snapshot of other air is refused (its air-mass state belongs to that air).
  FlightOptions other = options;
  other.environment.turbulence->seed = 6;
  Flight elsewhere(model, trim, other);
  CHECK_THROWS_WITH(elsewhere.set_state(snapshot), Catch::Contains("same environment"));
  // reset() restarts the air mass: the first steps repeat too.
  Flight fresh(model, trim, options);
  flight.reset(trim.state, trim.inputs, 0.0);
  for (int i = 0; i < 60; ++i) {
    fresh.step();
    flight.step();
    CHECK(same_bits(fresh.state().airframe.alpha_rad, flight.state().airframe.alpha_rad));
  }
}

TEST_CASE("an invalid environment is refused by the flight options", "[sim][environment]") {
  FlightOptions options;
  options.environment.gusts.push_back(DiscreteGust{1.0, -5.0, 3.0, GustAxis::kW});
  std::string why;
  CHECK(!options.IsValid(&why));
  CHECK_THAT(why, Catch::Contains("gusts[0].length_m"));
  const auto model = model_at_26_deg();
  const TrimSummary trim = test::trimmed(*model, 30000.0, 0.7, 1500.0);
  CHECK_THROWS_WITH(Flight(model, trim, options), Catch::Contains("length_m"));
}

}  // namespace
}  // namespace f111
