// libFuzzer target: a scenario file's text through the reader and the
// validator (docs/robustness.md). Bad input must be an InputError (exit 2);
// any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    std::vector<f111::ScenarioProblem> problems;
    const nlohmann::json document = f111::parse_scenario_text(text, "fuzz.json", problems);
    if (problems.empty()) {
      // Without a source path the validator opens no file.
      problems = f111::validate_scenario(document);
    }
    for (const f111::ScenarioProblem& problem : problems) {
      (void)f111::format_scenario_problem("fuzz.json", problem);
    }
  } catch (const f111::InputError&) {
  }
  return 0;
}
