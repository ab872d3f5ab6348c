#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "command_support.h"
#include "f111/aircraft/linearize.h"
#include "f111/common/data_path.h"
#include "f111/io/summary_json.h"
#include "f111/trim/trim.h"
#include "trim_condition_cli.h"

namespace f111::app {
namespace {

struct LinearizeOptionsCli {
  TrimConditionCli condition;
  bool json = false;
  StateSet states = StateSet::kRigidBody;
  FlightPhaseCategory category = FlightPhaseCategory::kA;
};

// The unit a state, input or output name carries in its suffix.
std::string unit_of(const std::string& name) {
  const std::pair<const char*, const char*> suffixes[] = {
      {"_radps", "rad/s"}, {"_rad", "rad"}, {"_mps", "m/s"}, {"_m", "m"}, {"_g", "g"}};
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return unit;
    }
  }
  if (name == "throttle_lever" || name == "throttle_lagged" || name == "x51") {
    return "throttle lever units (1 to 15)";
  }
  if (name.rfind("stick", 0) == 0 || name == "pedal") {
    return "stick fraction (-1 to 1)";
  }
  return "FCS state, report scaling (docs/state_map.md)";
}

nlohmann::json named(const std::vector<std::string>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& n : names) {
    out.push_back({{"name", n}, {"unit", unit_of(n)}});
  }
  return out;
}

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      row.push_back(m(r, c));
    }
    out.push_back(row);
  }
  return out;
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json modes_json(const std::vector<ModeSummary>& modes) {
  nlohmann::json out = nlohmann::json::array();
  for (const ModeSummary& m : modes) {
    if (!m.found) {
      out.push_back({{"name", m.name}, {"found", false}});
      continue;
    }
    out.push_back({{"name", m.name},
                   {"found", true},
                   {"real", m.eigenvalue.real()},
                   {"imag", m.eigenvalue.imag()},
                   {"wn_radps", m.natural_frequency_radps},
                   {"zeta", m.damping_ratio},
                   {"period_s", m.period_s},
                   {"time_to_half_or_double_s", finite_or_null(m.time_to_half_or_double_s)}});
  }
  return out;
}

const char* category_name(FlightPhaseCategory c) {
  return c == FlightPhaseCategory::kA ? "A" : (c == FlightPhaseCategory::kB ? "B" : "C");
}

nlohmann::json qualities_json(const FlyingQualities& q) {
  nlohmann::json checks = nlohmann::json::array();
  for (const FlyingQualityCheck& c : q.checks) {
    checks.push_back({{"criterion", c.criterion},
                      {"value", finite_or_null(c.value)},
                      {"unit", c.unit},
                      {"level", c.level},
                      {"level1_limits", c.level1_limits},
                      {"source", c.source}});
  }
  return {{"specification", "MIL-F-8785C"},        {"class", "IV"},
          {"category", category_name(q.category)}, {"n_alpha_g_per_rad", q.n_alpha_g_per_rad},
          {"cap_per_g_s2", q.cap_per_g_s2},        {"checks", checks}};
}

std::string matrix_text(const char* title, const Eigen::MatrixXd& m,
                        const std::vector<std::string>& row_names,
                        const std::vector<std::string>& column_names) {
  std::string out = fmt::format("{} ({} x {})\n{:>16}", title, m.rows(), m.cols(), "");
  for (const std::string& c : column_names) {
    out += fmt::format(" {:>13.13}", c);
  }
  out += '\n';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out += fmt::format("{:>16.16}", row_names[static_cast<std::size_t>(r)]);
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      out += fmt::format(" {:13.5e}", m(r, c));
    }
    out += '\n';
  }
  return out;
}

std::string modes_text(const std::vector<ModeSummary>& modes, const FlyingQualities& q) {
  std::string out =
      "Modes          real (1/s)    imag (rad/s)  wn (rad/s)   zeta      period (s)  t½/t2 (s)\n";
  for (const ModeSummary& m : modes) {
    if (!m.found) {
      out += fmt::format("  {:<12} not in this model\n", m.name);
      continue;
    }
    out += fmt::format("  {:<12} {:12.5f} {:12.5f} {:12.5f} {:9.4f} {:11.3f} {:10.3f}\n", m.name,
                       m.eigenvalue.real(), m.eigenvalue.imag(), m.natural_frequency_radps,
                       m.damping_ratio, m.period_s, m.time_to_half_or_double_s);
  }
  out += fmt::format(
      "Flying qualities, MIL-F-8785C Class IV, Category {}: n/alpha {:.3f} g/rad, CAP {:.4f} "
      "1/(g s^2)\n",
      category_name(q.category), q.n_alpha_g_per_rad, q.cap_per_g_s2);
  for (const FlyingQualityCheck& c : q.checks) {
    out += fmt::format("  {:<32} {:10.4g} {:<10} Level {}  (Level 1: {}; {})\n", c.criterion,
                       c.value, c.unit, c.level == 0 ? std::string("-") : std::to_string(c.level),
                       c.level1_limits, c.source);
  }
  return out;
}

// The rates the trimmed motion keeps by design (a climb's altitude, a
// pull-up's pitch attitude and climb angle): not departures from it.
AircraftState steady_rates(const TrimSummary& trim) {
  AircraftState rates = no_rates();
  rates.airframe.altitude_m = trim.state.airframe.tas_mps * std::sin(trim.gamma_rad);
  if (trim.condition.pullup_load_factor) {
    rates.airframe.theta_rad = trim.state.airframe.q_radps;
    rates.airframe.gammaw_rad = trim.state.airframe.q_radps;
  }
  return rates;
}

int run_linearize(const LinearizeOptionsCli& cli) {
  const TrimCondition condition = make_trim_condition(cli.condition, "linearize");
  const AircraftModel model = make_trim_model(cli.condition, "linearize");
  const TrimSummary trim = f111::trim(model, condition);
  if (!trim.converged()) {
    if (cli.json) {
      std::cout << nlohmann::json{{"trim", to_json(trim)}}.dump(2) << '\n';
    }
    std::cerr << "f111sim linearize: trim failed: " << to_string(trim.status) << ": "
              << trim.message << '\n';
    return kExitBadInput;
  }
  const LinearModel full =
      linearize(model, trim.state, trim.inputs, LinearizeOptions{}, steady_rates(trim));
  const LinearModel printed = select_states(full, cli.states);
  const AircraftModes printed_modes = identify_modes(printed);
  const std::vector<ModeSummary> modes = summarize_modes(printed_modes);
  // n/α from the whole aircraft's output row: the load factor per α.
  const auto alpha_column = static_cast<Eigen::Index>(
      std::find(full.state_names.begin(), full.state_names.end(), "alpha_rad") -
      full.state_names.begin());
  const std::filesystem::path data_dir = cli.condition.data_dir.empty()
                                             ? default_data_dir()
                                             : std::filesystem::path(cli.condition.data_dir);
  const FlyingQualities qualities = assess_flying_qualities(
      identify_modes(bare_airframe(full)), full.c(0, alpha_column), cli.category,
      load_flying_quality_limits(flying_quality_limits_file(data_dir)));
  if (cli.json) {
    nlohmann::json out = {{"states_set", to_string(cli.states)},
                          {"states", named(printed.state_names)},
                          {"inputs", named(printed.input_names)},
                          {"outputs", named(printed.output_names)},
                          {"A", rows(printed.a)},
                          {"B", rows(printed.b)},
                          {"C", rows(printed.c)},
                          {"D", rows(printed.d)},
                          {"modes", modes_json(modes)},
                          {"flying_qualities", qualities_json(qualities)},
                          {"trim", to_json(trim)}};
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  std::cout << trim.BriefReport()
            << fmt::format("Linear model about the trim: {} states\n", to_string(cli.states))
            << matrix_text("A", printed.a, printed.state_names, printed.state_names)
            << matrix_text("B", printed.b, printed.state_names, printed.input_names)
            << matrix_text("C", printed.c, printed.output_names, printed.state_names)
            << matrix_text("D", printed.d, printed.output_names, printed.input_names)
            << modes_text(modes, qualities);
  return kExitOk;
}

}  // namespace

void add_linearize_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<LinearizeOptionsCli>(
      parent, exit_status, "linearize",
      "Trim (the options of trim), linearise about the trim and print A, B, C, D, the modes\n"
      "and the MIL-F-8785C flying-quality levels (docs/linearize.md).\n"
      "Exit status 2 when the condition cannot be trimmed.",
      run_linearize);
  add_trim_condition_options(*cmd, options->condition);
  cmd->add_flag("--json", options->json,
                "Print one JSON object: A, B, C, D (row-major, arrays of rows), states, inputs,\n"
                "outputs (name, unit), modes, flying_qualities, trim");
  cmd->add_option("--states", options->states,
                  "States of the printed model: rigid-body (default; the bare airframe, surfaces "
                  "as inputs), full (with FCS and engine, pilot inputs), longitudinal, lateral")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, StateSet>{{"full", StateSet::kFull},
                                          {"rigid-body", StateSet::kRigidBody},
                                          {"longitudinal", StateSet::kLongitudinal},
                                          {"lateral", StateSet::kLateral}}));
  cmd->add_option("--category", options->category,
                  "MIL-F-8785C flight phase category for the levels: A (default), B or C")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, FlightPhaseCategory>{{"A", FlightPhaseCategory::kA},
                                                     {"B", FlightPhaseCategory::kB},
                                                     {"C", FlightPhaseCategory::kC}}));
}

}  // namespace f111::app
