#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/trim/trim.h"

// The flight condition options `f111sim trim` and `f111sim linearize` share:
// mass, sweep, speed, altitude, database and the steady motion (turn,
// pull-up, climb, sideslip).
namespace f111::app {

struct TrimConditionCli {
  double mass_kg = 0.0;
  double sweep_deg = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 0.0;
  std::string database = "windtunnel";
  std::string data_dir;
  double drag_index = 0.0;
  std::optional<double> turn_g;
  std::optional<double> turn_rate_degps;
  std::optional<double> bank_deg;
  std::optional<double> pullup_g;
  double gamma_deg = 0.0;
  std::optional<double> sideslip_deg;
};

void add_trim_condition_options(CLI::App& cmd, TrimConditionCli& cli);

// The model the options describe (database loaded, sweep and drag set);
// `command` names the subcommand in the note on the built-in database.
AircraftModel make_trim_model(const TrimConditionCli& cli, const std::string& command);

// The trim condition; throws CLI::ValidationError when the speed is missing.
TrimCondition make_trim_condition(const TrimConditionCli& cli, const std::string& command);

}  // namespace f111::app
