#include <iostream>
#include <optional>
#include <string>

#include "commands.h"

namespace f111::app {
namespace {

struct TrimOptions {
  double mass_kg = 0.0;
  double sweep_deg = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 0.0;
  std::string database = "windtunnel";
  double drag_index = 0.0;
  bool json = false;
};

}  // namespace

void add_trim_command(CLI::App& parent, int* exit_status) {
  auto options = std::make_shared<TrimOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "trim", "Trim the aircraft in steady wings-level flight (report §2.4) and print the result.");
  cmd->add_option("--mass-kg", options->mass_kg, "Aircraft mass, kg (22600 to 40800)")->required();
  cmd->add_option("--sweep-deg", options->sweep_deg, "Wing sweep, deg (16 to 72.5)")->required();
  auto* mach = cmd->add_option("--mach", options->mach, "Trim Mach number");
  auto* tas = cmd->add_option("--tas-mps", options->tas_mps, "Trim true airspeed, m/s");
  mach->excludes(tas);
  cmd->add_option("--altitude-ft", options->altitude_ft, "Trim altitude, ft (10 to 50000)")
      ->required();
  cmd->add_option("--database", options->database, "Aerodynamic database variant")
      ->check(CLI::IsMember({"windtunnel", "flighttest"}));
  cmd->add_option("--drag-index", options->drag_index, "Weapons drag index (Cdw = 1e-4 x index)");
  cmd->add_flag("--json", options->json, "Print the trim result as one JSON object");
  cmd->callback([exit_status] {
    std::cerr << "f111sim trim: the trim solver is not in this build yet.\n";
    *exit_status = kExitFailure;
  });
}

}  // namespace f111::app
