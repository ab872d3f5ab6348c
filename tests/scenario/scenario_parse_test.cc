#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <variant>

#include "f111/common/error.h"
#include "f111/scenario/scenario.h"

namespace {

using f111::ManoeuvreSpec;

const std::filesystem::path kFixtures =
    std::filesystem::path(F111_TEST_SOURCE_DIR) / "tests/scenario/fixtures";

template <class Spec>
const Spec& nth(const f111::Scenario& s, std::size_t i) {
  REQUIRE(i < s.manoeuvres.size());
  REQUIRE(std::holds_alternative<Spec>(s.manoeuvres[i]));
  return std::get<Spec>(s.manoeuvres[i]);
}

}  // namespace

TEST_CASE("a scenario with every manoeuvre type parses into the spec structs", "[scenario]") {
  const f111::Scenario s = f111::load_scenario(kFixtures / "valid/every_manoeuvre.json");

  CHECK(s.title == "Every manoeuvre type once");
  CHECK(s.source == kFixtures / "valid/every_manoeuvre.json");
  CHECK(s.aircraft.mass_kg == 30000.0);
  CHECK(s.aircraft.sweep_deg == 26.0);
  CHECK(s.aircraft.database == "flighttest");
  CHECK(s.aircraft.drag_index == 12.5);
  CHECK(s.aircraft.data_dir.empty());
  REQUIRE(s.trim.mach.has_value());
  CHECK(*s.trim.mach == 0.7);
  CHECK_FALSE(s.trim.tas_mps.has_value());
  CHECK(s.trim.altitude_ft == 10000.0);
  CHECK(s.units == f111::UnitSystem::kBritish);
  CHECK(s.output_rate_hz == 20.0);
  CHECK(s.simulation_rate_hz == 120.0);
  CHECK(s.raw.at("manoeuvres").size() == 10);
  REQUIRE(s.manoeuvres.size() == 10);

  const auto& step = nth<f111::ThrottleStepSpec>(s, 0);
  CHECK(step.change_mode == f111::ThrottleChangeMode::kAbsolute);
  CHECK(step.throttle_change == 1.282);
  CHECK(step.hold_s == 20.0);
  CHECK(step.delay_s == 5.0);
  CHECK(step.duration_s == 50.0);

  const auto& accel = nth<f111::AccelDecelSpec>(s, 1);
  CHECK(accel.profile == f111::SpeedChangeProfile::kAccelDecel);
  CHECK(accel.change_duration_s == 34.0);
  CHECK(accel.speed_change_pct == 10.0);
  CHECK(accel.delay_s == 5.0);
  CHECK(accel.duration_s == 120.0);

  const auto& doublet = nth<f111::PushOverPullUpSpec>(s, 2);
  CHECK(doublet.throttle.mode == f111::ThrottleMode::kConstantThrottle);
  CHECK_FALSE(doublet.throttle.change.has_value());
  CHECK(doublet.specification == f111::PitchSpecification::kAlphaChange);
  CHECK(doublet.alpha_change_deg == 2.0);
  CHECK(doublet.alpha_rate_degps == 1.0);
  CHECK_FALSE(doublet.normal_accel_limit_g.has_value());
  CHECK(doublet.zero_lift_alpha_deg == -0.6);  // left out: eq. 21's alpha_zl
  CHECK(doublet.hold_s == 2.0);
  CHECK(doublet.duration_s == 30.0);

  const auto& pullup = nth<f111::PullUpSpec>(s, 3);
  CHECK(pullup.throttle.mode == f111::ThrottleMode::kStep);
  CHECK(pullup.throttle.change == 2.0);
  CHECK(pullup.throttle.delay_s == 1.0);
  CHECK(pullup.throttle.rise_time_s == 0.5);
  CHECK(pullup.throttle.upper_limit == 13.0);
  CHECK(pullup.specification == f111::PitchSpecification::kNormalAccel);
  CHECK(pullup.normal_accel_limit_g == 4.0);
  CHECK(pullup.normal_accel_rate_gps == 1.0);
  CHECK(pullup.zero_lift_alpha_deg == 0.0);  // given: eq. 24 as printed
  CHECK(pullup.hold_s == 8.0);

  const auto& turn = nth<f111::LevelTurnSpec>(s, 4);
  CHECK(turn.direction == f111::TurnDirection::kRight);
  CHECK(turn.termination == f111::TurnTermination::kHeadingChange);
  CHECK(turn.heading_change_deg == 90.0);
  CHECK_FALSE(turn.bank_duration_s.has_value());
  CHECK(turn.specification == f111::TurnSpecification::kNormalAccel);
  CHECK(turn.normal_accel_g == 4.0);
  CHECK(turn.duration_s == 40.0);

  const auto& alpha_turn = nth<f111::AlphaTurnSpec>(s, 5);
  CHECK(alpha_turn.direction == f111::TurnDirection::kLeft);
  CHECK(alpha_turn.alpha_change_deg == 6.6);
  CHECK(alpha_turn.rise_time_s == 2.0);
  CHECK(alpha_turn.fall_time_s == 3.0);
  CHECK(alpha_turn.hold_s == 20.0);

  const auto& climb = nth<f111::AltitudeChangeSpec>(s, 6);
  CHECK(climb.altitude_change_ft == 4000.0);
  CHECK(climb.normal_accel_max_g == 4.0);
  CHECK(climb.normal_accel_min_g == 0.0);
  CHECK(climb.throttle.mode == f111::ThrottleMode::kConstantSpeed);
  CHECK(climb.throttle.upper_limit == 13.0);
  CHECK(climb.k_an == f111::kDefaultNormalAccelFactor);
  CHECK(climb.k_t == 0.8);

  const auto& dive = nth<f111::DiveClimbSpec>(s, 7);
  CHECK(dive.throttle.mode == f111::ThrottleMode::kRamp);
  CHECK(dive.throttle.change_mode == f111::ThrottleChangeMode::kPercentage);
  CHECK(dive.throttle.change == 10.0);
  CHECK(dive.throttle.delay_s == 0.0);
  CHECK(dive.throttle.rise_time_s == 5.0);
  CHECK(dive.sequence == f111::DiveClimbSequence::kClimbDive);
  CHECK(dive.gamma_min_deg == -20.0);
  CHECK(dive.gamma_max_deg == 30.0);
  CHECK(dive.altitude_min_ft == 1000.0);
  CHECK(dive.altitude_max_ft == 8000.0);
  CHECK(dive.k_an == 1.2);

  const auto& climb_turn = nth<f111::AltitudeChangeTurnSpec>(s, 8);
  CHECK(climb_turn.altitude_change_ft == 2000.0);
  CHECK(climb_turn.throttle.upper_limit == 13.0);
  CHECK(climb_turn.turn_start_altitude_ft == 1000.0);
  CHECK(climb_turn.direction == f111::TurnDirection::kLeft);
  CHECK(climb_turn.termination == f111::TurnTermination::kDuration);
  CHECK(climb_turn.bank_duration_s == 18.0);
  CHECK(climb_turn.normal_accel_g == 2.0);
  CHECK_FALSE(climb_turn.k_t.has_value());
  CHECK(climb_turn.duration_s == 50.0);

  const auto& hook = nth<f111::HookTurnSpec>(s, 9);
  CHECK(hook.direction == f111::TurnDirection::kLeft);
  CHECK(hook.specification == f111::TurnSpecification::kBankAngle);
  CHECK(hook.bank_deg == 60.0);
  CHECK_FALSE(hook.normal_accel_g.has_value());
  CHECK(hook.duration_s == 60.0);

  // Each type named in the file is the variant alternative it was read into.
  for (std::size_t i = 0; i < s.manoeuvres.size(); ++i) {
    CHECK(f111::manoeuvre_type_name(s.manoeuvres[i]) ==
          s.raw.at("manoeuvres").at(i).at("type").get<std::string>());
  }
}

TEST_CASE("defaults fill what a scenario leaves out", "[scenario]") {
  const f111::Scenario s = f111::load_scenario(kFixtures / "valid/minimal.json");
  CHECK(s.title.empty());
  CHECK(s.aircraft.mass_kg == 22600.0);
  CHECK(s.aircraft.sweep_deg == 72.5);
  CHECK(s.aircraft.database == "windtunnel");
  CHECK(s.aircraft.drag_index == 0.0);
  CHECK(s.aircraft.data_dir.empty());
  CHECK_FALSE(s.trim.mach.has_value());
  CHECK(s.trim.tas_mps == 200.0);
  CHECK(s.trim.altitude_ft == 50000.0);
  CHECK(s.units == f111::UnitSystem::kSI);
  CHECK(s.output_rate_hz == 10.0);
  CHECK(s.simulation_rate_hz == 60.0);
  CHECK_FALSE(s.gain_overrides.alpha.proportional_per_deg.has_value());
  CHECK_FALSE(s.gain_overrides.altitude.proportional_per_m.has_value());
  CHECK_FALSE(s.gain_overrides.altitude.turn_stick_feedforward);
  CHECK_FALSE(s.gain_overrides.velocity.integral_per_m.has_value());

  const auto& descent = nth<f111::AltitudeChangeSpec>(s, 0);
  CHECK(descent.altitude_change_ft == -1000.0);
  CHECK(descent.k_an == 1.3);  // eq. 40
  CHECK_FALSE(descent.k_t.has_value());
  CHECK(descent.throttle.mode == f111::ThrottleMode::kConstantThrottle);
  CHECK(descent.throttle.change_mode == f111::ThrottleChangeMode::kAbsolute);
  CHECK_FALSE(descent.throttle.upper_limit.has_value());
}

TEST_CASE("gain overrides reach their controller's fields; data_dir is relative to the file",
          "[scenario]") {
  const std::filesystem::path file = kFixtures / "valid/gain_overrides.json";
  const f111::Scenario s = f111::load_scenario(file);
  const f111::ControllerGainOverrides& g = s.gain_overrides;
  CHECK(g.alpha.proportional_per_deg == -0.3);
  CHECK(g.alpha.integral_per_deg_s == -1.3);
  CHECK(g.alpha.alpha_rate_per_degps == 0.09);
  CHECK(g.altitude.proportional_per_m == -0.005);
  CHECK(g.altitude.derivative_per_mps == -0.011);
  CHECK(g.altitude.climb_angle_per_deg == 0.013);
  CHECK(g.altitude.turn_stick_feedforward);
  CHECK(g.climb_angle.proportional_per_deg == -0.08);
  CHECK(g.climb_angle.integral_per_deg_s == -0.05);
  CHECK(g.climb_angle.climb_rate_per_degps == 0.04);
  CHECK(g.bank.proportional_per_deg == -0.02);
  CHECK(g.bank.integral_per_deg_s == -0.006);
  CHECK(g.bank.derivative_per_degps == -0.011);
  CHECK(g.bank.integrate_near_reference_only);
  CHECK(g.velocity.proportional_per_mps == 0.4);
  CHECK(g.velocity.integral_per_m == 0.1);
  CHECK(g.velocity.derivative_per_mps2 == 0.0002);

  // tests/scenario/fixtures/valid/../../../../data is the repository's data/.
  CHECK(std::filesystem::equivalent(s.aircraft.data_dir,
                                    std::filesystem::path(F111_TEST_SOURCE_DIR) / "data"));
  CHECK(s.output_rate_hz == 0.5);
  REQUIRE(s.manoeuvres.size() == 2);
  CHECK(nth<f111::LevelTurnSpec>(s, 0).bank_duration_s == 18.0);
  CHECK(nth<f111::LevelTurnSpec>(s, 1).heading_change_deg == 45.0);
}

TEST_CASE("parse_scenario reads a document already in memory", "[scenario]") {
  const nlohmann::json document = {{"aircraft", {{"mass_kg", 30000}, {"sweep_deg", 26}}},
                                   {"trim", {{"mach", 0.7}, {"altitude_ft", 400}}},
                                   {"manoeuvres",
                                    {{{"type", "throttle_step"},
                                      {"change_mode", "percentage"},
                                      {"throttle_change", -20},
                                      {"hold_s", 100},
                                      {"delay_s", 0},
                                      {"duration_s", 60}}}}};
  CHECK(f111::validate_scenario(document).empty());
  const f111::Scenario s = f111::parse_scenario(document, "in_memory.json");
  const auto& step = nth<f111::ThrottleStepSpec>(s, 0);
  CHECK(step.change_mode == f111::ThrottleChangeMode::kPercentage);
  CHECK(step.throttle_change == -20.0);
  CHECK(s.raw == document);
}

TEST_CASE("output every k-th step: the decimation of the rates", "[scenario]") {
  CHECK(f111::output_decimation(60.0, 10.0) == 6);
  CHECK(f111::output_decimation(60.0, 60.0) == 1);
  CHECK(f111::output_decimation(60.0, 0.5) == 120);
  CHECK(f111::output_decimation(100.0, 100.0 / 3.0) == 3);
  CHECK_FALSE(f111::output_decimation(60.0, 7.0).has_value());
  CHECK_FALSE(f111::output_decimation(60.0, 25.0).has_value());
  CHECK_FALSE(f111::output_decimation(60.0, 120.0).has_value());
  CHECK_FALSE(f111::output_decimation(60.0, 0.0).has_value());
}

TEST_CASE("British keys (mass_lb, tas_kn) read into the SI scenario", "[scenario][units]") {
  const std::filesystem::path data = std::filesystem::path(F111_TEST_SOURCE_DIR) / "data/scenarios";
  const f111::Scenario british = f111::load_scenario(data / "appendix_e_british.json");
  const f111::Scenario si = f111::load_scenario(data / "appendix_e.json");

  // By hand: 66138.7 lb * 0.45359237 kg/lb = 30000.00968 kg (30000 kg is 66138.679 lb);
  // 462.12 kn * 1852 m / 3600 s = 237.735067 m/s (Mach 0.7 at 400 ft is 237.736 m/s).
  CHECK(british.aircraft.mass_kg == Approx(30000.009681719).epsilon(1e-12));
  CHECK_FALSE(british.trim.mach.has_value());
  REQUIRE(british.trim.tas_mps.has_value());
  CHECK(*british.trim.tas_mps == Approx(237.735066667).epsilon(1e-11));
  CHECK(british.units == f111::UnitSystem::kBritish);

  // Everything else is Appendix E's, field by field.
  CHECK(british.aircraft.mass_kg == Approx(si.aircraft.mass_kg).epsilon(1e-6));
  CHECK(british.aircraft.sweep_deg == si.aircraft.sweep_deg);
  CHECK(british.aircraft.database == si.aircraft.database);
  CHECK(british.aircraft.drag_index == si.aircraft.drag_index);
  CHECK(british.trim.altitude_ft == si.trim.altitude_ft);
  CHECK(british.output_rate_hz == si.output_rate_hz);
  CHECK(british.simulation_rate_hz == si.simulation_rate_hz);
  CHECK(british.manoeuvre_pointers == si.manoeuvre_pointers);
  REQUIRE(british.manoeuvres.size() == si.manoeuvres.size());
  CHECK(british.raw.at("manoeuvres") == si.raw.at("manoeuvres"));
  const auto& turn = nth<f111::LevelTurnSpec>(british, 0);
  CHECK(turn.normal_accel_g == nth<f111::LevelTurnSpec>(si, 0).normal_accel_g);
  const auto& climb_turn = nth<f111::AltitudeChangeTurnSpec>(british, 1);
  CHECK(climb_turn.altitude_change_ft == 2000.0);
  CHECK(climb_turn.throttle.upper_limit == 13.0);
}

TEST_CASE("a British key gives exactly what its hand-converted SI key gives", "[scenario][units]") {
  // 50 000 lb = 22679.6185 kg; 500 kn = 257.222222 m/s (exact pound and knot).
  const auto document = [](nlohmann::json aircraft, nlohmann::json trim, const char* units) {
    aircraft["sweep_deg"] = 26;
    trim["altitude_ft"] = 1000;
    return nlohmann::json{{"aircraft", aircraft},
                          {"trim", trim},
                          {"units", units},
                          {"manoeuvres",
                           {{{"type", "throttle_step"},
                             {"change_mode", "absolute"},
                             {"throttle_change", 1},
                             {"hold_s", 10},
                             {"delay_s", 0},
                             {"duration_s", 10}}}}};
  };
  const f111::Scenario british =
      f111::parse_scenario(document({{"mass_lb", 50000}}, {{"tas_kn", 500}}, "SI"), "b.json");
  const f111::Scenario si = f111::parse_scenario(
      document({{"mass_kg", 22679.6185}}, {{"tas_mps", 257.222222222222}}, "SI"), "s.json");
  CHECK(british.aircraft.mass_kg == Approx(si.aircraft.mass_kg).epsilon(1e-12));
  CHECK(*british.trim.tas_mps == Approx(*si.trim.tas_mps).epsilon(1e-12));
  // The keys name the units: "units" changes the console only, never a value.
  const f111::Scenario british_console =
      f111::parse_scenario(document({{"mass_lb", 50000}}, {{"tas_kn", 500}}, "British"), "c.json");
  CHECK(british_console.aircraft.mass_kg == british.aircraft.mass_kg);
  CHECK(*british_console.trim.tas_mps == *british.trim.tas_mps);
  const f111::Scenario si_keys_british_console = f111::parse_scenario(
      document({{"mass_kg", 22679.6185}}, {{"tas_mps", 257.222222222222}}, "British"), "d.json");
  CHECK(si_keys_british_console.aircraft.mass_kg == 22679.6185);
}

TEST_CASE("the environment key reads into EnvironmentOptions, degrees to radians",
          "[scenario][environment]") {
  const f111::Scenario all = f111::load_scenario(kFixtures / "valid/environment_all_parts.json");
  const f111::EnvironmentOptions& e = all.environment;
  REQUIRE(e.wind.has_value());
  CHECK(e.wind->speed_mps == 20.0);
  CHECK(e.wind->from_rad == Approx(1.5 * M_PI).epsilon(1e-15));
  CHECK(e.wind->down_mps == 0.0);
  REQUIRE(e.shear.has_value());
  CHECK(e.shear->model == f111::ShearModel::kMilF8785cLog);
  CHECK(e.shear->wind_20ft_mps == 5.0);
  CHECK(e.shear->from_rad == Approx(0.5 * M_PI).epsilon(1e-15));
  REQUIRE(e.gusts.size() == 1);
  CHECK(e.gusts[0].start_s == 5.0);
  CHECK(e.gusts[0].length_m == 100.0);
  CHECK(e.gusts[0].amplitude_mps == 5.0);
  CHECK(e.gusts[0].axis == f111::GustAxis::kW);
  REQUIRE(e.turbulence.has_value());
  CHECK(e.turbulence->spec == f111::TurbulenceSpec::kMilF8785c);
  CHECK(e.turbulence->intensity == f111::TurbulenceIntensity::kModerate);
  // No wind_20ft_mps given: the spec's W20 for moderate turbulence (30 kn).
  CHECK(e.turbulence->wind_20ft_mps == f111::nominal_wind_20ft_mps(e.turbulence->intensity));
  CHECK(e.turbulence->seed == 7);
  CHECK(e.IsValid(nullptr));

  const f111::Scenario explicit_turbulence =
      f111::load_scenario(kFixtures / "valid/environment_explicit_turbulence.json");
  const f111::TurbulenceOptions& t = *explicit_turbulence.environment.turbulence;
  CHECK(t.spec == f111::TurbulenceSpec::kMilHdbk1797);
  CHECK(t.intensity == f111::TurbulenceIntensity::kExplicit);
  CHECK(t.sigma_w_mps == 1.5);
  CHECK(t.length_u_m == 500.0);
  CHECK(t.seed == 3);
  CHECK(explicit_turbulence.environment.IsValid(nullptr));

  // No environment: still air.
  CHECK(f111::load_scenario(kFixtures / "valid/minimal.json").environment.still());
}

TEST_CASE("a turbulence seed takes every whole number 0 to 2^53", "[scenario][environment]") {
  std::ifstream in(kFixtures / "valid/environment_all_parts.json");
  nlohmann::json document = nlohmann::json::parse(in);
  const auto seed_of = [&document](const nlohmann::json& seed) {
    document["environment"]["turbulence"]["seed"] = seed;
    return f111::parse_scenario(document, "seed.json").environment.turbulence->seed;
  };
  // Issue 27: above 2^31 - 1 they were refused as "not an integer".
  CHECK(seed_of(3000000000U) == 3000000000U);
  CHECK(seed_of(3e9) == 3000000000U);
  CHECK(seed_of(9007199254740992U) == 9007199254740992U);
  CHECK_THROWS_AS(seed_of(9007199254740994U), f111::InputError);
  CHECK_THROWS_AS(seed_of(-1), f111::InputError);
  CHECK_THROWS_AS(seed_of(1.5), f111::InputError);
}
