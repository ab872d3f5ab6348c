#include "f111/batch/report.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "f111/batch/matrix.h"
#include "f111/common/error.h"
#include "matrix_fixture.h"

namespace f111 {
namespace {

using json = nlohmann::json;

using test::base_scenario;
using test::kMatrixFile;
using test::kSourceDir;
const std::filesystem::path kBinaryDir = F111_TEST_BINARY_DIR;

// Two axes (mass x mach), figures in knots and feet, a loss figure and a table of it.
json study_like_document() {
  return {{"base", base_scenario()},
          {"axes",
           {{{"name", "mass"},
             {"pointer", "/aircraft/mass_kg"},
             {"values", {25000, 30000}},
             {"labels", {"light", "heavy"}}},
            {{"name", "mach"}, {"pointer", "/trim/mach"}, {"values", {0.7, 0.8}}}}},
          {"figures",
           {{{"name", "v0_kn"}, {"column", "tas_mps"}, {"at", {{"time_s", 0}}}, {"units", "kn"}},
            {{"name", "v1_kn"}, {"column", "tas_mps"}, {"manoeuvre", 1}, {"units", "kn"}},
            {{"name", "x_ft"}, {"column", "xe_m"}, {"manoeuvre", 1}, {"units", "ft"}},
            {{"name", "lost_kn"}, {"difference", {"v0_kn", "v1_kn"}}}}},
          {"tables",
           {{{"name", "loss"},
             {"title", "Speed lost"},
             {"rows", "mass"},
             {"columns", "mach"},
             {"cells", {{{"figure", "lost_kn"}, {"heading", "lost"}}, "v0_kn"}},
             {"digits", 2}}}}};
}

bool mentions(const std::vector<ScenarioProblem>& problems, const std::string& path,
              const std::string& text) {
  return std::any_of(problems.begin(), problems.end(), [&](const ScenarioProblem& p) {
    return p.path == path && p.message.find(text) != std::string::npos;
  });
}

TEST_CASE("figure units convert from the column's unit by the units.h factors", "[batch]") {
  const Matrix matrix = parse_matrix(study_like_document(), kMatrixFile);
  REQUIRE(matrix.figures.size() == 4);
  // 1 kn = 1852 m per hour; 1 ft = 0.3048 m.
  CHECK(matrix.figures[0].units == "kn");
  CHECK(matrix.figures[0].scale == Approx(3600.0 / 1852.0));
  CHECK(matrix.figures[0].kind == MatrixFigure::Kind::kEvent);
  CHECK(matrix.figures[0].at.column == "t_s");
  CHECK(matrix.figures[2].scale == Approx(1.0 / 0.3048));
  CHECK(matrix.figures[3].kind == MatrixFigure::Kind::kDifference);
  CHECK(matrix.figures[3].difference == std::array<std::size_t, 2>{0, 1});
  CHECK(matrix.figures[3].units == "kn");
  REQUIRE(matrix.tables.size() == 1);
  CHECK(matrix.tables[0].rows_axis == 0);
  CHECK(matrix.tables[0].columns_axis == 1);
  CHECK(matrix.tables[0].cells[1].heading == "v0_kn");
}

TEST_CASE("bad event figures, differences and tables are each named", "[batch]") {
  json document = study_like_document();
  document["figures"].push_back(
      {{"name", "bad_unit"}, {"column", "tas_mps"}, {"manoeuvre", 1}, {"units", "ft"}});
  document["figures"].push_back({{"name", "mixed"}, {"difference", {"v0_kn", "x_ft"}}});
  document["figures"].push_back({{"name", "later"}, {"difference", {"v0_kn", "nope"}}});
  document["figures"].push_back(
      {{"name", "two_kinds"}, {"column", "tas_mps"}, {"at", {{"time_s", 1}, {"crosses", 2}}}});
  document["figures"].push_back({{"name", "bad_dir"},
                                 {"column", "tas_mps"},
                                 {"at", {{"column", "h_ft"}, {"crosses", 1}, {"direction", "u"}}}});
  document["figures"].push_back(
      {{"name", "both"}, {"column", "tas_mps"}, {"manoeuvre", 1}, {"at", {{"time_s", 1}}}});
  document["tables"].push_back(
      {{"name", "same"}, {"rows", "mass"}, {"columns", "mass"}, {"cells", {"v0_kn"}}});
  document["tables"].push_back(
      {{"name", "index"}, {"rows", "mass"}, {"columns", "mach"}, {"cells", {"unknown"}}});
  const std::vector<ScenarioProblem> problems = validate_matrix(document, kMatrixFile);
  CHECK(mentions(problems, "/figures/4/units", "is not a unit column 'tas_mps' converts to"));
  CHECK(mentions(problems, "/figures/5/difference", "'v0_kn' is in 'kn' but 'x_ft' in 'ft'"));
  CHECK(mentions(problems, "/figures/6/difference/1", "not a figure declared before"));
  CHECK(mentions(problems, "/figures/7/at", "needs exactly one of crosses, extremum, time_s"));
  CHECK(mentions(problems, "/figures/8/at/direction", "not allowed"));
  CHECK(mentions(problems, "/figures/9", "needs exactly one of manoeuvre and at"));
  CHECK(mentions(problems, "/tables/1/columns", "the same axis as rows"));
  CHECK(mentions(problems, "/tables/2/name", "'index' is not a file name stem"));
  CHECK(mentions(problems, "/tables/2/cells/0", "'unknown' is not a figure"));
}

TEST_CASE("a table needs every other axis fixed to one label", "[batch]") {
  json document = study_like_document();
  document["axes"].push_back(
      {{"name", "h"}, {"pointer", "/trim/altitude_ft"}, {"values", {1000, 2000}}});
  CHECK(mentions(validate_matrix(document, kMatrixFile), "/tables/0/where",
                 "axis 'h' is neither rows, columns nor fixed"));
  document["tables"][0]["where"] = {{"h", "2000"}};
  CHECK(validate_matrix(document, kMatrixFile).empty());
}

TEST_CASE("csv records keep quoted commas, quotes and line breaks", "[batch]") {
  const auto records = parse_csv("a,\"b, c\",\"say \"\"x\"\"\"\r\n1,\"two\nlines\",\n3");
  REQUIRE(records.size() == 3);
  CHECK(records[0] == std::vector<std::string>{"a", "b, c", "say \"x\""});
  CHECK(records[1] == std::vector<std::string>{"1", "two\nlines", ""});
  CHECK(records[2] == std::vector<std::string>{"3"});
}

// light-0.7 ok (lost 12.345 kn), light-0.8 failed, heavy-0.7 not in the results (excluded),
// heavy-0.8 ok but never reached its event.
std::vector<CaseResult> hand_results() {
  return {{1, "001-light-0.7", {"light", "0.7"}, true, "", {500.0, 487.655, 1.0, 12.345}, 0.0},
          {2, "002-light-0.8", {"light", "0.8"}, false, "trim failed, badly", {{}, {}, {}, {}}, 0},
          {4, "004-heavy-0.8", {"heavy", "0.8"}, true, "", {510.0, {}, 2.0, {}}, 0.0}};
}

TEST_CASE("tables place each case's figure at its row and column labels", "[batch]") {
  const Matrix matrix = parse_matrix(study_like_document(), kMatrixFile);
  const MatrixTable& table = matrix.tables[0];
  CHECK(table_csv(matrix, table, hand_results()) ==
        "mass,lost_kn:0.7,lost_kn:0.8,v0_kn:0.7,v0_kn:0.8\n"
        "light,12.345,failed,500,failed\n"
        "heavy,,not reached,,510\n");
  CHECK(table_markdown(matrix, table, hand_results()) ==
        "Speed lost\n\n"
        "| mass | lost 0.7 | lost 0.8 | v0_kn 0.7 | v0_kn 0.8 |\n"
        "|---|---|---|---|---|\n"
        "| light | 12.35 | failed | 500.00 | failed |\n"
        "| heavy | — | not reached | — | 510.00 |\n");
}

TEST_CASE("the tables are made from the index file as written", "[batch]") {
  const Matrix matrix = parse_matrix(study_like_document(), kMatrixFile);
  const std::filesystem::path out = kBinaryDir / "test_output/batch/report";
  std::filesystem::remove_all(out);
  CHECK_THROWS_AS(write_tables(matrix, out), InputError);  // no index yet
  write_index_file(out / "index.csv", matrix, hand_results());
  const std::vector<CaseResult> read = read_index_file(out / "index.csv", matrix);
  REQUIRE(read.size() == 3);
  CHECK(read[1].reason == "trim failed, badly");
  CHECK_FALSE(read[1].ok);
  CHECK(read[2].ordinal == 4);
  CHECK(read[2].labels == std::vector<std::string>{"heavy", "0.8"});
  CHECK_FALSE(read[2].figures[1].has_value());
  CHECK(*read[0].figures[3] == 12.345);
  const auto written = write_tables(matrix, out);
  REQUIRE(written.size() == 2);
  std::ifstream in(out / "loss.csv");
  std::ostringstream text;
  text << in.rdbuf();
  CHECK(text.str() == table_csv(matrix, matrix.tables[0], hand_results()));
}

TEST_CASE("an index of another matrix is refused", "[batch]") {
  const Matrix matrix = parse_matrix(study_like_document(), kMatrixFile);
  const std::filesystem::path out = kBinaryDir / "test_output/batch/report_other";
  std::filesystem::create_directories(out);
  std::ofstream(out / "index.csv") << "case_id,mach,status,reason\n001-0.7,0.7,ok,\n";
  CHECK_THROWS_AS(read_index_file(out / "index.csv", matrix), InputError);
}

TEST_CASE("plot scripts are looked for beside the executable, as in an install", "[batch]") {
  const auto candidates = plot_script_candidates("f111sim-plot-study");
  REQUIRE(candidates.size() == 1);
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  CHECK(candidates[0] == exe.parent_path() / "f111sim-plot-study");
  // The build tree's bin/ links the source tree's script, as an install copies it.
  REQUIRE(std::filesystem::is_regular_file(candidates[0]));
  CHECK(std::filesystem::equivalent(candidates[0], kSourceDir / "scripts/f111sim-plot-study"));
}

}  // namespace
}  // namespace f111
