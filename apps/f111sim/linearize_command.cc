#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "command_support.h"
#include "f111/aircraft/linearize.h"
#include "f111/common/data_path.h"
#include "f111/io/linearize_json.h"
#include "f111/io/summary_json.h"
#include "f111/trim/trim.h"
#include "f111/trim/trim_linearization.h"
#include "trim_condition_cli.h"

namespace f111::app {
namespace {

struct LinearizeOptionsCli {
  TrimConditionCli condition;
  bool json = false;
  StateSet states = StateSet::kRigidBody;
  FlightPhaseCategory category = FlightPhaseCategory::kA;
};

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
      to_string(q.category), q.n_alpha_g_per_rad, q.cap_per_g_s2);
  for (const FlyingQualityCheck& c : q.checks) {
    out += fmt::format("  {:<32} {:10.4g} {:<10} Level {}  (Level 1: {}; {})\n", c.criterion,
                       c.value, c.unit, c.level == 0 ? std::string("-") : std::to_string(c.level),
                       c.level1_limits, c.source);
  }
  return out;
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
  const std::filesystem::path data_dir = cli.condition.data_dir.empty()
                                             ? default_data_dir()
                                             : std::filesystem::path(cli.condition.data_dir);
  const TrimLinearization linear =
      linearize_trim(model, trim, cli.states, cli.category,
                     load_flying_quality_limits(flying_quality_limits_file(data_dir)));
  if (cli.json) {
    std::cout << to_json(linear, trim).dump(2) << '\n';
    return kExitOk;
  }
  const LinearModel& printed = linear.model;
  std::cout << trim.BriefReport()
            << fmt::format("Linear model about the trim: {} states\n", to_string(cli.states))
            << matrix_text("A", printed.a, printed.state_names, printed.state_names)
            << matrix_text("B", printed.b, printed.state_names, printed.input_names)
            << matrix_text("C", printed.c, printed.output_names, printed.state_names)
            << matrix_text("D", printed.d, printed.output_names, printed.input_names)
            << modes_text(linear.modes, linear.flying_qualities);
  return kExitOk;
}

}  // namespace

void add_linearize_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<LinearizeOptionsCli>(
      parent, exit_status, "linearize",
      "Trim (the options of trim), linearise about the trim and print A, B, C, D, the modes\n"
      "and the MIL-F-8785C flying-quality levels.\n"
      "Exit status 2 when the condition cannot be trimmed.\nSee " +
          doc_reference("linearize.md") + ".",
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
