#include <fmt/format.h>

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "command_support.h"
#include "f111/aircraft/aircraft.h"
#include "f111/common/data_path.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"
#include "f111/io/summary_json.h"

namespace f111::app {
namespace {

struct TrimOptionsCli {
  double mass_kg = 0.0;
  double sweep_deg = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 0.0;
  std::string database = "windtunnel";
  std::string data_dir;
  double drag_index = 0.0;
  bool json = false;
  bool full = false;
  UnitSystem units = UnitSystem::kSI;
};

int run_trim(const TrimOptionsCli& cli) {
  if (!cli.mach && !cli.tas_mps) {
    throw CLI::ValidationError("trim", "give --mach or --tas-mps");
  }
  const std::filesystem::path data_dir =
      cli.data_dir.empty() ? default_data_dir() : std::filesystem::path(cli.data_dir);
  auto database = std::make_shared<const AircraftDatabase>(
      AircraftDatabase::load(data_dir / "database", cli.database));
  AircraftConfig config;
  config.sweep_deg = cli.sweep_deg;
  config.weapons_drag_index = cli.drag_index;
  const AircraftModel model(database, config);

  TrimCondition condition;
  condition.mass_kg = cli.mass_kg;
  condition.altitude_ft = cli.altitude_ft;
  condition.mach = cli.mach;
  condition.tas_mps = cli.tas_mps;
  const TrimSummary summary = trim(model, condition);

  if (cli.json) {
    std::cout << to_json(summary).dump(2) << '\n';
  } else {
    std::cout << (cli.full ? summary.FullReport() : summary.BriefReport(cli.units));
  }
  if (!summary.converged()) {
    std::cerr << "f111sim trim: " << to_string(summary.status) << ": " << summary.message << '\n';
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_trim_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<TrimOptionsCli>(
      parent, exit_status, "trim",
      "Trim the aircraft in steady wings-level flight (report §2.4) and print the result.\n"
      "Exit status 2 when the condition cannot be trimmed; the message says why.",
      run_trim);
  cmd->add_option("--mass-kg", options->mass_kg, "Aircraft mass, kg (22600 to 40800)")->required();
  cmd->add_option("--sweep-deg", options->sweep_deg, "Wing sweep, deg (16 to 72.5)")->required();
  auto* mach = cmd->add_option("--mach", options->mach, "Trim Mach number (up to 2.5)");
  auto* tas = cmd->add_option("--tas-mps", options->tas_mps, "Trim true airspeed, m/s");
  mach->excludes(tas);
  cmd->add_option("--altitude-ft", options->altitude_ft, "Trim altitude, ft (10 to 50000)")
      ->required();
  cmd->add_option("--database", options->database,
                  "Aerodynamic database variant: windtunnel (default) or flighttest");
  add_data_dir_option(*cmd, options->data_dir);
  cmd->add_option("--drag-index", options->drag_index,
                  "Weapons drag index, >= 0 (Cdw = 1e-4 x index)");
  cmd->add_flag("--json", options->json,
                "Print one JSON object (converged, iterations, alpha_deg, beta_deg, elevator_deg,\n"
                "thrust_N, throttle, tas_mps, mach, altitude_ft, theta_deg, stick_lon, mass_kg,\n"
                "sweep_deg, max_residual, ...)");
  cmd->add_option("--units", options->units,
                  "Units of the brief report (§UNITS): SI (default) or British (lb, kn, lbf, "
                  "nmi; altitude ft); --full and --json stay SI")
      ->transform(CLI::CheckedTransformer(std::map<std::string, UnitSystem>{
          {"SI", UnitSystem::kSI}, {"British", UnitSystem::kBritish}}));
  cmd->add_flag("--full", options->full, "Print the full report (iterations and residuals)");
}

}  // namespace f111::app
