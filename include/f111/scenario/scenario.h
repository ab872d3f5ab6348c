#pragma once

// A scenario (report §6, Appendix E): the aircraft, the trim condition, the
// units for the console, the output rate, optional controller gain
// overrides, and an ordered list of manoeuvres.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "f111/control/controller_gains.h"
#include "f111/manoeuvre/specs.h"
#include "f111/scenario/scenario_problem.h"

namespace f111 {

enum class UnitSystem { kSI, kBritish };

struct AircraftSpec {
  double mass_kg = 30000.0;
  double sweep_deg = 26.0;
  std::string database = "windtunnel";  // "windtunnel" | "flighttest" | a user variant
  double drag_index = 0.0;
};

struct TrimSpec {
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 400.0;
};

struct Scenario {
  std::filesystem::path source;  // the file it was read from (tracks are relative to it)
  std::string title;
  AircraftSpec aircraft;
  TrimSpec trim;
  UnitSystem units = UnitSystem::kSI;
  double output_rate_hz = 10.0;  // samples per second in the output files, <= sim rate
  double simulation_rate_hz = 60.0;
  ControllerGainOverrides gain_overrides;
  std::vector<ManoeuvreSpec> manoeuvres;
  nlohmann::json raw;  // the file as read, echoed into summary.json
};

// Every problem in the document at once (empty when valid).
std::vector<ScenarioProblem> validate_scenario(const nlohmann::json& document);

// Parses a valid document; throws ScenarioError listing every problem.
Scenario parse_scenario(const nlohmann::json& document, const std::filesystem::path& source);

// Reads and parses a file (JSON syntax errors name the line and column).
Scenario load_scenario(const std::filesystem::path& file);

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::filesystem::path file, std::vector<ScenarioProblem> problems);
  const std::vector<ScenarioProblem>& problems() const { return problems_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<ScenarioProblem> problems_;
};

}  // namespace f111
