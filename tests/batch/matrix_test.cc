#include "f111/batch/matrix.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "f111/common/error.h"
#include "f111/scenario/scenario.h"
#include "matrix_fixture.h"

namespace f111 {
namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;

using test::base_scenario;
using test::kMatrixFile;
using test::kSourceDir;

json matrix_with(json axes) { return {{"base", base_scenario()}, {"axes", std::move(axes)}}; }

json mass_mach_axes() {
  return json::array(
      {{{"name", "mass"}, {"pointer", "/aircraft/mass_kg"}, {"values", {25000, 30000, 35000}}},
       {{"name", "mach"}, {"pointer", "/trim/mach"}, {"values", {0.7, 0.8}}}});
}

bool mentions(const std::vector<ScenarioProblem>& problems, const std::string& path,
              const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const ScenarioProblem& p) {
    return p.path == path && p.message.find(text) != std::string::npos;
  });
}

TEST_CASE("the cases are the full product of the axes, the last varying fastest", "[batch]") {
  const Matrix matrix = parse_matrix(matrix_with(mass_mach_axes()), kMatrixFile);
  const std::vector<BatchCase> cases = expand_cases(matrix);
  REQUIRE(cases.size() == 3 * 2);
  const double masses[] = {25000, 25000, 30000, 30000, 35000, 35000};
  const double machs[] = {0.7, 0.8, 0.7, 0.8, 0.7, 0.8};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CHECK(cases[i].ordinal == static_cast<int>(i + 1));
    CHECK(cases[i].scenario[Pointer("/aircraft/mass_kg")].get<double>() == masses[i]);
    CHECK(cases[i].scenario[Pointer("/trim/mach")].get<double>() == machs[i]);
    // Everything the axes do not touch is the base's.
    CHECK(cases[i].scenario["manoeuvres"] == base_scenario()["manoeuvres"]);
  }
  CHECK(cases[3].id == "004-30000-0.8");
}

TEST_CASE("include-only and exclude rules keep the listed combinations", "[batch]") {
  json document = matrix_with(mass_mach_axes());
  document["include_only"] = {{{"mass", {"25000", "35000"}}}, {{"mach", "0.8"}}};
  document["exclude"] = {{{"mass", "35000"}, {"mach", "0.7"}}};
  const std::vector<BatchCase> cases = expand_cases(parse_matrix(document, kMatrixFile));
  std::set<std::pair<std::string, std::string>> kept;
  for (const BatchCase& c : cases) kept.insert({c.labels[0], c.labels[1]});
  // Included: 25000 x both, 35000 x both, and 30000 x 0.8; then 35000 x 0.7 excluded.
  const std::set<std::pair<std::string, std::string>> expected = {
      {"25000", "0.7"}, {"25000", "0.8"}, {"30000", "0.8"}, {"35000", "0.8"}};
  CHECK(kept == expected);
  // Ordinals number the kept cases only.
  CHECK(cases.back().ordinal == 4);
}

TEST_CASE("a patch axis varies several fields together, later axes overriding", "[batch]") {
  json axes =
      json::array({{{"name", "profile"},
                    {"labels", {"up", "down"}},
                    {"patches",
                     {{{"/manoeuvres/0/throttle_change", 2.0}, {"/manoeuvres/0/hold_s", 10}},
                      {{"/manoeuvres/0/throttle_change", -1.0}, {"/manoeuvres/0/hold_s", 5}}}}},
                   {{"name", "mass"}, {"pointer", "/aircraft/mass_kg"}, {"values", {26000, 31000}}},
                   {{"name", "late"},
                    {"patches", {{{"/manoeuvres/0/hold_s", 7}}, {{"/aircraft/sweep_deg", 30}}}}}});
  const std::vector<BatchCase> cases = expand_cases(parse_matrix(matrix_with(axes), kMatrixFile));
  REQUIRE(cases.size() == 8);
  for (const BatchCase& c : cases) {
    const json& m = c.scenario["manoeuvres"][0];
    const bool up = c.labels[0] == "up";
    CHECK(m["throttle_change"].get<double>() == (up ? 2.0 : -1.0));
    const bool late_hold = c.labels[2] == "1";
    CHECK(m["hold_s"].get<double>() == (late_hold ? 7.0 : (up ? 10.0 : 5.0)));
    CHECK(c.scenario["aircraft"]["sweep_deg"].get<double>() == (late_hold ? 55.0 : 30.0));
  }
}

TEST_CASE("shards partition the cases exactly, round-robin", "[batch]") {
  json axes = mass_mach_axes();
  axes.push_back({{"name", "altitude"},
                  {"pointer", "/trim/altitude_ft"},
                  {"values", {1000, 2000, 3000, 4000, 5000}}});
  const std::vector<BatchCase> cases = expand_cases(parse_matrix(matrix_with(axes), kMatrixFile));
  REQUIRE(cases.size() == 30);
  for (int count = 1; count <= 8; ++count) {
    std::multiset<int> seen;
    for (int k = 1; k <= count; ++k) {
      const std::vector<BatchCase> shard = select_shard(cases, {k, count});
      // 30 cases over `count` shards: each has the floor or the ceiling.
      CHECK(shard.size() >= 30 / static_cast<std::size_t>(count));
      CHECK(shard.size() <= (30 + static_cast<std::size_t>(count) - 1) / count);
      for (const BatchCase& c : shard) {
        CHECK((c.ordinal - 1) % count == k - 1);
        seen.insert(c.ordinal);
      }
    }
    CHECK(seen.size() == 30);
    CHECK(std::set<int>(seen.begin(), seen.end()).size() == 30);
  }
}

TEST_CASE("parse_shard reads K/N and rejects anything else", "[batch]") {
  const Shard shard = parse_shard("3/8");
  CHECK(shard.index == 3);
  CHECK(shard.count == 8);
  for (const char* bad : {"0/4", "5/4", "3", "a/b", "2/0", "1/2x", "/2"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_shard(bad), InputError);
  }
}

TEST_CASE("a pointer that does not resolve names the axis and the pointer", "[batch]") {
  json axes = mass_mach_axes();
  axes[0]["pointer"] = "/aircraft/mas_kg";
  axes[1]["patches"] = json::array({{{"/manoeuvres/3/delay_s", 1}}});
  const std::vector<ScenarioProblem> problems = validate_matrix(matrix_with(axes), kMatrixFile);
  CHECK(mentions(problems, "/axes/0/pointer", "axis 'mass': pointer '/aircraft/mas_kg'"));
  CHECK(mentions(problems, "/axes/1", "axis 'mach' has both pointer and patches"));
  CHECK_THROWS_AS(parse_matrix(matrix_with(axes), kMatrixFile), ScenarioError);
}

TEST_CASE("every structural problem is reported at once", "[batch]") {
  json document = matrix_with(mass_mach_axes());
  document["colour"] = "red";
  document["axes"][1]["labels"] = {"x"};
  document["exclude"] = {{{"speed", "1"}}};
  document["figures"] = {{{"name", "V"}, {"manoeuvre", 1}, {"column", "tas_kn"}}};
  const std::vector<ScenarioProblem> problems = validate_matrix(document, kMatrixFile);
  CHECK(mentions(problems, "/colour", "unknown key 'colour'"));
  CHECK(mentions(problems, "/axes/1/labels", "is not one string per value"));
  CHECK(mentions(problems, "/exclude/0/speed", "'speed' is not an axis"));
  CHECK(mentions(problems, "/figures/0/column", "\"tas_kn\""));
  CHECK(problems.size() == 4);
}

TEST_CASE("a range of whole numbers is a compact axis (e.g. seeds)", "[batch]") {
  json axes = json::array({{{"name", "mass"},
                            {"pointer", "/aircraft/mass_kg"},
                            {"values", {{"from", 25000}, {"count", 3}}}}});
  const std::vector<BatchCase> cases = expand_cases(parse_matrix(matrix_with(axes), kMatrixFile));
  REQUIRE(cases.size() == 3);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CHECK(cases[i].scenario[Pointer("/aircraft/mass_kg")] == json(25000 + i));
    CHECK(cases[i].labels[0] == std::to_string(25000 + i));
  }
  CHECK(cases[2].id == "003-25002");
}

TEST_CASE("a bad range names the field and what is allowed", "[batch]") {
  auto problems_for = [](json range) {
    json axes = json::array(
        {{{"name", "seed"}, {"pointer", "/aircraft/mass_kg"}, {"values", std::move(range)}}});
    return validate_matrix(matrix_with(axes), kMatrixFile);
  };
  CHECK(mentions(problems_for({{"from", -1}, {"count", 3}}), "/axes/0/values/from", "-1"));
  CHECK(mentions(problems_for({{"from", 1}, {"count", 0}}), "/axes/0/values/count", "0"));
  CHECK(mentions(problems_for({{"from", 1.5}, {"count", 2}}), "/axes/0/values/from", "1.5"));
  // Issue 27: a whole number written as a double is a whole number (3e9, a seed).
  const std::vector<ScenarioProblem> big = problems_for({{"from", 3e9}, {"count", 2}});
  CHECK_FALSE(mentions(big, "/axes/0/values/from", ""));
  CHECK_FALSE(mentions(big, "/axes/0/values", ""));
  CHECK(mentions(problems_for({{"from", 9007199254740993U}, {"count", 1}}), "/axes/0/values/from",
                 "9007199254740993"));
  CHECK(mentions(problems_for({{"from", 1}}), "/axes/0/values/count", "missing"));
  CHECK(mentions(problems_for({{"from", 1}, {"count", 2}, {"step", 2}}), "/axes/0/values/step",
                 "unknown key 'step'"));
  CHECK(mentions(problems_for({{"from", 1}, {"count", 200000}}), "/axes/0/values", "too many"));
}

TEST_CASE("a generated case with an invalid scenario is named", "[batch]") {
  json axes = mass_mach_axes();
  axes[0]["values"] = {30000, 99000};  // 99 000 kg is above the mass limit
  const std::vector<ScenarioProblem> problems = validate_matrix(matrix_with(axes), kMatrixFile);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "/aircraft/mass_kg");
  CHECK(problems[0].message.find("cases 003-99000-0.7, 004-99000-0.8:") == 0);
}

TEST_CASE("a base file is read relative to the matrix file", "[batch]") {
  json document = {{"base", "table08_throttle_step.json"}, {"axes", mass_mach_axes()}};
  const Matrix matrix = parse_matrix(document, kMatrixFile);
  CHECK(matrix.base_source == kSourceDir / "data/scenarios/table08_throttle_step.json");
  CHECK(validate_matrix(document, kMatrixFile).empty());
  document["base"] = "no_such_file.json";
  CHECK(mentions(validate_matrix(document, kMatrixFile), "/base", "is not a readable file"));
}

TEST_CASE("the shipped velocity bleed-off matrix has the Table 19 combinations", "[batch]") {
  const Matrix matrix = load_matrix(kSourceDir / "data/studies/velocity_bleed_off.json");
  const std::vector<BatchCase> cases = expand_cases(matrix);
  // Table 19: three cases with B, C, D; four with A-D; two with C, D.
  CHECK(cases.size() == 3 * 3 + 4 * 4 + 2 * 2);
  for (const BatchCase& c : cases) {
    const std::string& profile = c.labels[0];
    const std::string& table_case = c.labels[1];
    if (table_case == "4" || table_case == "7") CHECK((profile == "C" || profile == "D"));
    if (table_case == "1" || table_case == "5" || table_case == "8") CHECK(profile != "A");
  }
}

}  // namespace
}  // namespace f111
