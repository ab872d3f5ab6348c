#include <iostream>
#include <string>

#include "commands.h"

namespace f111::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out_dir = "out";
  double rate_hz = 60.0;
};

int not_in_this_build(const std::string& command) {
  std::cerr << "f111sim " << command
            << ": scenarios are not in this build yet (the discrete manoeuvres land with the\n"
               "scenario runner); use 'f111sim trim' and 'f111sim atmosphere'.\n";
  return kExitFailure;
}

}  // namespace

void add_run_commands(CLI::App& parent, int* exit_status) {
  auto run = std::make_shared<RunOptions>();
  CLI::App* run_cmd = parent.add_subcommand(
      "run",
      "Trim the aircraft and fly the scenario's manoeuvres; write time histories (all.csv and\n"
      "the report's long/lat/xyz/mass/drag subsets) and summary.json into --out.");
  run_cmd->add_option("scenario", run->scenario, "Scenario file (JSON)")->required();
  run_cmd->add_option("--out", run->out_dir, "Output folder (created if missing)");
  run_cmd->add_option("--rate-hz", run->rate_hz, "Simulation rate in Hz (default 60)")
      ->check(CLI::Range(10.0, 1000.0));
  run_cmd->callback([exit_status] { *exit_status = not_in_this_build("run"); });

  auto validate_file = std::make_shared<std::string>();
  CLI::App* validate_cmd = parent.add_subcommand(
      "validate", "Check a scenario file without flying it; report every problem at once.");
  validate_cmd->add_option("scenario", *validate_file, "Scenario file (JSON)")->required();
  validate_cmd->callback([exit_status] { *exit_status = not_in_this_build("validate"); });
}

}  // namespace f111::app
