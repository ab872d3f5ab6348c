#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace f111 {

// One problem with a scenario: the JSON pointer of the field, what is wrong
// and what is allowed. A JSON syntax error has no pointer but a line and
// column (1-based; 0 when the problem is not tied to a position).
struct ScenarioProblem {
  std::string path;     // JSON pointer, e.g. "/manoeuvres/1/fall_time_s"
  std::string message;  // what is wrong, with the value
  std::string allowed;  // what would be accepted
  int line = 0;
  int column = 0;
};

// One line per problem, as `f111sim validate` prints it:
//   "FILE: /json/pointer: message; allowed: ..."
//   "FILE:LINE:COLUMN: message; allowed: ..." (syntax errors)
std::string format_scenario_problem(const std::filesystem::path& file,
                                    const ScenarioProblem& problem);

}  // namespace f111
