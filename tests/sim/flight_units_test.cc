#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"
#include "support/model_fixture.h"

namespace {

// Round numbers in British units, written out in SI by hand with the exact
// definitions (1 kn = 1852/3600 m/s, 1 nmi = 1852 m, 1 ft = 0.3048 m,
// 1 lb = 0.45359237 kg) and the report's 4.448 N per lbf.
constexpr double k500Knots_mps = 500.0 * 1852.0 / 3600.0;  // 257.2222 m/s
constexpr double k10000Lbf_N = 44480.0;
constexpr double kOneNauticalMile_m = 1852.0;
constexpr double k1000Feet_m = 304.8;
constexpr double k100000Pounds_kg = 45359.237;

f111::Sample british_round_numbers() {
  f111::Sample s;
  s.state.airframe.tas_mps = k500Knots_mps;
  s.state.airframe.xe_m = kOneNauticalMile_m;
  s.state.airframe.ye_m = 2.0 * kOneNauticalMile_m;
  s.state.airframe.altitude_m = k1000Feet_m;
  s.state.airframe.alpha_rad = 0.05;
  s.outputs.propulsion.thrust_N = k10000Lbf_N;
  s.inputs.throttle_lever = 3.5;
  return s;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("flight-condition report: British units convert values and labels", "[sim][units]") {
  const std::string british =
      f111::flight_condition_report(british_round_numbers(), f111::UnitSystem::kBritish);
  INFO(british);
  CHECK(contains(british, "Vel (kn)     500.000"));
  CHECK(contains(british, "Thrust (lbf)   :  10000.000"));
  CHECK(contains(british, "Xe (nmi)        1.0000"));
  CHECK(contains(british, "Ye (nmi)        2.0000"));
  CHECK(contains(british, "Alt (ft)      1000.0"));
  CHECK(contains(british, "Alpha (deg)    2.86479"));  // 0.05 rad
  CHECK(contains(british, "Thrust Lever       :    3.50000"));
  CHECK_FALSE(contains(british, "m/s"));
  CHECK_FALSE(contains(british, "(N)"));
  CHECK_FALSE(contains(british, "(m)"));
}

TEST_CASE("flight-condition report: SI is the default and unchanged", "[sim][units]") {
  const f111::Sample s = british_round_numbers();
  const std::string si = f111::flight_condition_report(s);
  INFO(si);
  CHECK(si == f111::flight_condition_report(s, f111::UnitSystem::kSI));
  CHECK(contains(si, "Vel (m/s)    257.222"));
  CHECK(contains(si, "Thrust (N)     :  44480.000"));
  CHECK(contains(si, "Xe (m)          1852.0"));
  CHECK(contains(si, "Ye (m)          3704.0"));
  CHECK(contains(si, "Alt (ft)      1000.0"));
}

TEST_CASE("trim report: British mass in lb and speed in kn", "[sim][units]") {
  const f111::Sample s = british_round_numbers();
  f111::TrimSummary summary;
  summary.status = f111::TrimStatus::kConverged;
  summary.condition.mass_kg = k100000Pounds_kg;
  summary.condition.altitude_ft = 1000.0;
  summary.sweep_deg = 26.0;
  summary.state = s.state;
  summary.inputs = s.inputs;
  summary.outputs = s.outputs;
  summary.outputs.mach = 0.8;

  const std::string british = summary.BriefReport(f111::UnitSystem::kBritish);
  INFO(british);
  CHECK(contains(british, "Trim: mass 100000 lb, sweep 26 deg, Mach 0.8000 (500.00 kn), 1000 ft"));
  CHECK(contains(british, "Vel (kn)     500.000"));
  CHECK(summary.BriefReport(f111::UnitSystem::kSI) == summary.BriefReport());
  CHECK(contains(summary.BriefReport(), "mass 45359.2 kg"));
  CHECK(contains(summary.BriefReport(), "(257.22 m/s)"));
}

TEST_CASE("full flight report follows the console units", "[sim][units]") {
  f111::FlightSummary summary;
  summary.trim.status = f111::TrimStatus::kConverged;
  f111::ManoeuvreRecord record;
  record.index = 1;
  record.type = "level_turn";
  record.end = british_round_numbers();
  summary.manoeuvres.push_back(record);
  CHECK(contains(summary.FullReport(f111::UnitSystem::kBritish), "Vel (kn)     500.000"));
  CHECK(contains(summary.FullReport(), "Vel (m/s)    257.222"));
}

namespace {

f111::TrimSummary trim_of(const f111::Scenario& scenario) {
  const f111::FlightPlan plan =
      f111::make_flight_plan(scenario, f111::test::shipped_database(scenario.aircraft.database));
  const f111::AircraftModel model = f111::test::make_model(
      scenario.aircraft.database, scenario.aircraft.sweep_deg, scenario.aircraft.drag_index);
  const f111::TrimSummary summary = f111::trim(model, plan.trim);
  REQUIRE(summary.converged());
  return summary;
}

f111::Scenario shipped_scenario(const char* name) {
  return f111::load_scenario(std::filesystem::path(F111_TEST_SOURCE_DIR) / "data/scenarios" / name);
}

}  // namespace

TEST_CASE("Appendix E in British units trims as the SI Appendix E does", "[sim][units]") {
  const f111::TrimSummary british = trim_of(shipped_scenario("appendix_e_british.json"));
  const f111::TrimSummary si = trim_of(shipped_scenario("appendix_e.json"));

  // The British file's numbers by hand: 462.12 kn = 237.735067 m/s, Mach 0.699997 at 400 ft
  // (a = 339.6229 m/s, eqs. B4-B6); 66138.7 lb = 30000.0097 kg.
  CHECK(british.state.airframe.tas_mps == Approx(237.735066667).epsilon(1e-9));
  CHECK(british.state.airframe.mass_kg == Approx(30000.009681719).epsilon(1e-12));
  CHECK(british.outputs.mach == Approx(237.735066667 / 339.622860779).epsilon(1e-6));

  // Against Mach 0.7 (237.736003 m/s) and 30000 kg the speed is 3.94e-6 lower and the mass
  // 3.2e-7 higher, so the lift coefficient W / (q S) is 8.2e-6 higher: alpha above its
  // zero-lift value and the elevator move by about that fraction. 3e-5 leaves room for the
  // drag and thrust terms, a fraction of it.
  constexpr double kLiftCoefficientChange = 8.2e-6;
  constexpr double kAllowed = 3e-5;
  INFO("alpha " << british.state.airframe.alpha_rad << " vs " << si.state.airframe.alpha_rad);
  CHECK(british.state.airframe.alpha_rad == Approx(si.state.airframe.alpha_rad).epsilon(kAllowed));
  CHECK(std::abs(british.state.airframe.alpha_rad / si.state.airframe.alpha_rad - 1.0) >
        0.1 * kLiftCoefficientChange);  // not the very same trim: the file's speed is its own
  CHECK(british.inputs.throttle_lever == Approx(si.inputs.throttle_lever).epsilon(kAllowed));
  CHECK(british.state.airframe.theta_rad == Approx(si.state.airframe.theta_rad).epsilon(kAllowed));

  // The console of the British file (the report's units) and of the SI one.
  const std::string console = british.BriefReport(f111::UnitSystem::kBritish);
  INFO(console);
  CHECK(contains(console, "Trim: mass 66139 lb, sweep 26 deg, Mach 0.7000 (462.12 kn), 400 ft"));
  CHECK(contains(si.BriefReport(f111::UnitSystem::kBritish), "(462.12 kn)"));
}
