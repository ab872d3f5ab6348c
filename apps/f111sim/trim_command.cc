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
#include "f111/io/summary_json.h"
#include "f111/trim/trim.h"
#include "trim_condition_cli.h"

namespace f111::app {
namespace {

struct TrimOptionsCli {
  TrimConditionCli condition;
  bool json = false;
  bool full = false;
  UnitSystem units = UnitSystem::kSI;
};

int run_trim(const TrimOptionsCli& cli) {
  const TrimCondition condition = make_trim_condition(cli.condition, "trim");
  const AircraftModel model = make_trim_model(cli.condition, "trim");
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

void add_trim_condition_options(CLI::App& cmd, TrimConditionCli& cli) {
  cmd.add_option("--mass-kg", cli.mass_kg, "Aircraft mass, kg (22600 to 40800)")->required();
  cmd.add_option("--sweep-deg", cli.sweep_deg, "Wing sweep, deg (16 to 72.5)")->required();
  auto* mach = cmd.add_option("--mach", cli.mach, "Trim Mach number (up to 2.5)");
  auto* tas = cmd.add_option("--tas-mps", cli.tas_mps, "Trim true airspeed, m/s");
  mach->excludes(tas);
  cmd.add_option("--altitude-ft", cli.altitude_ft, "Trim altitude, ft (10 to 50000)")->required();
  cmd.add_option("--database", cli.database,
                 "Aerodynamic database variant: windtunnel (default) or flighttest");
  add_data_dir_option(cmd, cli.data_dir);
  cmd.add_option("--drag-index", cli.drag_index, "Weapons drag index, >= 0 (Cdw = 1e-4 x index)");
  auto* turn_g = cmd.add_option("--turn-g", cli.turn_g,
                                "Steady coordinated turn at this load factor normal to the flight "
                                "path, g (> 1 level; negative turns left)");
  auto* turn_rate = cmd.add_option("--turn-rate-degps", cli.turn_rate_degps,
                                   "Steady coordinated turn at this rate, deg/s (+ right)");
  auto* bank = cmd.add_option("--bank-deg", cli.bank_deg,
                              "Steady coordinated turn at this bank, deg (+ right, |phi| < 85)");
  auto* pullup = cmd.add_option("--pullup-g", cli.pullup_g,
                                "Wings-level pull-up at the instant of level flight at this load "
                                "factor, g (q = g (N - 1) / V)");
  auto* gamma = cmd.add_option("--gamma-deg", cli.gamma_deg,
                               "Steady climb (+) or descent (-) angle of the flight path, deg");
  auto* sideslip = cmd.add_option("--sideslip-deg", cli.sideslip_deg,
                                  "Steady-heading sideslip, deg (+ wind from the right, |beta| <= "
                                  "20): bank, aileron and rudder found");
  turn_g->excludes(turn_rate)->excludes(bank)->excludes(pullup)->excludes(sideslip);
  turn_rate->excludes(bank)->excludes(pullup)->excludes(sideslip);
  bank->excludes(pullup)->excludes(sideslip);
  pullup->excludes(sideslip)->excludes(gamma);
}

AircraftModel make_trim_model(const TrimConditionCli& cli, const std::string& command) {
  auto database = std::make_shared<const AircraftDatabase>(
      load_database_for(command, cli.data_dir, cli.database));
  AircraftConfig config;
  config.sweep_deg = cli.sweep_deg;
  config.weapons_drag_index = cli.drag_index;
  return AircraftModel(database, config);
}

TrimCondition make_trim_condition(const TrimConditionCli& cli, const std::string& command) {
  if (!cli.mach && !cli.tas_mps) {
    throw CLI::ValidationError(command, "give --mach or --tas-mps");
  }
  auto radians = [](const std::optional<double>& deg) -> std::optional<double> {
    return deg ? std::optional<double>(deg_to_rad(*deg)) : std::nullopt;
  };
  TrimCondition condition;
  condition.mass_kg = cli.mass_kg;
  condition.altitude_ft = cli.altitude_ft;
  condition.mach = cli.mach;
  condition.tas_mps = cli.tas_mps;
  condition.turn_load_factor = cli.turn_g;
  condition.turn_rate_radps = radians(cli.turn_rate_degps);
  condition.bank_rad = radians(cli.bank_deg);
  condition.pullup_load_factor = cli.pullup_g;
  condition.gamma_rad = deg_to_rad(cli.gamma_deg);
  condition.sideslip_rad = radians(cli.sideslip_deg);
  return condition;
}

void add_trim_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<TrimOptionsCli>(
      parent, exit_status, "trim",
      "Trim the aircraft in steady flight (report §2.4): wings level, or a coordinated turn,\n"
      "pull-up, climb or sideslip, and print the result.\n"
      "Exit status 2 when the condition cannot be trimmed; the message says why.\nSee " +
          doc_reference("trim.md") + ".",
      run_trim);
  add_trim_condition_options(*cmd, options->condition);
  cmd->add_flag("--json", options->json,
                "Print one JSON object (converged, iterations, alpha_deg, beta_deg, elevator_deg,\n"
                "thrust_N, throttle, tas_mps, mach, altitude_ft, theta_deg, stick_lon, mass_kg,\n"
                "sweep_deg, max_residual, phi_deg, an_g, p_radps, q_radps, r_radps, gamma_deg,\n"
                "aileron_deg, rudder_deg, stick_lat, pedal, ...)");
  cmd->add_option("--units", options->units,
                  "Units of the brief report (§UNITS): SI (default) or British (lb, kn, lbf, "
                  "nmi; altitude ft); --full and --json stay SI")
      ->transform(CLI::CheckedTransformer(std::map<std::string, UnitSystem>{
          {"SI", UnitSystem::kSI}, {"British", UnitSystem::kBritish}}));
  cmd->add_flag("--full", options->full, "Print the full report (iterations and residuals)");
}

}  // namespace f111::app
