#include "f111/common/data_path.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"

namespace {

using f111::data_dir_candidates;
using f111::default_data_dir;

// Sets F111_DATA_DIR for one test and restores what was there.
class DataDirVariable {
 public:
  explicit DataDirVariable(const char* value) {
    if (const char* old = std::getenv("F111_DATA_DIR")) saved_ = old;
    if (value == nullptr) {
      ::unsetenv("F111_DATA_DIR");
    } else {
      ::setenv("F111_DATA_DIR", value, 1);
    }
  }
  ~DataDirVariable() {
    if (saved_) {
      ::setenv("F111_DATA_DIR", saved_->c_str(), 1);
    } else {
      ::unsetenv("F111_DATA_DIR");
    }
  }
  DataDirVariable(const DataDirVariable&) = delete;
  DataDirVariable& operator=(const DataDirVariable&) = delete;

 private:
  std::optional<std::string> saved_;
};

const std::filesystem::path kSourceData = std::filesystem::path(F111_TEST_SOURCE_DIR) / "data";

}  // namespace

TEST_CASE("a test binary in the build tree finds the source tree's data", "[data_path]") {
  const DataDirVariable unset(nullptr);
  CHECK(std::filesystem::equivalent(default_data_dir(), kSourceData));
  CHECK(std::filesystem::equivalent(f111::default_database_directory(), kSourceData / "database"));
}

TEST_CASE("the installed layout is tried relative to the binary before the source tree",
          "[data_path]") {
  const std::vector<std::filesystem::path> candidates = data_dir_candidates();
  REQUIRE(candidates.size() >= 2);
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
  CHECK(candidates.front() == (exe.parent_path() / "../share/f111sim").lexically_normal());
  CHECK(std::filesystem::equivalent(candidates.back(), kSourceData));
}

TEST_CASE("F111_DATA_DIR is honoured by every default look-up", "[data_path]") {
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  const DataDirVariable set(folder.c_str());
  CHECK(default_data_dir() == folder);
  CHECK(f111::default_database_directory() == folder / "database");
}

TEST_CASE("an F111_DATA_DIR that names no folder is an InputError naming it", "[data_path]") {
  const DataDirVariable set("/nonexistent/f111sim-data");
  try {
    (void)default_data_dir();
    FAIL("no exception");
  } catch (const f111::InputError& error) {
    const std::string message = error.what();
    CHECK(message.find("F111_DATA_DIR") != std::string::npos);
    CHECK(message.find("/nonexistent/f111sim-data") != std::string::npos);
  }
}
