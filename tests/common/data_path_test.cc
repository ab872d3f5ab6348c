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

TEST_CASE("a test binary in the build tree finds the data as an installed one does",
          "[data_path]") {
  const DataDirVariable unset(nullptr);
  // <build>/bin/../share/f111sim, the build tree's link to the source data/.
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
  CHECK(default_data_dir() == (exe.parent_path() / "../share/f111sim").lexically_normal());
  CHECK(std::filesystem::equivalent(default_data_dir(), kSourceData));
  CHECK(std::filesystem::equivalent(f111::default_database_directory(), kSourceData / "database"));
  REQUIRE(f111::find_data_dir().has_value());
  CHECK(*f111::find_data_dir() == default_data_dir());
  // A data folder found: the default database is its files, not the built-in copy.
  const f111::AircraftDatabase database = f111::load_default_database("flighttest");
  CHECK_FALSE(database.is_builtin());
  CHECK(database.source() == (default_data_dir() / "database").string());
  CHECK(database.variant() == "flighttest");
}

TEST_CASE("only the installed layout relative to the binary is tried, no compiled-in path",
          "[data_path]") {
  const std::vector<std::filesystem::path> candidates = data_dir_candidates();
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
  const std::filesystem::path prefix = exe.parent_path().parent_path();
  REQUIRE_FALSE(candidates.empty());
  CHECK(candidates.front() == (exe.parent_path() / "../share/f111sim").lexically_normal());
  for (const std::filesystem::path& candidate : candidates) {
    INFO(candidate);
    // <prefix>/share/f111sim for a binary in <prefix>/bin or <prefix>/lib.
    CHECK(candidate == prefix / "share/f111sim");
  }
}

TEST_CASE("F111_DATA_DIR is honoured by every default look-up", "[data_path]") {
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  const DataDirVariable set(folder.c_str());
  CHECK(default_data_dir() == folder);
  CHECK(f111::find_data_dir() == folder);
  CHECK(f111::default_database_directory() == folder / "database");
}

TEST_CASE("an F111_DATA_DIR that names no folder is an InputError naming it", "[data_path]") {
  const DataDirVariable set("/nonexistent/f111sim-data");
  try {
    (void)f111::find_data_dir();
    FAIL("no exception");
  } catch (const f111::InputError& error) {
    const std::string message = error.what();
    CHECK(message.find("F111_DATA_DIR") != std::string::npos);
    CHECK(message.find("/nonexistent/f111sim-data") != std::string::npos);
  }
  // Not silently replaced by the built-in database either.
  CHECK_THROWS_AS(f111::load_default_database("windtunnel"), f111::InputError);
}
