// Gain schedule files (issue 26): the shipped report schedule, a grid
// schedule written and read back exactly, every malformed file refused
// naming the field, and "report" / "tuned" / a path resolved as documented.

#include "f111/scenario/gain_schedule_file.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "f111/common/error.h"

namespace f111 {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kData = fs::path(F111_TEST_SOURCE_DIR) / "data";

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(F111_TEST_BINARY_DIR) / "gain_schedule_file_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

GainSchedule small_grid() {
  GainSchedule s;
  s.identity.name = "tuned";
  s.description = "a test grid";
  s.plant = "windtunnel";
  s.form = GainScheduleForm::kGrid;
  s.structure.turn_stick_feedforward = true;
  s.structure.climb_thrust_feedforward = true;
  s.structure.turn_thrust_feedforward = true;
  s.structure.normal_accel_limit_feedback = 0.75;
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    const std::string name(scheduled_gain_names()[i]);
    if (name == "bank_proportional_per_deg") {
      s.gains.emplace_back(name, "", std::vector<TableAxis>{{AxisKind::kMach, {0.4, 0.9}}},
                           std::vector<double>{-0.021, -0.0335});
    } else {
      s.gains.emplace_back(name, "", std::vector<TableAxis>{},
                           std::vector<double>{0.001 * static_cast<double>(i + 1)});
    }
  }
  return s;
}

// The text of small_grid() with one edit made to its JSON.
std::string edited(void (*edit)(json&)) {
  json j = json::parse(format_gain_schedule(small_grid()));
  edit(j);
  return j.dump(2);
}

std::string error_of(const std::string& text) {
  try {
    (void)parse_gain_schedule(text, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("the shipped report schedule is Table 6", "[scenario][gain_schedule]") {
  const fs::path file = kData / "gains/report.json";
  const GainSchedule s = load_gain_schedule(file);
  CHECK(s.identity.name == "report");
  CHECK(s.form == GainScheduleForm::kTable6);
  CHECK(s.gains.empty());
  CHECK_FALSE(s.structure.turn_stick_feedforward);
  CHECK_FALSE(s.structure.bank_integrate_near_reference_only);
  CHECK(s.identity.source == file.string());
  CHECK(s.identity.hash == fnv1a64_hash(slurp(file)));
  // Its text is what the writer makes of the built-in Table 6 with the file's description.
  GainSchedule built_in = report_gain_schedule();
  built_in.description = s.description;
  CHECK(format_gain_schedule(built_in) == slurp(file));
}

TEST_CASE("a grid schedule is written and read back exactly", "[scenario][gain_schedule]") {
  const GainSchedule s = small_grid();
  const json tuning = {{"command", "f111sim tune test"}};
  const std::string text = format_gain_schedule(s, tuning);
  const GainSchedule back = parse_gain_schedule(text, "back.json");
  CHECK(back.identity.name == "tuned");
  CHECK(back.plant == "windtunnel");
  CHECK(back.description == "a test grid");
  CHECK(back.structure.turn_stick_feedforward);
  CHECK_FALSE(back.structure.bank_integrate_near_reference_only);
  CHECK(back.structure.climb_thrust_feedforward);
  CHECK(back.structure.turn_thrust_feedforward);
  CHECK_FALSE(back.structure.speed_change_thrust_feedforward);
  CHECK_FALSE(back.structure.climb_angle_reference);
  CHECK(back.structure.normal_accel_limit_feedback == 0.75);
  CHECK(back.identity.hash == fnv1a64_hash(text));
  REQUIRE(back.gains.size() == kScheduledGainCount);
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    CHECK(back.gains[i].axes() == s.gains[i].axes());
    CHECK(std::equal(back.gains[i].data().begin(), back.gains[i].data().end(),
                     s.gains[i].data().begin(), s.gains[i].data().end()));
  }
  CHECK(json::parse(text)["metadata"]["tuning"]["command"] == "f111sim tune test");
  const GainScheduleInputs at{{26.0, 0.65, 400.0, 3e4}, 30000.0};
  CHECK(evaluate_gain_schedule(back, at).bank.proportional_per_deg == Approx(-0.02725));
}

TEST_CASE("a malformed schedule file is refused naming the field", "[scenario][gain_schedule]") {
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"].erase("gain_schedule"); })),
             Catch::Contains("s.json") && Catch::Contains("metadata.gain_schedule"));
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"]["gain_schedule"] = 2; })),
             Catch::Contains("metadata.gain_schedule = 2"));
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"]["form"] = "formula"; })),
             Catch::Contains("metadata.form") && Catch::Contains("table6"));
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"]["colour"] = "red"; })),
             Catch::Contains("metadata.colour"));
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"]["structure"]["lead_lag"] = true; })),
             Catch::Contains("metadata.structure.lead_lag"));
  CHECK_THAT(
      error_of(edited([](json& j) { j["metadata"]["structure"]["turn_stick_feedforward"] = 1; })),
      Catch::Contains("true or false"));
  CHECK_THAT(error_of(edited(
                 [](json& j) { j["metadata"]["structure"]["normal_accel_limit_feedback"] = 7.0; })),
             Catch::Contains("metadata.structure.normal_accel_limit_feedback") &&
                 Catch::Contains("0 to 5"));
  CHECK_THAT(error_of(edited([](json& j) { j["tables"].erase("bank_integral_per_deg_s"); })),
             Catch::Contains("tables.bank_integral_per_deg_s = (missing)"));
  CHECK_THAT(error_of(edited([](json& j) {
               j["tables"]["bank_gain"] = j["tables"]["bank_integral_per_deg_s"];
             })),
             Catch::Contains("tables.bank_gain"));
  CHECK_THAT(
      error_of(edited([](json& j) { j["tables"]["velocity_integral_per_m"]["units"] = "1"; })),
      Catch::Contains("velocity_integral_per_m.units") && Catch::Contains("lever/m"));
  CHECK_THAT(error_of(edited([](json& j) {
               j["tables"]["bank_proportional_per_deg"]["axes"][0]["name"] = "alpha_deg";
               j["tables"]["bank_proportional_per_deg"]["axes"][0]["units"] = "deg";
             })),
             Catch::Contains("axes[0].name") && Catch::Contains("mass_kg"));
  CHECK_THAT(error_of(edited([](json& j) { j["metadata"]["form"] = "table6"; })),
             Catch::Contains("none in a table6 schedule"));
  CHECK_THAT(error_of(edited([](json& j) { j["variant"] = ""; })), Catch::Contains("variant"));
  // The table reader's own checks (docs/tables.md) come first.
  CHECK_THAT(error_of(edited([](json& j) { j["format"] = "f111sim-tables/9"; })),
             Catch::Contains("format"));
  CHECK_THAT(error_of("{"), Catch::Contains("s.json"));
}

TEST_CASE("report, tuned and files resolve as documented", "[scenario][gain_schedule]") {
  const GainScheduleField field{"s.json", "/controller_gains"};
  const fs::path dir = fresh_dir("resolve");
  fs::create_directories(dir / "data/gains");
  // No tuned schedule for the database: the default is the report's.
  CHECK(resolve_gain_schedule("", dir / "data", "windtunnel", dir, field)->identity.name ==
        "report");
  CHECK(resolve_gain_schedule("report", dir / "data", "windtunnel", dir, field)->identity.source ==
        "");
  CHECK_THAT(
      [&] {
        try {
          (void)resolve_gain_schedule("tuned", dir / "data", "windtunnel", dir, field);
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      Catch::Contains("/controller_gains") && Catch::Contains("f111sim tune") &&
          Catch::Contains("windtunnel"));
  // A tuned schedule for the database: the default and "tuned" both take it.
  write(tuned_gain_schedule_file(dir / "data", "windtunnel"), format_gain_schedule(small_grid()));
  const auto tuned = resolve_gain_schedule("", dir / "data", "windtunnel", dir, field);
  CHECK(tuned->identity.name == "tuned");
  CHECK(tuned->identity.source == (dir / "data/gains/tuned_windtunnel.json").string());
  CHECK(resolve_gain_schedule("tuned", dir / "data", "windtunnel", dir, field)->form ==
        GainScheduleForm::kGrid);
  // ... but not for another database.
  CHECK(resolve_gain_schedule("", dir / "data", "flighttest", dir, field)->identity.name ==
        "report");
  // The data folder's report.json, with its hash.
  write(dir / "data/gains/report.json", slurp(kData / "gains/report.json"));
  CHECK(resolve_gain_schedule("report", dir / "data", "windtunnel", dir, field)->identity.hash ==
        fnv1a64_hash(slurp(kData / "gains/report.json")));
  // A path, relative to the scenario's folder.
  write(dir / "mine/custom.json", format_gain_schedule(small_grid()));
  CHECK(resolve_gain_schedule("mine/custom.json", dir / "data", "windtunnel", dir, field)
            ->identity.source == (dir / "mine/custom.json").string());
  CHECK_THROWS_WITH(resolve_gain_schedule("mine/none.json", dir / "data", "windtunnel", dir, field),
                    Catch::Contains("/controller_gains") && Catch::Contains("not a file"));
  // Without a data folder "report" is Table 6 built in.
  CHECK(resolve_gain_schedule("", {}, "windtunnel", dir, field)->identity.source.empty());
  CHECK_THROWS_AS(resolve_gain_schedule("tuned", {}, "windtunnel", dir, field), InputError);
}

}  // namespace f111
