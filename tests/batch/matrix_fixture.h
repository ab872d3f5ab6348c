#pragma once

// Shared by the batch tests: a base scenario and a matrix file "in" the
// scenarios folder, so that a base file name resolves there.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace f111::test {

inline const std::filesystem::path kSourceDir = F111_TEST_SOURCE_DIR;
inline const std::filesystem::path kMatrixFile = kSourceDir / "data/scenarios/test_matrix.json";

inline nlohmann::json base_scenario() {
  std::ifstream in(kSourceDir / "data/scenarios/table08_throttle_step.json");
  nlohmann::json base = nlohmann::json::parse(in);
  base.erase("$schema");
  return base;
}

}  // namespace f111::test
