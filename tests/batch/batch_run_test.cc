#include "f111/batch/batch_run.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "f111/batch/matrix.h"
#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/aircraft_database.h"

namespace f111 {
namespace {

using json = nlohmann::json;

const std::filesystem::path kSourceDir = F111_TEST_SOURCE_DIR;
const std::filesystem::path kBinaryDir = F111_TEST_BINARY_DIR;

// Three short level flights; Mach 1.6 at 2000 ft needs more thrust than
// maximum afterburner gives (the trim fails), the others fly.
Matrix three_case_matrix() {
  std::ifstream in(kSourceDir / "data/scenarios/table08_throttle_step.json");
  json base = json::parse(in);
  base.erase("$schema");
  base["manoeuvres"][0]["delay_s"] = 0.5;
  base["manoeuvres"][0]["duration_s"] = 1.0;
  const json document = {
      {"base", base},
      {"axes", {{{"name", "mach"}, {"pointer", "/trim/mach"}, {"values", {0.7, 1.6, 0.8}}}}},
      {"figures",
       {{{"name", "V_end"}, {"manoeuvre", 1}, {"column", "tas_mps"}},
        {{"name", "h_end_ft"}, {"manoeuvre", 1}, {"column", "h_ft"}},
        {{"name", "V_start_kn"}, {"column", "tas_mps"}, {"at", {{"time_s", 0}}}, {"units", "kn"}},
        {{"name", "V_end_kn"}, {"manoeuvre", 1}, {"column", "tas_mps"}, {"units", "kn"}},
        {{"name", "V_gain_kn"}, {"difference", {"V_end_kn", "V_start_kn"}}},
        {{"name", "t_at_h_3000ft"},
         {"column", "t_s"},
         {"at", {{"column", "h_ft"}, {"crosses", 3000}}}}}}};
  return parse_matrix(document, kSourceDir / "data/scenarios/matrix.json");
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("a case whose trim fails is recorded and does not stop the others", "[batch]") {
  const Matrix matrix = three_case_matrix();
  const std::vector<BatchCase> cases = expand_cases(matrix);
  const std::filesystem::path out = kBinaryDir / "test_output/batch/three_cases";
  std::filesystem::remove_all(out);
  int calls = 0;
  const std::vector<CaseResult> results =
      run_batch(matrix, cases, {out, 2, {}, {}}, [&](int done, int total, const CaseResult&) {
        ++calls;
        CHECK(done == calls);
        CHECK(total == 3);
      });
  CHECK(calls == 3);
  REQUIRE(results.size() == 3);
  CHECK(results[0].ok);
  CHECK_FALSE(results[1].ok);
  CHECK(results[1].reason.find("insufficient thrust") != std::string::npos);
  CHECK(results[2].ok);
  // The trimmed speed held by the altitude-hold flight: Mach times the
  // speed of sound at 2000 ft (B8: a = sqrt(1.4 * 287.05 * T), T = 284.19 K).
  const double sound_mps = std::sqrt(1.4 * 287.05 * (288.15 - 0.0019812 * 2000.0));
  REQUIRE(results[2].figures[0].has_value());
  CHECK(*results[2].figures[0] == Approx(0.8 * sound_mps).epsilon(0.01));
  CHECK(*results[2].figures[1] == Approx(2000.0).margin(5.0));
  CHECK_FALSE(results[1].figures[0].has_value());
  // At t = 0 the trimmed speed, in knots (1 kn = 1852/3600 m/s); the altitude hold keeps the
  // speed, so the gain over the manoeuvre is small, and the flight never climbs to 3000 ft.
  REQUIRE(results[2].figures[2].has_value());
  CHECK(*results[2].figures[2] == Approx(0.8 * sound_mps * 3600.0 / 1852.0).epsilon(0.01));
  CHECK(*results[2].figures[3] == Approx(*results[2].figures[0] * 3600.0 / 1852.0));
  CHECK(*results[2].figures[4] == Approx(*results[2].figures[3] - *results[2].figures[2]));
  CHECK(std::abs(*results[2].figures[4]) < 5.0);
  CHECK_FALSE(results[2].figures[5].has_value());
  for (const CaseResult& result : results) {
    CHECK(std::filesystem::is_regular_file(out / result.id / "scenario.json"));
  }
  CHECK(std::filesystem::file_size(out / results[2].id / "all.csv") > 1000);
  CHECK(json::parse(read(out / results[2].id / "summary.json"))["status"] == "ok");

  std::ostringstream index;
  write_index_csv(index, matrix, results);
  std::istringstream lines(index.str());
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  CHECK(header ==
        "case_id,mach,status,reason,V_end,h_end_ft,V_start_kn,V_end_kn,V_gain_kn,t_at_h_3000ft");
  CHECK(first.rfind("001-0.7,0.7,ok,,", 0) == 0);
  CHECK(second.rfind("002-1.6,1.6,failed,", 0) == 0);
  CHECK(second.substr(second.size() - 2) == ",,");  // no figures for a failed case
}

TEST_CASE("shard indexes merge into the whole index in case order", "[batch]") {
  const Matrix matrix = three_case_matrix();
  const std::vector<BatchCase> cases = expand_cases(matrix);
  const std::filesystem::path out = kBinaryDir / "test_output/batch/merge";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::vector<CaseResult> all;
  for (const BatchCase& c : cases) {
    all.push_back({c.ordinal, c.id, c.labels, true, "", {1.0, 2.0, 3.0, 4.0, 1.0, {}}, 0.0});
  }
  // Case 2 failed, with a reason that spans two lines (quoted in the CSV).
  all[1].ok = false;
  all[1].reason = "trim failed: insufficient thrust,\nthrust 120 kN needed";
  all[1].figures = {{}, {}, {}, {}, {}, {}};
  // Shard 1 of 2 holds cases 1 and 3, shard 2 case 2; each row carries the
  // matrix's hash, and each ok case has its committed folder (issue 27).
  const std::string hash = matrix_hash(cases);
  for (const std::size_t ok_case : {0U, 2U}) {
    std::filesystem::create_directories(out / all[ok_case].id);
    std::ofstream(out / all[ok_case].id / "summary.json") << R"({"status": "ok"})";
  }
  write_index_file(out / index_file_name({1, 2}), matrix, {all[0], all[2]}, hash);
  CHECK_THROWS_AS(merge_shard_indexes(matrix, out, 2), InputError);  // shard 2 missing
  write_index_file(out / index_file_name({2, 2}), matrix, {all[1]});
  CHECK_THROWS_AS(merge_shard_indexes(matrix, out, 2), InputError);  // shard 2 has no hash
  write_index_file(out / index_file_name({2, 2}), matrix, {all[1]}, "0123456789abcdef");
  CHECK_THROWS_AS(merge_shard_indexes(matrix, out, 2), InputError);  // another matrix's
  write_index_file(out / index_file_name({2, 2}), matrix, {all[1], all[0]}, hash);
  CHECK_THROWS_AS(merge_shard_indexes(matrix, out, 2), InputError);  // case 1 is shard 1's
  write_index_file(out / index_file_name({2, 2}), matrix, {all[1]}, hash);
  CHECK_THROWS_AS(merge_shard_indexes(matrix, out, 1), InputError);  // index.csv into itself
  const std::vector<CaseResult> merged = merge_shard_indexes(matrix, out, 2);
  REQUIRE(merged.size() == 3);
  CHECK(merged[0].ok);
  CHECK_FALSE(merged[1].ok);
  CHECK(merged[1].reason == all[1].reason);
  CHECK(merged[2].id == all[2].id);
  std::ostringstream whole;
  write_index_csv(whole, matrix, all);
  CHECK(read(out / "index.csv") == whole.str());
  CHECK(index_file_name({1, 1}) == "index.csv");
}

TEST_CASE("the matrix hash changes with any case's scenario", "[batch]") {
  const Matrix matrix = three_case_matrix();
  std::vector<BatchCase> cases = expand_cases(matrix);
  const std::string hash = matrix_hash(cases);
  CHECK(hash.size() == 16);
  CHECK(matrix_hash(expand_cases(matrix)) == hash);
  cases[2].scenario["aircraft"]["sweep_deg"] = 30;
  CHECK(matrix_hash(cases) != hash);
  cases = expand_cases(matrix);
  cases.pop_back();
  CHECK(matrix_hash(cases) != hash);
}

TEST_CASE("the model cache holds at most its capacity, dropping the least recently used",
          "[batch]") {
  const auto database = std::make_shared<const AircraftDatabase>(
      AircraftDatabase::load(default_data_dir() / "database", "windtunnel"));
  const auto config = [](double drag_index) {
    AircraftConfig c;
    c.weapons_drag_index = drag_index;
    return c;
  };
  ModelCache cache(3);
  const auto first = cache.get(database, config(0));
  CHECK(cache.get(database, config(0)) == first);  // a hit builds nothing
  const auto second = cache.get(database, config(1));
  cache.get(database, config(2));
  CHECK(cache.size() == 3);
  CHECK(cache.get(database, config(0)) == first);  // now the most recent
  cache.get(database, config(3));                  // drops drag index 1, the least recent
  CHECK(cache.size() == 3);
  CHECK(cache.get(database, config(0)) == first);
  CHECK(cache.get(database, config(1)) != second);  // rebuilt
  for (int i = 10; i < 200; ++i) cache.get(database, config(i));
  CHECK(cache.size() == 3);
  CHECK(ModelCache().capacity() == ModelCache::kDefaultCapacity);
}

TEST_CASE("csv fields with commas or quotes are quoted", "[batch]") {
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("a, b") == "\"a, b\"");
  CHECK(csv_field("say \"x\"") == "\"say \"\"x\"\"\"");
}

}  // namespace
}  // namespace f111
