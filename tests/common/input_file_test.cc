#include "f111/common/input_file.h"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "f111/common/error.h"
#include "f111/common/output_file.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "f111_input_file_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  fs::remove_all(path);
  return path;
}

std::string problem_of(const fs::path& file) {
  try {
    (void)f111::read_input_file(file, "a test file", 1000);
  } catch (const f111::InputError& error) {
    CHECK(error.detail().source == file.string());
    return error.detail().problem;
  }
  return "";
}

}  // namespace

TEST_CASE("a number that overflows a double is named by line, column and pointer", "[common]") {
  const auto problem = f111::check_json_text("{\n  \"a\": [1, {\"b/c\": 1e999}]\n}");
  REQUIRE(problem);
  CHECK(problem->pointer == "/a/1/b~1c");
  CHECK(problem->line == 2);
  CHECK(problem->column == 20);
  CHECK_THAT(problem->message, Catch::Contains("1e999"));
  CHECK_FALSE(f111::check_json_text("{\"a\": -1.5e308, \"b\": 1e-999, \"c\": \"1e999\"}"));
  CHECK(f111::check_json_text("[-1e400]"));
}

TEST_CASE("nesting deeper than the cap is refused before parsing", "[common]") {
  CHECK_FALSE(f111::check_json_text(std::string(64, '[') + std::string(64, ']')));
  const auto deep = f111::check_json_text(std::string(100000, '['));
  REQUIRE(deep);
  CHECK_THAT(deep->message, Catch::Contains("nested more than 64"));
  CHECK(deep->column == 65);
  // Brackets inside strings do not count.
  CHECK_FALSE(f111::check_json_text("[\"" + std::string(1000, '[') + "\"]"));
}

TEST_CASE("a NUL byte is found in and outside strings", "[common]") {
  using namespace std::string_literals;
  const auto in_value = f111::check_json_text("{\"a\": 1,\n \"b\": \"x\0y\"}"s);
  REQUIRE(in_value);
  CHECK(in_value->line == 2);
  CHECK(in_value->pointer == "/b");
  CHECK(f111::check_json_text("{}\0"s));
  const auto text = f111::find_nul_byte("a\nbc\0"s);
  REQUIRE(text);
  CHECK(text->line == 2);
  CHECK(text->column == 3);
}

TEST_CASE("only a regular file of bounded size is read", "[common]") {
  const fs::path dir = scratch("a_directory");
  fs::create_directories(dir);
  CHECK_THAT(problem_of(dir), Catch::Contains("directory"));
  CHECK_THAT(problem_of(scratch("missing")), Catch::Contains("no such file"));
  const fs::path fifo = scratch("fifo");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THAT(problem_of(fifo), Catch::Contains("FIFO"));
  const fs::path loop = scratch("loop");
  fs::create_symlink(loop, loop);
  CHECK_THAT(problem_of(loop), Catch::Contains("symbolic link loop"));
  const fs::path big = scratch("big");
  std::ofstream(big) << std::string(1001, 'x');
  CHECK_THAT(problem_of(big), Catch::Contains("too large"));
  const fs::path small = scratch("small");
  std::ofstream(small) << "{}";
  CHECK(f111::read_input_file(small, "a test file", 1000) == "{}");
}

TEST_CASE("an output file is written whole or the write fails naming it", "[common]") {
  const fs::path file = scratch("out.json");
  f111::write_file_atomically(file, "first\n");
  f111::write_file_atomically(file, "second\n");
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  CHECK(line == "second");
  CHECK(fs::directory_iterator(file.parent_path()) != fs::directory_iterator());
  for (const auto& entry : fs::directory_iterator(file.parent_path())) {
    CHECK(entry.path().string().find(".tmp") == std::string::npos);  // no temporary left
  }
  const fs::path directory = scratch("summary.json");
  fs::create_directories(directory);
  CHECK_THROWS_AS(f111::write_file_atomically(directory, "x"), f111::OutputError);
  CHECK_THROWS_WITH(f111::write_file_atomically(scratch("no/such/folder/x.json"), "x"),
                    Catch::Contains("no/such/folder"));
}
