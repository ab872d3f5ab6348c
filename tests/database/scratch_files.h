#pragma once

// File helpers shared by the database tests: a scratch folder in the build
// tree, and whole files read and written as bytes.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace f111::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(F111_TEST_BINARY_DIR) / "tests" / name;
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  stream << text;
}

}  // namespace f111::test
