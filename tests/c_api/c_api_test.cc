#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "f111/aircraft/state_vector.h"
#include "f111/io/sample.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/sim/flight.h"
#include "f111/version.h"
#include "f111sim.h"
#include "support/model_fixture.h"

namespace {

const std::string kDataDir = std::string(F111_TEST_SOURCE_DIR) + "/data";

struct Handles {
  f111sim_database* database = nullptr;
  f111sim_trim_result* trim = nullptr;
  f111sim_flight* flight = nullptr;
  Handles() {
    REQUIRE(f111sim_database_load(kDataDir.c_str(), "windtunnel", &database) == F111SIM_OK);
    f111sim_trim_condition condition;
    f111sim_trim_condition_init(&condition);
    REQUIRE(f111sim_trim(database, &condition, &trim) == F111SIM_OK);
    REQUIRE(f111sim_flight_from_trim(trim, nullptr, &flight) == F111SIM_OK);
  }
  ~Handles() {
    f111sim_flight_free(flight);
    f111sim_trim_free(trim);
    f111sim_database_free(database);
  }
  Handles(const Handles&) = delete;
  Handles& operator=(const Handles&) = delete;
};

std::vector<double> columns(const f111sim_flight* flight) {
  std::vector<double> values(f111sim_column_count());
  REQUIRE(f111sim_flight_columns(flight, values.data(), values.size()) == F111SIM_OK);
  return values;
}

std::vector<double> state(const f111sim_flight* flight) {
  std::vector<double> values(f111sim_state_count());
  REQUIRE(f111sim_flight_state(flight, values.data(), values.size()) == F111SIM_OK);
  return values;
}

// Equal bit for bit, NaN (the references with no manoeuvre) included.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

f111sim_controls pulse(const f111sim_controls& trimmed, int step) {
  f111sim_controls c = trimmed;
  if (step >= 60 && step < 120) c.stick_lat += 0.15;
  if (step >= 180 && step < 210) c.stick_lon -= 0.05;
  return c;
}

}  // namespace

TEST_CASE("versions follow the project's") {
  CHECK(std::string(f111sim_version()) == f111::kVersion);
  CHECK(f111sim_version_number() ==
        F111SIM_VERSION_MAJOR * 10000 + F111SIM_VERSION_MINOR * 100 + F111SIM_VERSION_PATCH);
  CHECK(f111sim_abi_version() == F111SIM_C_ABI_VERSION);
  CHECK(std::string(f111sim_result_name(F111SIM_ERROR_TRIM_FAILED)) == "trim_failed");
  CHECK(std::string(f111sim_flight_status_name(F111SIM_GROUND_CONTACT)) == "ground_contact");
  CHECK(std::string(f111sim_trim_status_name(F111SIM_TRIM_LIFT_LIMIT)) ==
        f111::to_string(f111::TrimStatus::kLiftLimit));
  CHECK(std::string(f111sim_flight_status_name(99)) == "unknown");
}

TEST_CASE("a trim and a pilot-flown flight equal f111::Flight's bit for bit") {
  Handles h;
  auto database = f111::test::shipped_database("windtunnel");
  auto model = std::make_shared<const f111::AircraftModel>(database, f111::AircraftConfig{});
  f111::TrimCondition condition;
  condition.mach = 0.7;
  const f111::TrimSummary trim = f111::trim(*model, condition);
  f111::Flight reference(model, trim);

  f111sim_controls trimmed{};
  REQUIRE(f111sim_trim_controls(h.trim, &trimmed) == F111SIM_OK);
  CHECK(trimmed.throttle == trim.inputs.throttle_lever);
  CHECK(trimmed.stick_lon == trim.inputs.stick_lon);
  double alpha_deg = 0.0;
  REQUIRE(f111sim_trim_column(h.trim, "alpha_deg", &alpha_deg) == F111SIM_OK);
  CHECK(alpha_deg ==
        f111::column_value(f111::make_sample(0.0, 0, trim.state, trim.inputs, trim.outputs, {}),
                           "alpha_deg"));

  std::vector<double> expected(f111sim_column_count());
  for (int k = 0; k < 300; ++k) {
    const f111sim_controls c = pulse(trimmed, k);
    int status = -1;
    REQUIRE(f111sim_flight_step_pilot(h.flight, &c, 1, &status) == F111SIM_OK);
    REQUIRE(status == F111SIM_FLYING);
    reference.step(f111::PilotInputs{c.throttle, c.stick_lon, c.stick_lat, c.pedal});
  }
  f111::column_values(reference.sample(), expected);
  CHECK(same_bits(columns(h.flight), expected));
  const f111::AircraftStateVector packed = f111::pack(reference.state());
  CHECK(same_bits(state(h.flight), std::vector<double>(packed.data(), packed.data() + 53)));
  double phi_deg = 0.0;
  REQUIRE(f111sim_flight_column_by_name(h.flight, "phi_deg", &phi_deg) == F111SIM_OK);
  size_t index = 0;
  REQUIRE(f111sim_column_index("phi_deg", &index) == F111SIM_OK);
  double by_index = 0.0;
  REQUIRE(f111sim_flight_column(h.flight, index, &by_index) == F111SIM_OK);
  CHECK(phi_deg == by_index);
  CHECK(std::string(f111sim_column_name(index)) == "phi_deg");
  CHECK(f111sim_column_name(f111sim_column_count()) == nullptr);
  CHECK(std::string(f111sim_state_name(0)) == "alpha_rad");
  double time_s = 0.0;
  int64_t steps = 0;
  REQUIRE(f111sim_flight_time(h.flight, &time_s) == F111SIM_OK);
  REQUIRE(f111sim_flight_step_count(h.flight, &steps) == F111SIM_OK);
  CHECK(steps == 300);
  CHECK(time_s == reference.time_s());
}

TEST_CASE("errors are codes with a message, on this thread only") {
  Handles h;
  double value = 0.0;
  CHECK(f111sim_flight_column_by_name(h.flight, "no_such_column", &value) ==
        F111SIM_ERROR_INVALID_ARGUMENT);
  const std::string message = f111sim_last_error();
  CHECK(message.find("no_such_column") != std::string::npos);
  std::string other_thread = "not run";
  std::thread([&] { other_thread = f111sim_last_error(); }).join();
  CHECK(other_thread.empty());
  CHECK(f111sim_flight_time(h.flight, &value) == F111SIM_OK);
  CHECK(std::string(f111sim_last_error()).empty());

  f111sim_database* database = nullptr;
  CHECK(f111sim_database_load(kDataDir.c_str(), "nosuch", &database) == F111SIM_ERROR_INPUT);
  CHECK(database == nullptr);
  CHECK(std::string(f111sim_last_error()).find("nosuch") != std::string::npos);

  int status = 0;
  CHECK(f111sim_flight_step(nullptr, 1, &status) == F111SIM_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(f111sim_last_error()).find("flight is NULL") != std::string::npos);
  CHECK(f111sim_flight_step(h.flight, 0, &status) == F111SIM_ERROR_INVALID_ARGUMENT);
  const f111sim_controls nan_stick{NAN, 0.0, 0.0, 3.0};
  CHECK(f111sim_flight_step_pilot(h.flight, &nan_stick, 1, &status) ==
        F111SIM_ERROR_INVALID_ARGUMENT);
  CHECK(f111sim_flight_command_json(h.flight, "{not json", 1, &status) == F111SIM_ERROR_INPUT);
  CHECK(f111sim_flight_command_json(h.flight, "{\"type\": \"loop\"}", 1, &status) ==
        F111SIM_ERROR_INPUT);
  CHECK(std::string(f111sim_last_error()).find("loop") != std::string::npos);
  std::vector<double> small(3);
  CHECK(f111sim_flight_columns(h.flight, small.data(), small.size()) ==
        F111SIM_ERROR_BUFFER_TOO_SMALL);
  CHECK(f111sim_flight_advance_to(h.flight, NAN, &status) == F111SIM_ERROR_INPUT);

  f111sim_trim_condition condition;
  f111sim_trim_condition_init(&condition);
  condition.mass_kg = 90000.0;
  f111sim_trim_result* trim = nullptr;
  CHECK(f111sim_trim(h.database, &condition, &trim) == F111SIM_ERROR_TRIM_FAILED);
  REQUIRE(trim != nullptr);
  int trim_status = -1;
  REQUIRE(f111sim_trim_get_status(trim, &trim_status) == F111SIM_OK);
  CHECK(trim_status == F111SIM_TRIM_OUT_OF_RANGE);
  CHECK(std::string(f111sim_trim_message(trim)).find("90000") != std::string::npos);
  f111sim_flight* flight = nullptr;
  CHECK(f111sim_flight_from_trim(trim, nullptr, &flight) == F111SIM_ERROR_TRIM_FAILED);
  CHECK(flight == nullptr);
  f111sim_trim_free(trim);

  f111sim_trim_condition_init(&condition);
  condition.tas_mps = 200.0;  // and mach 0.7
  CHECK(f111sim_trim(h.database, &condition, &trim) == F111SIM_ERROR_INVALID_ARGUMENT);
  CHECK(trim == nullptr);
  condition.struct_size = 0;
  CHECK(f111sim_trim(h.database, &condition, &trim) == F111SIM_ERROR_INVALID_ARGUMENT);
  CHECK(std::string(f111sim_last_error()).find("struct_size") != std::string::npos);

  f111sim_flight_options options;
  f111sim_flight_options_init(&options);
  options.simulation_rate_hz = 20.0;
  CHECK(f111sim_flight_from_trim(h.trim, &options, &flight) == F111SIM_ERROR_INPUT);
  CHECK(flight == nullptr);
}

TEST_CASE("a snapshot in a manoeuvre restores bit for bit, and only a pilot's as bytes") {
  Handles h;
  int status = -1;
  REQUIRE(f111sim_flight_command_json(
              h.flight,
              R"({"type": "level_turn", "direction": "left", "termination": "heading_change",
                  "heading_change_deg": 45, "specification": "normal_accel",
                  "normal_accel_g": 2, "delay_s": 1, "duration_s": 20})",
              1, &status) == F111SIM_OK);
  REQUIRE(f111sim_flight_step(h.flight, 120, &status) == F111SIM_OK);
  f111sim_snapshot* snapshot = nullptr;
  REQUIRE(f111sim_flight_get_snapshot(h.flight, &snapshot) == F111SIM_OK);
  REQUIRE(f111sim_flight_step(h.flight, 300, &status) == F111SIM_OK);
  const std::vector<double> first = columns(h.flight);
  REQUIRE(f111sim_flight_set_snapshot(h.flight, snapshot) == F111SIM_OK);
  REQUIRE(f111sim_flight_step(h.flight, 300, &status) == F111SIM_OK);
  CHECK(same_bits(columns(h.flight), first));
  double phi_deg = 0.0;
  REQUIRE(f111sim_flight_column_by_name(h.flight, "phi_deg", &phi_deg) == F111SIM_OK);
  CHECK(phi_deg < -20.0);  // the left turn is flown (a left bank is a negative phi)

  size_t size = 0;
  CHECK(f111sim_snapshot_serialize(snapshot, nullptr, 0, &size) == F111SIM_ERROR_UNSUPPORTED);
  CHECK(std::string(f111sim_last_error()).find("manoeuvre") != std::string::npos);
  f111sim_snapshot_free(snapshot);

  // Under the pilot, the bytes restore the same states bit for bit, also
  // on another flight of the same trim.
  f111sim_controls trimmed{};
  REQUIRE(f111sim_trim_controls(h.trim, &trimmed) == F111SIM_OK);
  for (int k = 0; k < 200; ++k) {
    const f111sim_controls c = pulse(trimmed, k);
    REQUIRE(f111sim_flight_step_pilot(h.flight, &c, 1, &status) == F111SIM_OK);
  }
  REQUIRE(f111sim_flight_get_snapshot(h.flight, &snapshot) == F111SIM_OK);
  REQUIRE(f111sim_snapshot_serialize(snapshot, nullptr, 0, &size) == F111SIM_OK);
  std::vector<unsigned char> bytes(size);
  CHECK(f111sim_snapshot_serialize(snapshot, bytes.data(), size - 1, &size) ==
        F111SIM_ERROR_BUFFER_TOO_SMALL);
  REQUIRE(f111sim_snapshot_serialize(snapshot, bytes.data(), bytes.size(), &size) == F111SIM_OK);
  f111sim_snapshot_free(snapshot);
  REQUIRE(f111sim_flight_step_pilot(h.flight, &trimmed, 240, &status) == F111SIM_OK);
  const std::vector<double> after = state(h.flight);

  f111sim_flight* other = nullptr;
  REQUIRE(f111sim_flight_from_trim(h.trim, nullptr, &other) == F111SIM_OK);
  f111sim_snapshot* restored = nullptr;
  REQUIRE(f111sim_snapshot_deserialize(other, bytes.data(), bytes.size(), &restored) == F111SIM_OK);
  REQUIRE(f111sim_flight_set_snapshot(other, restored) == F111SIM_OK);
  REQUIRE(f111sim_flight_step_pilot(other, &trimmed, 240, &status) == F111SIM_OK);
  CHECK(same_bits(state(other), after));
  f111sim_snapshot_free(restored);
  f111sim_flight_free(other);

  bytes[0] ^= 0xff;
  CHECK(f111sim_snapshot_deserialize(h.flight, bytes.data(), bytes.size(), &restored) ==
        F111SIM_ERROR_INPUT);
  CHECK(restored == nullptr);
  CHECK(f111sim_snapshot_deserialize(h.flight, bytes.data(), 7, &restored) == F111SIM_ERROR_INPUT);
}

TEST_CASE("a scenario file's flight flies its manoeuvres as f111sim run does") {
  const std::string file = kDataDir + "/scenarios/table11_pullup.json";
  f111sim_flight* flight = nullptr;
  REQUIRE(f111sim_flight_from_scenario(file.c_str(), nullptr, &flight) == F111SIM_OK);
  int status = -1;
  int done = 0;
  for (int k = 0; k < 100000 && status != F111SIM_COMPLETED; ++k) {
    REQUIRE(f111sim_flight_step(flight, 1, &status) == F111SIM_OK);
    REQUIRE((status == F111SIM_FLYING || status == F111SIM_COMPLETED));
  }
  CHECK(status == F111SIM_COMPLETED);
  REQUIRE(f111sim_flight_done(flight, &done) == F111SIM_OK);
  CHECK(done == 1);

  f111::FlightPlan plan = f111::make_flight_plan(f111::load_scenario(file));
  f111::FlightObserver observer;
  const f111::FlightSummary summary = f111::fly(plan, observer);
  REQUIRE(summary.ok());
  // The aircraft, controls and time where the last manoeuvre ended, bit
  // for bit (the record's references are its last command's; the flight's,
  // once the manoeuvre is done, are not part of the comparison).
  const f111::Sample& end = summary.manoeuvres.back().end;
  const f111::AircraftStateVector packed = f111::pack(end.state);
  CHECK(same_bits(state(flight), std::vector<double>(packed.data(), packed.data() + 53)));
  f111sim_controls controls{};
  REQUIRE(f111sim_flight_controls(flight, &controls) == F111SIM_OK);
  CHECK(controls.throttle == end.inputs.throttle_lever);
  CHECK(controls.stick_lon == end.inputs.stick_lon);
  double time_s = 0.0;
  REQUIRE(f111sim_flight_time(flight, &time_s) == F111SIM_OK);
  CHECK(time_s == end.time_s);
  f111sim_flight_free(flight);

  CHECK(f111sim_flight_from_scenario("/no/such/scenario.json", nullptr, &flight) ==
        F111SIM_ERROR_INPUT);
  CHECK(std::string(f111sim_last_error()).find("/no/such/scenario.json") != std::string::npos);
}

TEST_CASE("a pull-up commanded out of a turn rolls out by default (issue 28)") {
  Handles h;
  // options NULL: the defaults, as f111sim_flight_options_init gives them.
  f111sim_flight_options defaults;
  f111sim_flight_options_init(&defaults);
  CHECK(defaults.hold_wings_and_speed == 1);
  f111sim_flight_options report = defaults;
  report.hold_wings_and_speed = 0;
  f111sim_flight* held = nullptr;
  REQUIRE(f111sim_flight_from_trim(h.trim, &report, &held) == F111SIM_OK);
  const char* turn =
      R"({"type": "level_turn", "direction": "right", "termination": "heading_change",
          "heading_change_deg": 90, "specification": "normal_accel", "normal_accel_g": 3,
          "delay_s": 0, "duration_s": 40})";
  const char* pullup =
      R"({"type": "pullup", "specification": "alpha_change", "alpha_change_deg": 2,
          "alpha_rate_degps": 2, "hold_s": 0, "delay_s": 0, "duration_s": 20,
          "throttle": {"mode": "constant_speed"}})";
  int end_status[2] = {-1, -1};
  double end_phi_deg[2] = {99.0, 99.0};
  int i = 0;
  for (f111sim_flight* flight : {h.flight, held}) {
    int status = -1;
    const int commanded = f111sim_flight_command_json(flight, turn, 1, &status);
    INFO(f111sim_last_error());
    REQUIRE(commanded == F111SIM_OK);
    REQUIRE(f111sim_flight_step(flight, 600, &status) == F111SIM_OK);
    double phi_deg = 0.0;
    REQUIRE(f111sim_flight_column_by_name(flight, "phi_deg", &phi_deg) == F111SIM_OK);
    CHECK(phi_deg > 60.0);
    REQUIRE(f111sim_flight_command_json(flight, pullup, 1, &status) == F111SIM_OK);
    REQUIRE(f111sim_flight_step(flight, 1200, &end_status[i]) == F111SIM_OK);
    REQUIRE(f111sim_flight_column_by_name(flight, "phi_deg", &end_phi_deg[i]) == F111SIM_OK);
    ++i;
  }
  INFO("bank at the end: " << end_phi_deg[0] << " deg by default, " << end_phi_deg[1]
                           << " deg with held controls");
  CHECK(end_status[0] == F111SIM_FLYING);
  CHECK(std::abs(end_phi_deg[0]) < 2.0);
  // hold_wings_and_speed = 0, the report's held controls: the turn's
  // lateral stick stays in and the pull-up ends in the ground.
  CHECK(end_status[1] == F111SIM_GROUND_CONTACT);
  f111sim_flight_free(held);
}
