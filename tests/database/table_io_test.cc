#include "f111/database/table_io.h"

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "database/scratch_files.h"
#include "f111/common/error.h"
#include "f111/io/table_json.h"

namespace f111 {
namespace {

using Catch::Matchers::Contains;
using nlohmann::json;

constexpr const char* kSource = "data/test_tables.json";

std::filesystem::path scratch_dir() { return test::scratch_dir("database_table_io"); }
using test::read_text;
using test::write_text;

// A valid document: a 3-D table (sweep x mach x alpha = 2 x 3 x 2), a 1-D
// table and a 0-D constant.
json valid_document() {
  return json::parse(R"({
    "format": "f111sim-tables/1",
    "variant": "windtunnel",
    "description": "test tables",
    "provenance": "hand-written for the tests",
    "metadata": {"generator": "none", "revision": 3},
    "tables": {
      "CL": {
        "description": "Static total lift coefficient",
        "units": "1",
        "axes": [
          {"name": "sweep_deg", "units": "deg", "breakpoints": [16, 26]},
          {"name": "mach", "breakpoints": [0.2, 0.6, 0.9]},
          {"name": "alpha_deg", "breakpoints": [0, 10]}
        ],
        "data": [0.0, 0.8, 0.1, 0.9, 0.2, 1.0,
                 0.0, 0.7, 0.1, 0.8, 0.2, 0.9]
      },
      "T": {"units": "lbf", "axes": [{"name": "throttle", "breakpoints": [1, 15]}],
            "data": [0, 12000]},
      "Kconst": {"units": "1", "axes": [], "data": [2.5]}
    }
  })");
}

std::string parse_error(const json& document) {
  try {
    (void)parse_table_set(document, kSource);
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("expected an InputError for " << document.dump());
  return {};
}

std::string load_error(const std::filesystem::path& file) {
  try {
    (void)load_table_set(file);
  } catch (const InputError& error) {
    return error.what();
  }
  FAIL("expected an InputError loading " << file);
  return {};
}

TEST_CASE("a valid document parses into tables with the file's metadata", "[table_io]") {
  const TableSet set = parse_table_set(valid_document(), kSource);
  CHECK(set.source() == kSource);
  CHECK(set.variant() == "windtunnel");
  CHECK(set.description() == "test tables");
  CHECK(set.provenance() == "hand-written for the tests");
  CHECK(table_metadata(set).at("revision") == 3);
  CHECK(set.names() == std::vector<std::string>{"CL", "Kconst", "T"});

  const Table& cl = set.at("CL");
  CHECK(cl.description() == "Static total lift coefficient");
  REQUIRE(cl.dimensions() == 3);
  CHECK(cl.axes()[0].kind == AxisKind::kSweepDeg);
  CHECK(cl.axes()[1].breakpoints == std::vector<double>{0.2, 0.6, 0.9});
  // data[sweep 1][mach 2][alpha 1] is the last value.
  CHECK(cl.lookup(std::vector<double>{26.0, 0.9, 10.0}) == 0.9);
  // data[0][1][1] = 0.9; at alpha 5 between 0.1 and 0.9: 0.5.
  CHECK(cl.lookup(std::vector<double>{16.0, 0.6, 5.0}) == Approx(0.5).epsilon(1e-15));
  CHECK(set.at("T").lookup(std::vector<double>{8.0}) == Approx(6000.0).epsilon(1e-15));
  CHECK(set.at("Kconst").lookup({}) == 2.5);
  CHECK(set.at("T").description().empty());
}

TEST_CASE("a missing table is an error naming the file and the table", "[table_io]") {
  const TableSet set = parse_table_set(valid_document(), kSource);
  try {
    (void)set.at("Cmq");
    FAIL("expected an InputError");
  } catch (const InputError& error) {
    CHECK(error.detail().source == kSource);
    CHECK_THAT(std::string(error.what()), Contains("Cmq"));
  }
}

struct BadCase {
  const char* what;
  std::function<void(json&)> mutate;
  std::vector<std::string> fragments;
};

TEST_CASE("every validation error names the file, the place and the problem", "[table_io]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<BadCase> cases = {
      {"missing format", [](json& j) { j.erase("format"); }, {"format", "missing"}},
      {"wrong format version",
       [](json& j) { j["format"] = "f111sim-tables/2"; },
       {"format = f111sim-tables/2", "unsupported format version", "f111sim-tables/1"}},
      {"unknown format", [](json& j) { j["format"] = "aod-db"; }, {"not an f111sim table file"}},
      {"format not a string", [](json& j) { j["format"] = 1; }, {"format", "expected a string"}},
      {"unknown top-level key",
       [](json& j) { j["tabels"] = json::object(); },
       {"tabels", "unknown top-level key"}},
      {"missing tables", [](json& j) { j.erase("tables"); }, {"tables", "missing"}},
      {"tables not an object",
       [](json& j) { j["tables"] = json::array(); },
       {"tables", "expected a JSON object, got array"}},
      {"variant not a string",
       [](json& j) { j["variant"] = 2; },
       {"variant", "expected a string, got number"}},
      {"metadata not an object",
       [](json& j) { j["metadata"] = "x"; },
       {"metadata", "expected a JSON object"}},
      {"invalid table name",
       [](json& j) { j["tables"]["C L"] = j["tables"]["T"]; },
       {"tables.C L", "invalid table name"}},
      {"table not an object",
       [](json& j) { j["tables"]["CL"] = 3; },
       {"tables.CL", "expected a JSON object, got number"}},
      {"unknown table key",
       [](json& j) { j["tables"]["CL"]["unit"] = "1"; },
       {"tables.CL.unit", "unknown table key"}},
      {"missing units",
       [](json& j) { j["tables"]["CL"].erase("units"); },
       {"tables.CL.units", "missing"}},
      {"missing axes",
       [](json& j) { j["tables"]["CL"].erase("axes"); },
       {"tables.CL.axes", "missing"}},
      {"missing data",
       [](json& j) { j["tables"]["CL"].erase("data"); },
       {"tables.CL.data", "missing"}},
      {"axes not an array",
       [](json& j) { j["tables"]["CL"]["axes"] = json::object(); },
       {"tables.CL.axes", "expected an array of axes"}},
      {"axis not an object",
       [](json& j) { j["tables"]["CL"]["axes"][1] = "mach"; },
       {"tables.CL.axes[1]", "expected a JSON object, got string"}},
      {"unknown axis key",
       [](json& j) { j["tables"]["CL"]["axes"][1]["size"] = 3; },
       {"tables.CL.axes[1].size", "unknown axis key"}},
      {"missing axis name",
       [](json& j) { j["tables"]["CL"]["axes"][2].erase("name"); },
       {"tables.CL.axes[2].name", "missing"}},
      {"unknown axis name",
       [](json& j) { j["tables"]["CL"]["axes"][2]["name"] = "beta_deg"; },
       {"tables.CL.axes[2].name = beta_deg", "unknown axis name", "alpha_deg"}},
      {"axis units disagree with the name",
       [](json& j) { j["tables"]["CL"]["axes"][2]["units"] = "rad"; },
       {"tables.CL.axes[2].units = rad", "alpha_deg is in deg"}},
      {"duplicate axis",
       [](json& j) { j["tables"]["CL"]["axes"][2] = j["tables"]["CL"]["axes"][0]; },
       {"tables.CL.axes[2]", "sweep_deg appears twice"}},
      {"breakpoints not increasing",
       [](json& j) {
         j["tables"]["CL"]["axes"][1]["breakpoints"] = {0.2, 0.9, 0.6};
       },
       {"tables.CL.axes[1].breakpoints[2] = 0.6", "mach", "strictly increasing"}},
      {"empty breakpoints",
       [](json& j) { j["tables"]["T"]["axes"][0]["breakpoints"] = json::array(); },
       {"tables.T.axes[0].breakpoints", "0 breakpoints", "throttle"}},
      {"breakpoints not an array",
       [](json& j) { j["tables"]["T"]["axes"][0]["breakpoints"] = 1; },
       {"tables.T.axes[0].breakpoints", "expected an array of numbers"}},
      {"breakpoint not a number",
       [](json& j) { j["tables"]["CL"]["axes"][0]["breakpoints"][1] = "26"; },
       {"tables.CL.axes[0].breakpoints[1]", "expected a number, got string"}},
      {"non-finite breakpoint",
       [nan](json& j) { j["tables"]["CL"]["axes"][1]["breakpoints"][0] = nan; },
       {"tables.CL.axes[1].breakpoints[0]", "not finite"}},
      {"data count mismatch",
       [](json& j) { j["tables"]["CL"]["data"].erase(0); },
       {"tables.CL.data = 11 values", "need 12", "2 (sweep_deg) x 3 (mach) x 2 (alpha_deg)"}},
      {"data not an array",
       [](json& j) { j["tables"]["CL"]["data"] = 1.0; },
       {"tables.CL.data", "expected an array of numbers"}},
      {"data value not a number",
       [](json& j) { j["tables"]["CL"]["data"][7] = nullptr; },
       {"tables.CL.data[7]", "multi-index [1, 0, 1]", "got null"}},
      {"non-finite data",
       [nan](json& j) { j["tables"]["CL"]["data"][9] = nan; },
       {"tables.CL.data[9]", "flat index 9", "multi-index [1, 1, 1]", "sweep_deg[1] = 26",
        "mach[1] = 0.6", "alpha_deg[1] = 10"}},
  };
  for (const BadCase& bad : cases) {
    INFO(bad.what);
    json document = valid_document();
    bad.mutate(document);
    const std::string message = parse_error(document);
    CHECK_THAT(message, Contains(kSource));
    for (const std::string& fragment : bad.fragments) {
      CHECK_THAT(message, Contains(fragment));
    }
  }
  CHECK_THAT(parse_error(json::array()), Contains(kSource) && Contains("expected a JSON object"));
}

TEST_CASE("file errors name the file", "[table_io]") {
  const std::filesystem::path dir = scratch_dir();
  CHECK_THAT(load_error(dir / "does_not_exist.json"),
             Contains("does_not_exist.json") && Contains("no such file"));
  // A directory in the file's place is named as such (it was a raw
  // basic_filebuf::underflow exception).
  std::filesystem::create_directories(dir / "a_directory.json");
  CHECK_THAT(load_error(dir / "a_directory.json"),
             Contains("a_directory.json") && Contains("a directory"));
  // 1e999 is named by pointer, line and column.
  write_text(dir / "overflow.json",
             "{\"format\": \"f111sim-tables/1\",\n \"tables\": {\"t\": {\"data\": [1e999]}}}");
  CHECK_THAT(load_error(dir / "overflow.json"), Contains("overflow.json") &&
                                                    Contains("/tables/t/data/0") &&
                                                    Contains("line 2") && Contains("1e999"));

  write_text(dir / "broken.json", "{\"format\": \"f111sim-tables/1\", \"tables\": {");
  CHECK_THAT(load_error(dir / "broken.json"), Contains("broken.json") && Contains("parse"));

  write_text(dir / "overflow.json",
             R"({"format": "f111sim-tables/1", "tables": {"K": {"units": "1", "axes": [],
                 "data": [1e400]}}})");
  CHECK_THAT(load_error(dir / "overflow.json"), Contains("overflow.json"));

  write_text(dir / "duplicate.json",
             R"({"format": "f111sim-tables/1", "tables": {
                 "K": {"units": "1", "axes": [], "data": [1]},
                 "K": {"units": "1", "axes": [], "data": [2]}}})");
  CHECK_THAT(load_error(dir / "duplicate.json"),
             Contains("duplicate.json") && Contains("tables.K") && Contains("duplicate key"));

  write_text(dir / "bad_table.json",
             R"({"format": "f111sim-tables/1", "tables": {
                 "CY": {"units": "1", "axes": [{"name": "mach", "breakpoints": [1, 0.5]}],
                        "data": [1, 2]}}})");
  CHECK_THAT(load_error(dir / "bad_table.json"),
             Contains("bad_table.json") && Contains("tables.CY.axes[0].breakpoints[1]"));
}

TEST_CASE("a file in the generator's layout loads", "[table_io]") {
  const std::filesystem::path file = scratch_dir() / "generator_layout.json";
  write_text(file, R"({ "format": "f111sim-tables/1", "variant": "windtunnel",
    "description": "d", "provenance": "p",
    "tables": {
      "CL": { "description": "Static total lift coefficient", "units": "1",
              "axes": [ {"name": "sweep_deg", "breakpoints": [16, 26]},
                        {"name": "altitude_ft", "breakpoints": [0, 10000, 30000]} ],
              "data": [ 1, 2, 3, 4, 5, 6 ] } } })");
  const TableSet set = load_table_set(file);
  CHECK(set.source() == file.string());
  // data[1][1] = 5 and data[1][2] = 6: altitude 20000 at sweep 26 gives 5.5.
  CHECK(set.at("CL").lookup(std::vector<double>{26.0, 20000.0}) == 5.5);
}

TableSet random_set(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // Awkward numbers: no short decimal form, tiny, huge, negative zero.
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  TableSet set("generated");
  set.set_variant("flighttest");
  set.set_description("random \"quoted\" tables\nwith a newline");
  set.set_provenance("seed " + std::to_string(seed));
  set_table_metadata(set, {{"b", 1}, {"a", {{"nested", 0.1}}}});
  std::vector<double> data(std::size_t{4} * 3 * 5);
  for (double& v : data) {
    v = value(rng) * std::pow(10.0, value(rng) * 30.0);
  }
  data[0] = 1.0 / 3.0;
  data[1] = 5e-324;
  data[2] = -0.0;
  data[3] = 1e300;
  data[4] = 0.1;
  set.add(Table("Clda", "per_deg",
                {TableAxis{AxisKind::kAltitudeFt, {0.0, 10000.0, 25000.0, 50000.0}},
                 TableAxis{AxisKind::kMach, {0.2, 0.7, 1.0 / 3.0 + 1.0}},
                 TableAxis{AxisKind::kAileronDeg, {-20.0, -7.5, 0.0, 7.5, 20.0}}},
                data, "rolling moment due to aileron"));
  set.add(Table("mf", "lb/h", {TableAxis{AxisKind::kThrottle, {1.0, 2.5, 15.0}}},
                {1000.0, 2000.5, 30000.0}));
  set.add(Table("K", "1", {}, {-2.25}));
  return set;
}

TEST_CASE("save then load gives back the same tables, bit for bit", "[table_io]") {
  const TableSet original = random_set(42);
  const std::filesystem::path file = scratch_dir() / "round_trip.json";
  save_table_set(original, file);
  const TableSet loaded = load_table_set(file);
  CHECK(loaded == original);
  const std::span<const double> a = original.at("Clda").data();
  const std::span<const double> b = loaded.at("Clda").data();
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE(std::bit_cast<std::uint64_t>(a[i]) == std::bit_cast<std::uint64_t>(b[i]));
  }
  CHECK(table_metadata(loaded) == table_metadata(original));
  CHECK(loaded.description() == original.description());
  CHECK(to_json(loaded) == to_json(original));
  CHECK(json::parse(format_table_set(original)) == to_json(original));
  CHECK(parse_table_set(to_json(original), "memory") == original);
}

TEST_CASE("saved text is deterministic", "[table_io]") {
  const std::filesystem::path dir = scratch_dir();
  save_table_set(random_set(7), dir / "first.json");
  save_table_set(random_set(7), dir / "second.json");
  const std::string first = read_text(dir / "first.json");
  CHECK(first == read_text(dir / "second.json"));
  save_table_set(load_table_set(dir / "first.json"), dir / "third.json");
  CHECK(first == read_text(dir / "third.json"));
  CHECK(first != format_table_set(random_set(8)));
}

TEST_CASE("saved text has the documented layout", "[table_io]") {
  TableSet set("x");
  set.set_variant("windtunnel");
  set.add(Table(
      "CD", "1",
      {TableAxis{AxisKind::kSweepDeg, {16.0, 26.0}}, TableAxis{AxisKind::kMach, {0.2, 0.9, 1.2}}},
      {0.02, 0.025, 0.05, 0.021, 0.026, 0.052}, "minimum drag"));
  set.add(Table("K", "1", {}, {0.5}));
  const std::string expected =
      "{\n"
      "  \"format\": \"f111sim-tables/1\",\n"
      "  \"variant\": \"windtunnel\",\n"
      "  \"description\": \"\",\n"
      "  \"provenance\": \"\",\n"
      "  \"tables\": {\n"
      "    \"CD\": {\n"
      "      \"description\": \"minimum drag\",\n"
      "      \"units\": \"1\",\n"
      "      \"axes\": [\n"
      "        {\"name\": \"sweep_deg\", \"units\": \"deg\", \"breakpoints\": [16, 26]},\n"
      "        {\"name\": \"mach\", \"units\": \"1\", \"breakpoints\": [0.2, 0.9, 1.2]}\n"
      "      ],\n"
      "      \"data\": [\n"
      "        0.02, 0.025, 0.05,\n"
      "        0.021, 0.026, 0.052\n"
      "      ]\n"
      "    },\n"
      "    \"K\": {\n"
      "      \"description\": \"\",\n"
      "      \"units\": \"1\",\n"
      "      \"axes\": [],\n"
      "      \"data\": [0.5]\n"
      "    }\n"
      "  }\n"
      "}\n";
  CHECK(format_table_set(set) == expected);
}

TEST_CASE("an unwritable path is an InputError naming it", "[table_io]") {
  const std::filesystem::path file = scratch_dir() / "no_such_dir" / "x.json";
  try {
    save_table_set(random_set(1), file);
    FAIL("expected an InputError");
  } catch (const InputError& error) {
    CHECK_THAT(std::string(error.what()), Contains("no_such_dir"));
  }
}

}  // namespace
}  // namespace f111
