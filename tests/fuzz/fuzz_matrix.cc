// libFuzzer target: a batch matrix's text through the matrix validator
// (axes, rules, figures, tables, the generated cases' scenarios). A base
// given as a file name is looked up beside "fuzz/matrix.json" (no such
// folder), so the target reads no file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "f111/batch/matrix.h"
#include "f111/common/error.h"
#include "f111/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path source = "/nonexistent-f111-fuzz/matrix.json";
  try {
    std::vector<f111::ScenarioProblem> problems;
    const nlohmann::json document = f111::parse_scenario_text(text, source, problems);
    if (!problems.empty()) return 0;
    if (f111::validate_matrix(document, source).empty()) {
      const f111::Matrix matrix = f111::parse_matrix(document, source);
      (void)f111::expand_cases(matrix);
    }
  } catch (const f111::InputError&) {
  }
  return 0;
}
