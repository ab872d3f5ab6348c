#pragma once

// A scenario (report §6, Appendix E): the aircraft, the trim condition, the
// units for the console, the output rate, optional controller gain
// overrides, and an ordered list of manoeuvres.
//
// Every value of a file is in the unit its key names; mass and trim speed
// also have British keys (§UNITS: "mass_lb", "tas_kn"), converted to the SI
// members below when read, so a Scenario is SI whatever the file used
// (docs/scenarios.md, "Units").

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/control/controller_gains.h"
#include "f111/geo/geodetic.h"
#include "f111/manoeuvre/specs.h"
#include "f111/scenario/scenario_problem.h"
#include "f111/sim/flight.h"

namespace f111 {

struct AircraftSpec {
  double mass_kg = 30000.0;  // from "mass_kg" or "mass_lb"
  double sweep_deg = 26.0;
  std::string database = "windtunnel";  // "windtunnel" | "flighttest" (kAeroVariants)
  double drag_index = 0.0;
  // The folder holding database/ (as `f111sim trim --data-dir`); empty for
  // the shipped data. parse_scenario resolves a relative "data_dir"
  // against the scenario file's folder.
  std::filesystem::path data_dir;
};

struct TrimSpec {
  std::optional<double> mach;
  std::optional<double> tas_mps;  // from "tas_mps" or "tas_kn"
  double altitude_ft = 400.0;
};

// The default "reference_time": the day the first F-111Cs arrived at RAAF
// Base Amberley (1 June 1973), midnight UTC.
inline constexpr const char* kDefaultReferenceTime = "1973-06-01T00:00:00Z";

// Where and when a run is shown on the Earth (docs/visualisation.md): the
// flat Earth's origin and the UTC instant of t = 0.
struct ScenarioPlacement {
  GeodeticOrigin origin = kAmberleyOrigin;
  std::string reference_time = kDefaultReferenceTime;  // ISO 8601 UTC, "...Z"
};

struct Scenario {
  std::filesystem::path source;  // the file it was read from (tracks are relative to it)
  std::string title;
  AircraftSpec aircraft;
  TrimSpec trim;
  UnitSystem units = UnitSystem::kSI;
  double output_rate_hz = 10.0;  // samples per second in the output files, <= sim rate
  double simulation_rate_hz = 60.0;
  // "controller_gains": "report", "tuned", a schedule file, or empty for
  // the default (scenario/gain_schedule_file.h).
  std::string controller_gains;
  ControllerGainOverrides gain_overrides;
  // "environment" (docs/scenarios.md): wind, shear, gusts, turbulence; none
  // is still air. Directions are read in degrees and held in radians; a
  // turbulence without wind_20ft_mps takes the spec's W20 for its intensity.
  EnvironmentOptions environment;
  std::vector<ManoeuvreSpec> manoeuvres;        // general ones with their track loaded
  std::vector<std::string> manoeuvre_pointers;  // the JSON pointer of each, "/manoeuvres/0", ...
  GeodeticOrigin origin = kAmberleyOrigin;      // "origin"
  std::string reference_time = kDefaultReferenceTime;
  ScenarioPlacement placement() const { return {origin, reference_time}; }
  nlohmann::json raw;  // the file as read, echoed into summary.json
};

// The limits a scenario's values are checked against besides TrimLimits
// (mass in kg, Mach, altitude; docs/scenarios.md).
struct ScenarioLimits {
  // TrimLimits' mass range for "mass_lb": the kg limits converted with the
  // exact pound and rounded inward to 0.1 lb, so that every mass_lb
  // accepted is a mass trim accepts (the report's rounded "49 800 lb and
  // 90 000 lb", §2.1, are not: 49 800 lb is 22 588.9 kg).
  static constexpr double kMinMass_lb = 49824.5;
  static constexpr double kMaxMass_lb = 89948.6;
  // The wing sweep range (§2.2; Appendix E's trim prompt).
  static constexpr double kMinSweep_deg = 16.0;
  static constexpr double kMaxSweep_deg = 72.5;
  // The simulation rates a flight accepts (FlightOptions: RK4's stability
  // bound for the model's fastest mode, with a margin).
  static constexpr double kMinSimulationRate_hz = f111::kMinSimulationRate_hz;
  static constexpr double kMaxSimulationRate_hz = f111::kMaxSimulationRate_hz;
};

// Every problem in the document at once (empty when valid). The overload
// with the scenario's path also checks the files the document names
// ("data_dir"), relative to the scenario's folder.
std::vector<ScenarioProblem> validate_scenario(const nlohmann::json& document);
std::vector<ScenarioProblem> validate_scenario(const nlohmann::json& document,
                                               const std::filesystem::path& source);

// Simulation steps per output sample, when the output rate divides the
// simulation rate into a whole number of steps; otherwise nothing.
std::optional<int> output_decimation(double simulation_rate_hz, double output_rate_hz);

// The JSON Schema (draft 2020-12) of scenario files, generated from the
// same description the validator reads with; docs/scenario.schema.json
// holds a copy (`f111sim validate --schema` prints it).
nlohmann::json scenario_json_schema();

// Parses JSON text read from `file`. A syntax error ends the parse: it is
// thrown as a ScenarioError whose problem has the line and column. A key
// given twice in one object is appended to `problems` with its JSON
// pointer (the parse keeps the last value, which would hide the first).
nlohmann::json parse_scenario_text(const std::string& text, const std::filesystem::path& file,
                                   std::vector<ScenarioProblem>& problems);

// Reads a scenario's "environment" object on its own (docs/scenarios.md),
// for a host that builds FlightOptions itself (the Python Flight); every
// problem goes to `problems` at `pointer` and below, as validate_scenario
// reports it.
EnvironmentOptions read_environment(const nlohmann::json& value, const std::string& pointer,
                                    std::vector<ScenarioProblem>& problems);

// Parses a valid document; throws ScenarioError listing every problem.
Scenario parse_scenario(const nlohmann::json& document, const std::filesystem::path& source);

// The "origin" and "reference_time" of a scenario document (e.g. the copy
// in a run's summary.json), checked as parse_scenario checks them; the
// defaults where absent. Throws ScenarioError naming `source`.
ScenarioPlacement read_scenario_placement(const nlohmann::json& document,
                                          const std::filesystem::path& source);

// One manoeuvre entry given on its own (a host's command: the C API, the
// Python Flight), checked as a scenario's entries are and a general
// manoeuvre's track loaded relative to the folder of `source`. Throws
// ScenarioError naming `source` with every problem.
ManoeuvreSpec read_manoeuvre_command(const nlohmann::json& entry,
                                     const std::filesystem::path& source);

// Reads and parses a file: JSON syntax errors name the line and column,
// and every other problem (duplicate keys included) is thrown at once.
Scenario load_scenario(const std::filesystem::path& file);

// A scenario with problems; what() has one format_scenario_problem line
// per problem. It is an InputError (bad input, exit status 2) whose detail
// describes the first problem; problems() has them all.
class ScenarioError : public InputError {
 public:
  ScenarioError(std::filesystem::path file, std::vector<ScenarioProblem> problems);
  const char* what() const noexcept override { return message_.c_str(); }
  const std::vector<ScenarioProblem>& problems() const { return problems_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<ScenarioProblem> problems_;
  std::string message_;
};

}  // namespace f111
