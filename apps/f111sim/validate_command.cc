#include <iostream>
#include <string>

#include "command_support.h"
#include "f111/scenario/scenario.h"

namespace f111::app {
namespace {

struct ValidateOptions {
  std::string scenario;
  bool schema = false;
};

std::string manoeuvre_count(std::size_t count) {
  return std::to_string(count) + (count == 1 ? " manoeuvre" : " manoeuvres");
}

int run_validate(const ValidateOptions& options) {
  if (options.scenario.empty() && !options.schema) {
    throw CLI::ValidationError("validate", "give a scenario file (or --schema)");
  }
  if (options.schema) {
    std::cout << scenario_json_schema().dump(2) << '\n';
    return kExitOk;
  }
  try {
    const Scenario scenario = load_scenario(options.scenario);
    std::cout << options.scenario << ": valid (" << manoeuvre_count(scenario.manoeuvres.size())
              << ")\n";
    return kExitOk;
  } catch (const ScenarioError& e) {
    for (const ScenarioProblem& problem : e.problems()) {
      std::cerr << format_scenario_problem(options.scenario, problem) << '\n';
    }
    std::cerr << options.scenario << ": invalid, " << e.problems().size()
              << (e.problems().size() == 1 ? " problem" : " problems") << '\n';
    return kExitBadInput;
  }
}

}  // namespace

void add_validate_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<ValidateOptions>(
      parent, exit_status, "validate",
      "Check a scenario file without flying it. Every problem is reported at once, one per line\n"
      "on stderr as 'FILE: /json/pointer: message; allowed: ...' (syntax errors as\n"
      "'FILE:LINE:COLUMN: ...'), with exit status 2; a valid file prints\n"
      "'FILE: valid (N manoeuvres)' and exits 0.\nSee " +
          doc_reference("scenarios.md") + ".",
      run_validate);
  auto* file = cmd->add_option("scenario", options->scenario, "Scenario file (JSON)");
  auto* schema = cmd->add_flag("--schema", options->schema,
                               "Print the JSON Schema of scenario files (the copy in\n" +
                                   doc_reference("scenario.schema.json") + ")");
  file->excludes(schema);
}

}  // namespace f111::app
