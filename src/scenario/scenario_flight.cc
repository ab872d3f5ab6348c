#include "f111/scenario/scenario_flight.h"

#include <optional>

#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/scenario/gain_schedule_file.h"

namespace f111 {

namespace {

// The command line's folder, else the scenario's, else the shipped data if a
// data folder is found (nullopt: none is, and the built-in database is flown).
std::optional<std::filesystem::path> data_folder(const Scenario& scenario,
                                                 const std::filesystem::path& data_dir) {
  if (!data_dir.empty()) {
    return data_dir;
  }
  if (!scenario.aircraft.data_dir.empty()) {
    return scenario.aircraft.data_dir;
  }
  return find_data_dir();
}

// The same where a database came loaded: no data folder found (or an
// F111_DATA_DIR naming none) is no folder; the gain schedule then resolves
// without one.
std::filesystem::path data_folder_if_any(const Scenario& scenario,
                                         const std::filesystem::path& data_dir) {
  try {
    return data_folder(scenario, data_dir).value_or(std::filesystem::path{});
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace

FlightPlan make_flight_plan(const Scenario& scenario, const std::filesystem::path& data_dir) {
  const std::optional<std::filesystem::path> folder = data_folder(scenario, data_dir);
  const std::string& variant = scenario.aircraft.database;
  return make_flight_plan(scenario,
                          std::make_shared<const AircraftDatabase>(
                              folder ? AircraftDatabase::load(*folder / "database", variant)
                                     : AircraftDatabase::builtin(variant)),
                          folder.value_or(std::filesystem::path{}));
}

FlightPlan make_flight_plan(const Scenario& scenario,
                            std::shared_ptr<const AircraftDatabase> database,
                            const std::filesystem::path& data_dir) {
  if (!database) {
    throw InputError({.source = "make_flight_plan",
                      .field = "database",
                      .value = "null",
                      .allowed = "a loaded aircraft database",
                      .problem = "no database to fly with"});
  }
  FlightPlan plan;
  plan.database = std::move(database);
  plan.aircraft.sweep_deg = scenario.aircraft.sweep_deg;
  plan.aircraft.weapons_drag_index = scenario.aircraft.drag_index;
  plan.trim.mass_kg = scenario.aircraft.mass_kg;
  plan.trim.altitude_ft = scenario.trim.altitude_ft;
  plan.trim.mach = scenario.trim.mach;
  plan.trim.tas_mps = scenario.trim.tas_mps;
  plan.gain_overrides = scenario.gain_overrides;
  plan.options.gain_schedule = resolve_gain_schedule(
      scenario.controller_gains, data_folder_if_any(scenario, data_dir), scenario.aircraft.database,
      scenario.source.parent_path(), {scenario.source.string(), "/controller_gains"});
  plan.options.simulation_rate_hz = scenario.simulation_rate_hz;
  plan.options.output_rate_hz = scenario.output_rate_hz;
  plan.options.environment = scenario.environment;
  for (const ManoeuvreSpec& spec : scenario.manoeuvres) {
    plan.manoeuvres.push_back(make_manoeuvre(spec));
  }
  return plan;
}

}  // namespace f111
