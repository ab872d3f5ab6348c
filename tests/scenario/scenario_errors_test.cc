#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "f111/scenario/object_shape.h"
#include "f111/scenario/scenario.h"

namespace {

using f111::ScenarioProblem;
using nlohmann::json;

// A valid document to break one piece at a time.
json valid_document() {
  return json::parse(R"({
    "aircraft": {"mass_kg": 30000, "sweep_deg": 26},
    "trim": {"mach": 0.7, "altitude_ft": 400},
    "manoeuvres": [
      {"type": "level_turn", "direction": "right", "termination": "heading_change",
       "heading_change_deg": 90, "specification": "normal_accel", "normal_accel_g": 3,
       "delay_s": 2, "duration_s": 30}
    ]
  })");
}

// The only problem of a document, which must have exactly one.
ScenarioProblem only_problem(const json& document) {
  const std::vector<ScenarioProblem> problems = f111::validate_scenario(document);
  INFO("document: " << document.dump());
  for (const auto& p : problems) {
    INFO(p.path << ": " << p.message << "; allowed: " << p.allowed);
  }
  REQUIRE(problems.size() == 1);
  return problems.front();
}

json& first_manoeuvre(json& document) { return document["manoeuvres"][0]; }

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

}  // namespace

TEST_CASE("the base document of these tests is valid", "[scenario]") {
  CHECK(f111::validate_scenario(valid_document()).empty());
}

TEST_CASE("an unknown key is reported at its pointer with the nearest known key", "[scenario]") {
  SECTION("a top-level key") {
    json d = valid_document();
    d["output_rate"] = 10;
    const auto p = only_problem(d);
    CHECK(p.path == "/output_rate");
    CHECK_THAT(p.message, Equals("unknown key \"output_rate\" (did you mean \"output_rate_hz\"?)"));
    CHECK_THAT(p.allowed, Contains("simulation_rate_hz"));
    CHECK_THAT(p.allowed, Contains("manoeuvres"));
  }
  SECTION("a key without its unit suffix") {
    json d = valid_document();
    d["trim"].erase("altitude_ft");
    d["trim"]["altitude"] = 400;
    const auto problems = f111::validate_scenario(d);
    REQUIRE(problems.size() == 2);
    CHECK(problems[0].path == "/trim/altitude");
    CHECK_THAT(problems[0].message, Contains("did you mean \"altitude_ft\"?"));
    CHECK(problems[1].path == "/trim/altitude_ft");
    CHECK_THAT(problems[1].message, Equals("missing required key \"altitude_ft\""));
  }
  SECTION("a manoeuvre parameter") {
    json d = valid_document();
    first_manoeuvre(d)["heading_change"] = 10;
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/heading_change");
    CHECK_THAT(p.message, Contains("did you mean \"heading_change_deg\"?"));
    CHECK_THAT(p.allowed, Contains("bank_duration_s"));
  }
  SECTION("a key far from every known one gets no suggestion") {
    json d = valid_document();
    d["aircraft"]["zzzzzz"] = 1;
    const auto p = only_problem(d);
    CHECK(p.path == "/aircraft/zzzzzz");
    CHECK_THAT(p.message, Equals("unknown key \"zzzzzz\""));
  }
  SECTION("keys with / and ~ are escaped in the pointer (RFC 6901)") {
    json d = valid_document();
    d["aircraft"]["a/b~c"] = 1;
    CHECK(only_problem(d).path == "/aircraft/a~1b~0c");
  }
}

TEST_CASE("a value of the wrong type is reported with what is allowed", "[scenario]") {
  SECTION("a number given as a string") {
    json d = valid_document();
    d["aircraft"]["mass_kg"] = "30000";
    const auto p = only_problem(d);
    CHECK(p.path == "/aircraft/mass_kg");
    CHECK_THAT(p.message, Equals("expected a number, got a string \"30000\""));
    CHECK_THAT(p.allowed, Equals("a number from 22600 to 40800 kg"));
  }
  SECTION("an enum given as a number") {
    json d = valid_document();
    first_manoeuvre(d)["direction"] = 1;
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/direction");
    CHECK_THAT(p.message, Equals("expected a string, got the number 1"));
    CHECK_THAT(p.allowed, Equals("\"left\" or \"right\""));
  }
  SECTION("an object given as an array") {
    json d = valid_document();
    d["trim"] = json::array({0.7, 400});
    const auto p = only_problem(d);
    CHECK(p.path == "/trim");
    CHECK_THAT(p.message, Equals("expected an object, got an array"));
    CHECK_THAT(p.allowed, Contains("mach, tas_mps, tas_kn or altitude_ft"));
  }
  SECTION("the nested throttle object") {
    json d = valid_document();
    d["manoeuvres"][0] = json::parse(R"({"type": "altitude_change", "altitude_change_ft": 4000,
      "normal_accel_max_g": 4, "normal_accel_min_g": 0, "throttle": "constant_speed",
      "delay_s": 2, "duration_s": 60})");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/throttle");
    CHECK_THAT(p.message, Equals("expected an object, got a string \"constant_speed\""));
    CHECK_THAT(p.allowed,
               Contains("mode, change_mode, change, delay_s, rise_time_s or upper_limit"));
  }
  SECTION("a manoeuvre entry that is not an object") {
    json d = valid_document();
    d["manoeuvres"].push_back(3);
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/1");
    CHECK_THAT(p.message, Equals("expected an object, got the number 3"));
  }
  SECTION("the whole document") {
    const auto p = only_problem(json::array());
    CHECK(p.path.empty());
    CHECK_THAT(p.message, Equals("expected an object, got an array"));
  }
  SECTION("an unknown name of an enum, with the nearest name") {
    json d = valid_document();
    d["units"] = "si";
    const auto p = only_problem(d);
    CHECK(p.path == "/units");
    CHECK_THAT(p.message, Equals("unknown value \"si\" (did you mean \"SI\"?)"));
    CHECK_THAT(p.allowed, Equals("\"SI\" or \"British\""));
  }
}

TEST_CASE("a missing required parameter is reported at the pointer it belongs at", "[scenario]") {
  SECTION("a manoeuvre's parameter") {
    json d = valid_document();
    first_manoeuvre(d).erase("duration_s");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/duration_s");
    CHECK_THAT(p.message, Equals("missing required key \"duration_s\""));
    CHECK_THAT(p.allowed, Equals("a number"));
  }
  SECTION("a manoeuvre's type") {
    json d = valid_document();
    first_manoeuvre(d).erase("type");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/type");
    CHECK_THAT(p.allowed, Contains("\"throttle_step\""));
    CHECK_THAT(p.allowed, Contains("\"hook_turn\""));
  }
  SECTION("a parameter the chosen option needs (check_spec)") {
    json d = valid_document();
    first_manoeuvre(d)["specification"] = "bank_angle";
    first_manoeuvre(d).erase("normal_accel_g");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/bank_deg");
    CHECK_THAT(p.message, Equals("missing (required when specification is bank_angle)"));
  }
  SECTION("exactly one of the alternative keys (trim speed, mass)") {
    struct Case {
      const char* name;
      void (*edit)(json&);
      const char* path;
      const char* message;
      const char* allowed;  // nullptr: not checked
    };
    const Case cases[] = {
        {"neither trim speed", [](json& d) { d["trim"].erase("mach"); }, "/trim",
         "missing \"mach\", \"tas_mps\" or \"tas_kn\"",
         "exactly one of \"mach\", \"tas_mps\" or \"tas_kn\""},
        {"both trim speeds", [](json& d) { d["trim"]["tas_mps"] = 237.74; }, "/trim/tas_mps",
         "\"tas_mps\" given together with \"mach\"", nullptr},
        {"neither mass", [](json& d) { d["aircraft"].erase("mass_kg"); }, "/aircraft",
         "missing \"mass_kg\" or \"mass_lb\"", "exactly one of \"mass_kg\" or \"mass_lb\""},
        {"both masses", [](json& d) { d["aircraft"]["mass_lb"] = 66138.7; }, "/aircraft/mass_lb",
         "\"mass_lb\" given together with \"mass_kg\"", nullptr},
        {"a trim speed in knots with the Mach number",
         [](json& d) { d["trim"]["tas_kn"] = 462.12; }, "/trim/tas_kn",
         "\"tas_kn\" given together with \"mach\"",
         "exactly one of \"mach\", \"tas_mps\" or \"tas_kn\""},
        {"both true airspeeds",
         [](json& d) {
           d["trim"].erase("mach");
           d["trim"]["tas_mps"] = 237.74;
           d["trim"]["tas_kn"] = 462.12;
         },
         "/trim/tas_kn", "\"tas_kn\" given together with \"tas_mps\"", nullptr},
    };
    for (const Case& c : cases) {
      INFO(c.name);
      json d = valid_document();
      c.edit(d);
      const auto p = only_problem(d);
      CHECK(p.path == c.path);
      CHECK_THAT(p.message, Equals(c.message));
      if (c.allowed != nullptr) {
        CHECK_THAT(p.allowed, Equals(c.allowed));
      }
    }
  }
  SECTION("the aircraft") {
    json d = valid_document();
    d.erase("aircraft");
    const auto p = only_problem(d);
    CHECK(p.path == "/aircraft");
    CHECK_THAT(p.allowed, Contains("mass_kg"));
  }
  SECTION("an empty list of manoeuvres") {
    json d = valid_document();
    d["manoeuvres"] = json::array();
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres");
    CHECK_THAT(p.allowed, Contains("at least 1 manoeuvre"));
  }
}

TEST_CASE("a value out of range names the range", "[scenario]") {
  struct Case {
    const char* pointer;
    json value;
    const char* message;
    const char* allowed;
  };
  const Case cases[] = {
      {"/aircraft/mass_kg", 20000, "20000 kg is out of range", "a number from 22600 to 40800 kg"},
      {"/aircraft/mass_kg", 40800.5, "40800.5 kg is out of range",
       "a number from 22600 to 40800 kg"},
      {"/aircraft/sweep_deg", 80, "80 deg is out of range", "a number from 16 to 72.5 deg"},
      {"/aircraft/sweep_deg", 15.9, "15.9 deg is out of range", "a number from 16 to 72.5 deg"},
      {"/aircraft/drag_index", -3, "-3 is out of range", "a number >= 0"},
      // The kg limits converted with 1 lb = 0.45359237 kg: 22600 kg = 49824.471 lb and
      // 40800 kg = 89948.603 lb, rounded inward to 0.1 lb.
      {"/aircraft/mass_lb", 200000, "200000 lb is out of range",
       "a number from 49824.5 to 89948.6 lb"},
      {"/aircraft/mass_lb", 49824.4, "49824.4 lb is out of range",
       "a number from 49824.5 to 89948.6 lb"},
      {"/aircraft/mass_lb", 89948.7, "89948.7 lb is out of range",
       "a number from 49824.5 to 89948.6 lb"},
      {"/trim/tas_kn", 0, "0 kn is out of range", "a number > 0 kn"},
      {"/trim/mach", 2.6, "2.6 is out of range", "a number > 0 and <= 2.5"},
      {"/trim/mach", 0, "0 is out of range", "a number > 0 and <= 2.5"},
      {"/trim/altitude_ft", 9, "9 ft is out of range", "a number from 10 to 50000 ft"},
      {"/trim/altitude_ft", 50001, "50001 ft is out of range", "a number from 10 to 50000 ft"},
      {"/simulation_rate_hz", 50, "50 Hz is out of range", "a number from 60 to 1000 Hz"},
      {"/output_rate_hz", 0, "0 Hz is out of range", "a number > 0 and <= 1000 Hz"},
  };
  for (const Case& c : cases) {
    json d = valid_document();
    const std::string pointer = c.pointer;
    // A British key replaces its SI alternative.
    if (pointer == "/aircraft/mass_lb") {
      d["aircraft"].erase("mass_kg");
    } else if (pointer == "/trim/tas_kn") {
      d["trim"].erase("mach");
    }
    d[json::json_pointer(c.pointer)] = c.value;
    const auto p = only_problem(d);
    CHECK(p.path == c.pointer);
    CHECK(p.message == c.message);
    CHECK(p.allowed == c.allowed);
  }

  SECTION("the bounds themselves are allowed") {
    json d = valid_document();
    d["aircraft"]["mass_kg"] = 40800;
    d["aircraft"]["sweep_deg"] = 16;
    d["trim"]["mach"] = 2.5;
    d["trim"]["altitude_ft"] = 10;
    d["simulation_rate_hz"] = 1000;
    d["output_rate_hz"] = 1000;
    CHECK(f111::validate_scenario(d).empty());
  }
  SECTION("a true airspeed above Mach 2.5 at the trim altitude") {
    // At 400 ft T = 288.16 - 1.9805e-3 * 400 = 287.368 K and
    // a = sqrt(1.4 * 286.7 * 287.368) = 339.63 m/s (eqs. B4, B6), so
    // 900 m/s is Mach 2.650 and Mach 2.5 is 849.1 m/s.
    json d = valid_document();
    d["trim"].erase("mach");
    d["trim"]["tas_mps"] = 900;
    const auto p = only_problem(d);
    CHECK(p.path == "/trim/tas_mps");
    CHECK_THAT(p.message, Equals("900 m/s is Mach 2.650 at 400 ft"));
    CHECK_THAT(p.allowed, Equals("a number > 0 and <= 849.1 m/s (Mach 2.5 at 400 ft)"));
  }
  SECTION("the mass bounds in lb are allowed and convert to masses inside the kg limits") {
    json d = valid_document();
    d["aircraft"].erase("mass_kg");
    for (const double mass_lb : {49824.5, 89948.6}) {
      d["aircraft"]["mass_lb"] = mass_lb;
      CHECK(f111::validate_scenario(d).empty());
      const double mass_kg = f111::parse_scenario(d, "bounds.json").aircraft.mass_kg;
      // 49824.5 lb = 22600.013 kg and 89948.6 lb = 40799.999 kg by hand.
      CHECK(mass_kg >= 22600.0);
      CHECK(mass_kg <= 40800.0);
    }
  }
  SECTION("a true airspeed in knots above Mach 2.5, told in knots") {
    // 1750 kn = 1750 * 1852 / 3600 = 900.28 m/s, Mach 2.651 at 400 ft (a = 339.62 m/s, as
    // above); Mach 2.5 is 849.06 m/s = 1650.4 kn.
    json d = valid_document();
    d["trim"].erase("mach");
    d["trim"]["tas_kn"] = 1750;
    const auto p = only_problem(d);
    CHECK(p.path == "/trim/tas_kn");
    CHECK_THAT(p.message, Equals("1750 kn is Mach 2.651 at 400 ft"));
    CHECK_THAT(p.allowed, Equals("a number > 0 and <= 1650.4 kn (Mach 2.5 at 400 ft)"));
  }
  SECTION("the output rate above the simulation rate") {
    json d = valid_document();
    d["simulation_rate_hz"] = 80;
    d["output_rate_hz"] = 100;
    const auto p = only_problem(d);
    CHECK(p.path == "/output_rate_hz");
    CHECK_THAT(p.message, Equals("100 Hz is above simulation_rate_hz (80 Hz)"));
    CHECK_THAT(p.allowed, Contains("80, 40, 26.6667, 20, 16, 13.3333, ... Hz"));
  }
  SECTION("an output rate that is not every k-th step") {
    json d = valid_document();
    d["output_rate_hz"] = 7;
    const auto p = only_problem(d);
    CHECK(p.path == "/output_rate_hz");
    CHECK_THAT(p.message,
               Equals("7 Hz is not simulation_rate_hz (60 Hz) divided by a whole number"));
    CHECK_THAT(p.allowed, Contains("60, 30, 20, 15, 12, 10, ... Hz"));
  }
  SECTION("a manoeuvre parameter out of range (check_spec)") {
    json d = valid_document();
    first_manoeuvre(d)["delay_s"] = -5;
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/delay_s");
    CHECK_THAT(p.message, Equals("must not be negative (got -5)"));
    CHECK_THAT(p.allowed, Equals(">= 0"));
  }
}

TEST_CASE("a manoeuvre the report calls ill-formed is reported at its field", "[scenario]") {
  SECTION("fall time shorter than rise time (§4.6)") {
    json d = valid_document();
    first_manoeuvre(d) = json::parse(R"({"type": "alpha_turn", "direction": "left",
      "alpha_change_deg": 6.6, "rise_time_s": 3, "fall_time_s": 2, "hold_s": 20, "delay_s": 2,
      "duration_s": 40})");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/fall_time_s");
    CHECK_THAT(p.message, Contains("fall time"));
    CHECK_THAT(p.message, Contains("(got 2)"));
    CHECK_THAT(p.allowed, Equals(">= rise_time_s (3)"));
  }
  SECTION("a_n,ss not below a_n,max in the altitude change and turn (§4.9)") {
    json d = valid_document();
    first_manoeuvre(d) = json::parse(R"({"type": "altitude_change_turn",
      "altitude_change_ft": 2000, "normal_accel_max_g": 4, "normal_accel_min_g": 0,
      "throttle": {"mode": "constant_speed"}, "turn_start_altitude_ft": 1000,
      "direction": "left", "termination": "duration", "bank_duration_s": 18,
      "specification": "normal_accel", "normal_accel_g": 4, "delay_s": 2, "duration_s": 50})");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/normal_accel_g");
    CHECK_THAT(p.allowed, Contains("normal_accel_max_g (4 g)"));
  }
  SECTION("a throttle step faster than the lever's full-scale time, in the nested object") {
    json d = valid_document();
    first_manoeuvre(d) = json::parse(R"({"type": "pullup",
      "throttle": {"mode": "step", "change": 2, "delay_s": 1, "rise_time_s": 0.2},
      "specification": "alpha_change", "alpha_change_deg": 3, "alpha_rate_degps": 1,
      "hold_s": 4, "delay_s": 1, "duration_s": 20})");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/throttle/rise_time_s");
    CHECK_THAT(p.allowed, Equals(">= 0.5"));
  }
  SECTION("a manoeuvre with a type problem is not checked by check_spec as well") {
    // duration_s of the wrong type would read as 0, which check_spec would
    // also call non-positive: one problem, not two.
    json d = valid_document();
    first_manoeuvre(d)["duration_s"] = "30";
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/duration_s");
    CHECK_THAT(p.message, Contains("expected a number"));
  }
  SECTION("an unknown manoeuvre type, with the nearest name") {
    json d = valid_document();
    first_manoeuvre(d)["type"] = "level-turn";
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/type");
    CHECK_THAT(p.message,
               Equals("unknown manoeuvre type \"level-turn\" (did you mean \"level_turn\"?)"));
  }
  SECTION("a throttle mode the manoeuvre does not offer") {
    json d = valid_document();
    first_manoeuvre(d) = json::parse(R"({"type": "altitude_change", "altitude_change_ft": 4000,
      "normal_accel_max_g": 4, "normal_accel_min_g": 0,
      "throttle": {"mode": "ramp", "change": 1, "delay_s": 0, "rise_time_s": 2},
      "delay_s": 2, "duration_s": 60})");
    const auto p = only_problem(d);
    CHECK(p.path == "/manoeuvres/0/throttle/mode");
    CHECK_THAT(p.allowed, Equals("constant_speed | constant_throttle"));
  }
}

TEST_CASE("every problem of a document is reported at once", "[scenario]") {
  const json d = json::parse(R"({
    "title": 7,
    "aircraft": {"mass_kg": 50000, "sweep_deg": 26, "database": "wind_tunnel"},
    "trim": {"mach": 0.7},
    "manoeuvres": [
      {"type": "level_turn", "direction": "up", "termination": "heading_change",
       "heading_change_deg": 90, "specification": "normal_accel", "normal_accel_g": 3,
       "delay": 2, "duration_s": 30},
      {"type": "hook_turn", "direction": "left", "specification": "bank_angle",
       "bank_deg": "sixty", "delay_s": 2, "duration_s": 60},
      {"type": "alpha_turn", "direction": "left", "alpha_change_deg": -1, "rise_time_s": 3,
       "fall_time_s": 2, "hold_s": 20, "delay_s": 2, "duration_s": 40}
    ]
  })");
  const auto problems = f111::validate_scenario(d);
  std::set<std::string> paths;
  for (const auto& p : problems) {
    paths.insert(p.path);
  }
  const std::set<std::string> expected = {
      "/title",
      "/aircraft/mass_kg",
      "/aircraft/database",
      "/trim/altitude_ft",
      "/manoeuvres/0/direction",
      "/manoeuvres/0/delay",
      "/manoeuvres/0/delay_s",
      "/manoeuvres/1/bank_deg",
      "/manoeuvres/2/alpha_change_deg",
      "/manoeuvres/2/fall_time_s",
  };
  CHECK(paths == expected);
  CHECK(problems.size() == expected.size());
  const auto database = std::find_if(problems.begin(), problems.end(),
                                     [](const auto& p) { return p.path == "/aircraft/database"; });
  REQUIRE(database != problems.end());
  CHECK_THAT(database->message, Contains("did you mean \"windtunnel\"?"));
  CHECK_THAT(database->allowed, Equals("\"windtunnel\" or \"flighttest\""));
}

TEST_CASE("a JSON syntax error names the line and column", "[scenario]") {
  struct Case {
    const char* text;
    int line;
    int column;
    const char* fragment;
  };
  // Positions counted by hand: the column of the character the parser
  // stopped at.
  const Case cases[] = {
      {"{\n  \"title\": \"x\",\n  \"aircraft\" {}\n}", 3, 14, "expected ':'"},
      {"{\"a\": 1,\n}", 2, 1, "expected string literal"},
      {"{\n  \"a\": [1, 2\n", 3, 1, "end of input"},
      {"{\n\t\"a\": tru\n}", 2, 10, "invalid literal"},
  };
  for (const Case& c : cases) {
    std::vector<ScenarioProblem> problems;
    try {
      (void)f111::parse_scenario_text(c.text, "bad.json", problems);
      FAIL("no syntax error for " << c.text);
    } catch (const f111::ScenarioError& e) {
      REQUIRE(e.problems().size() == 1);
      const ScenarioProblem& p = e.problems().front();
      CHECK(p.line == c.line);
      CHECK(p.column == c.column);
      CHECK_THAT(p.message, Contains("JSON syntax error"));
      CHECK_THAT(p.message, Contains(c.fragment));
      CHECK_THAT(std::string(e.what()),
                 Contains("bad.json:" + std::to_string(c.line) + ":" + std::to_string(c.column)));
    }
  }
}

TEST_CASE("a key given twice is a problem, not a silent overwrite", "[scenario]") {
  std::vector<ScenarioProblem> problems;
  const json d = f111::parse_scenario_text(R"({"aircraft": {"mass_kg": 1, "mass_kg": 2},
    "manoeuvres": [{"type": "a"}, {"type": "b", "x": [{"k": 1, "k": 2}], "type": "c"}]})",
                                           "dup.json", problems);
  REQUIRE(problems.size() == 3);
  CHECK(problems[0].path == "/aircraft/mass_kg");
  CHECK(problems[1].path == "/manoeuvres/1/x/0/k");
  CHECK(problems[2].path == "/manoeuvres/1/type");
  CHECK(d["aircraft"]["mass_kg"] == 2);
}

TEST_CASE("a problem line reads FILE: /pointer: message; allowed: ...", "[scenario]") {
  CHECK(
      f111::format_scenario_problem("s.json", {"/aircraft/sweep_deg", "80 deg is out of range",
                                               "a number from 16 to 72.5 deg", 0, 0}) ==
      "s.json: /aircraft/sweep_deg: 80 deg is out of range; allowed: a number from 16 to 72.5 deg");
  CHECK(
      f111::format_scenario_problem("s.json", {"", "JSON syntax error: x", "valid JSON", 3, 14}) ==
      "s.json:3:14: JSON syntax error: x; allowed: valid JSON");
  CHECK(f111::format_scenario_problem("s.json", {"", "expected an object", "", 0, 0}) ==
        "s.json: (document): expected an object");
}

TEST_CASE("the nearest known name is offered only when it is plausibly meant", "[scenario]") {
  const std::vector<std::string> keys = {"mass_kg", "sweep_deg", "database", "data_dir",
                                         "drag_index"};
  CHECK(f111::nearest_name("sweep", keys) == "sweep_deg");
  CHECK(f111::nearest_name("mas_kg", keys) == "mass_kg");
  CHECK(f111::nearest_name("Mass_KG", keys) == "mass_kg");
  CHECK(f111::nearest_name("databse", keys) == "database");
  CHECK(f111::nearest_name("dragindex", keys) == "drag_index");
  CHECK(f111::nearest_name("altitude", keys).empty());
  CHECK(f111::nearest_name("x", keys).empty());
}

TEST_CASE("load_scenario reports a file that is not there", "[scenario]") {
  try {
    (void)f111::load_scenario("/no/such/scenario.json");
    FAIL("no error");
  } catch (const f111::ScenarioError& e) {
    REQUIRE(e.problems().size() == 1);
    CHECK(e.problems()[0].message == "no such file");
    CHECK(e.file() == "/no/such/scenario.json");
  }
}

TEST_CASE("a ScenarioError is an InputError listing every problem", "[scenario]") {
  const std::vector<ScenarioProblem> problems = {
      {"/aircraft/mass_kg", "50000 kg is out of range", "a number from 22600 to 40800 kg", 0, 0},
      {"/units", "unknown value \"si\"", "\"SI\" or \"British\"", 0, 0}};
  try {
    throw f111::ScenarioError("s.json", problems);
  } catch (const f111::InputError& e) {
    CHECK(std::string(e.what()) ==
          "s.json: /aircraft/mass_kg: 50000 kg is out of range; allowed: a number from 22600 to "
          "40800 kg\n"
          "s.json: /units: unknown value \"si\"; allowed: \"SI\" or \"British\"");
    CHECK(e.detail().source == "s.json");
    CHECK(e.detail().field == "/aircraft/mass_kg");
    CHECK(e.detail().problem == "50000 kg is out of range (and 1 more problems)");
  }
}
