// f111sim tune: the report's §3.3 tuning on this plant (docs/tuning.md).
// Writes into --out: tuned_<database>.json (the schedule), conditions.json
// (every condition's reaction curves, gains and metrics), gains.csv,
// report.md and the figures of the gains (tune_figures.h); with --shard K/N
// only shard_K_of_N.json, merged by --merge.

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_support.h"
#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/common/input_file.h"
#include "f111/common/output_file.h"
#include "f111/database/aircraft_database.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/tune/tune.h"
#include "tune_figures.h"

namespace f111::app {
namespace {

using nlohmann::json;

struct TuneCommandOptions {
  std::string database = "windtunnel";
  std::string data_dir;
  std::string out_dir = "tune";
  std::string grid = "full";
  std::vector<double> sweeps_deg, machs, altitudes_ft, masses_kg;
  int evaluations = 40;
  double activity_limit = 1.5;
  double min_gain_margin_db = 6.0;
  double min_phase_margin_deg = 30.0;
  double min_cell_bank_gain_margin_db = 1.0;
  int jobs = 1;
  std::string shard;
  bool merge = false;
  bool quiet = false;
  bool no_plots = false;
};

// The grid the CI test tunes in under two minutes.
void small_grid(TuneOptions& o) {
  o.sweeps_deg = {26.0};
  o.machs = {0.6, 0.8};
  o.altitudes_ft = {5000.0};
}

TuneOptions tune_options(const TuneCommandOptions& c) {
  TuneOptions o;
  if (c.grid == "small") {
    small_grid(o);
  } else if (c.grid != "full") {
    throw option_error("--grid", c.grid, "full or small");
  }
  if (!c.sweeps_deg.empty()) {
    o.sweeps_deg = c.sweeps_deg;
  }
  if (!c.machs.empty()) {
    o.machs = c.machs;
  }
  if (!c.altitudes_ft.empty()) {
    o.altitudes_ft = c.altitudes_ft;
  }
  if (!c.masses_kg.empty()) {
    o.masses_kg = c.masses_kg;
  }
  o.database = c.database;
  o.max_evaluations = c.evaluations;
  o.turbulence_activity_limit = c.activity_limit;
  o.min_gain_margin_db = c.min_gain_margin_db;
  o.min_phase_margin_deg = c.min_phase_margin_deg;
  o.min_cell_bank_gain_margin_db = c.min_cell_bank_gain_margin_db;
  o.jobs = c.jobs;
  if (!c.shard.empty()) {
    const std::size_t slash = c.shard.find('/');
    int k = 0, n = 0;
    const char* text = c.shard.c_str();
    const bool ok =
        slash != std::string::npos && std::from_chars(text, text + slash, k).ptr == text + slash &&
        std::from_chars(text + slash + 1, text + c.shard.size(), n).ptr == text + c.shard.size() &&
        n >= 1 && k >= 1 && k <= n;
    if (!ok) {
      throw option_error("--shard", c.shard, "K/N with 1 <= K <= N, e.g. 2/4");
    }
    o.shard_index = k - 1;
    o.shard_count = n;
  }
  if (std::string why; !o.IsValid(&why)) {
    throw option_error("tune options", "", "valid tuning options", why);
  }
  return o;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
double number_from(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

// A margin: its value; "no crossing" for +inf (nothing to cross, so no
// limit); null for a loop not analysed (NaN).
constexpr const char* kNoCrossing = "no crossing";
json margin_json(double x) {
  if (std::isinf(x)) {
    return kNoCrossing;
  }
  return number_or_null(x);
}
double margin_from(const json& j) {
  if (j.is_string() && j.get<std::string>() == kNoCrossing) {
    return std::numeric_limits<double>::infinity();
  }
  return number_from(j);
}

json metrics_json(const LoopMetrics& m) {
  return {{"cost", m.cost},
          {"overshoot", m.overshoot},
          {"tracking_error", m.tracking_error},
          {"held_std", m.held_std},
          {"normal_accel_excess_g", m.normal_accel_excess_g},
          {"turbulence_activity", m.turbulence_activity},
          {"gain_margin_db", margin_json(m.gain_margin_db)},
          {"phase_margin_deg", margin_json(m.phase_margin_deg)},
          {"cell_gain_margin_db", margin_json(m.cell_gain_margin_db)},
          {"failed", m.failed}};
}

LoopMetrics metrics_from(const json& j) {
  LoopMetrics m;
  m.cost = j.at("cost");
  m.overshoot = j.at("overshoot");
  m.tracking_error = j.at("tracking_error");
  m.held_std = j.at("held_std");
  m.normal_accel_excess_g = j.at("normal_accel_excess_g");
  m.turbulence_activity = j.at("turbulence_activity");
  m.gain_margin_db = margin_from(j.at("gain_margin_db"));
  m.phase_margin_deg = margin_from(j.at("phase_margin_deg"));
  m.cell_gain_margin_db = margin_from(j.at("cell_gain_margin_db"));
  m.failed = j.at("failed");
  return m;
}

json condition_json(const ConditionResult& r) {
  json loops = json::array();
  for (const LoopResult& l : r.loops) {
    const ReactionCurve& rc = l.reaction;
    loops.push_back(
        {{"loop", to_string(l.loop)},
         {"reaction_curve",
          {{"step", rc.step},
           {"magnitude", number_or_null(rc.magnitude)},
           {"gain", number_or_null(rc.gain)},
           {"max_slope_per_s", number_or_null(rc.max_slope_per_s)},
           {"lag_s", number_or_null(rc.lag_s)},
           {"valid", rc.valid},
           {"ziegler_nichols",
            {number_or_null(rc.ziegler_nichols[0]), number_or_null(rc.ziegler_nichols[1]),
             number_or_null(rc.ziegler_nichols[2])}}}},
         {"table6", l.table6},
         {"tuned", l.tuned},
         {"before", metrics_json(l.before)},
         {"start", metrics_json(l.start)},
         {"after", metrics_json(l.after)},
         {"evaluations", l.evaluations}});
  }
  json gains = json::object();
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    gains[std::string(scheduled_gain_names()[i])] = r.gains[i];
  }
  return {{"sweep_deg", r.condition.sweep_deg},
          {"mach", r.condition.mach},
          {"altitude_ft", r.condition.altitude_ft},
          {"mass_kg", r.condition.mass_kg},
          {"trimmed", r.trimmed},
          {"reason", r.reason},
          {"dynamic_pressure_Pa", r.dynamic_pressure_Pa},
          {"gains", gains},
          {"loops", loops}};
}

ConditionResult condition_from(const json& j) {
  ConditionResult r;
  r.condition = {j.at("sweep_deg"), j.at("mach"), j.at("altitude_ft"), j.at("mass_kg")};
  r.trimmed = j.at("trimmed");
  r.reason = j.at("reason");
  r.dynamic_pressure_Pa = j.at("dynamic_pressure_Pa");
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    r.gains[i] = j.at("gains").at(std::string(scheduled_gain_names()[i]));
  }
  for (const json& l : j.at("loops")) {
    LoopResult out;
    const std::string name = l.at("loop");
    for (const TunedLoop loop : kTunedLoops) {
      if (name == to_string(loop)) {
        out.loop = loop;
      }
    }
    const json& rc = l.at("reaction_curve");
    out.reaction.step = rc.at("step");
    out.reaction.magnitude = number_from(rc.at("magnitude"));
    out.reaction.gain = number_from(rc.at("gain"));
    out.reaction.max_slope_per_s = number_from(rc.at("max_slope_per_s"));
    out.reaction.lag_s = number_from(rc.at("lag_s"));
    out.reaction.valid = rc.at("valid");
    for (std::size_t k = 0; k < 3; ++k) {
      out.reaction.ziegler_nichols[k] = number_from(rc.at("ziegler_nichols").at(k));
      out.table6[k] = l.at("table6").at(k);
      out.tuned[k] = l.at("tuned").at(k);
    }
    out.before = metrics_from(l.at("before"));
    out.start = metrics_from(l.at("start"));
    out.after = metrics_from(l.at("after"));
    out.evaluations = l.at("evaluations");
    r.loops.push_back(out);
  }
  return r;
}

json options_json(const TuneOptions& o) {
  return {{"database", o.database},
          {"sweeps_deg", o.sweeps_deg},
          {"machs", o.machs},
          {"altitudes_ft", o.altitudes_ft},
          {"masses_kg", o.masses_kg},
          {"max_evaluations", o.max_evaluations},
          {"turbulence_activity_limit", o.turbulence_activity_limit},
          {"min_gain_margin_db", o.min_gain_margin_db},
          {"min_phase_margin_deg", o.min_phase_margin_deg},
          {"min_cell_bank_gain_margin_db", o.min_cell_bank_gain_margin_db},
          {"smoothing", o.smoothing},
          {"structure", gain_schedule_structure_json(o.structure)}};
}

// Table 6's fifteen gains at a condition: the tuned loops' as their results
// record them, the others as the condition kept them (never tuned). nan
// where it did not trim: Table 6 needs the trim's dynamic pressure.
std::array<double, kScheduledGainCount> table6_gains_at(const ConditionResult& r) {
  std::array<double, kScheduledGainCount> gains = r.gains;
  if (!r.trimmed) {
    gains.fill(std::numeric_limits<double>::quiet_NaN());
  }
  for (const LoopResult& l : r.loops) {
    const std::array<std::size_t, 3> indices = tuned_gain_indices(l.loop);
    for (std::size_t k = 0; k < indices.size(); ++k) {
      gains[indices[k]] = l.table6[k];
    }
  }
  return gains;
}

// The condition, the gains as tuned, then Table 6's (columns "table6_<gain>"):
// what f111sim-plot-gains draws, tuned against Table 6.
std::string gains_csv(const std::vector<ConditionResult>& results) {
  std::string out = "sweep_deg,mach,altitude_ft,mass_kg,trimmed";
  for (const std::string_view name : scheduled_gain_names()) {
    out += fmt::format(",{}", name);
  }
  for (const std::string_view name : scheduled_gain_names()) {
    out += fmt::format(",table6_{}", name);
  }
  out += "\n";
  for (const ConditionResult& r : results) {
    out += fmt::format("{:g},{:g},{:g},{:g},{}", r.condition.sweep_deg, r.condition.mach,
                       r.condition.altitude_ft, r.condition.mass_kg, r.trimmed ? 1 : 0);
    for (const double g : r.gains) {
      out += fmt::format(",{:.9g}", g);
    }
    for (const double g : table6_gains_at(r)) {
      out += fmt::format(",{:.9g}", g);
    }
    out += "\n";
  }
  return out;
}

std::string report_markdown(const TuneSummary& summary, const std::string& command) {
  std::string out = "# f111sim tune report\n\n";
  out += fmt::format("Command: `{}`\n\n{}\n", command, summary.BriefReport());
  out +=
      "Each loop at each condition: Table 6's gains and cost, the Ziegler–Nichols estimates of "
      "the reaction curve (Table 5's method), and the tuned gains and cost; the loop's smallest "
      "linearised gain and phase margins, loop at a time, over the lateral stick's amplitudes "
      "(docs/tuning.md, \"Margins\"; ∞: no crossing).\n\n";
  out +=
      "| Λ deg | M | h ft | loop | Table 6 gains | cost | Z-N | tuned gains | cost | "
      "overshoot before → after | error before → after | GM dB before → after | "
      "PM deg before → after |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConditionResult& c : summary.conditions) {
    if (!c.trimmed) {
      out += fmt::format("| {:g} | {:g} | {:g} | – | {} | | | | | | | | |\n", c.condition.sweep_deg,
                         c.condition.mach, c.condition.altitude_ft, c.reason);
      continue;
    }
    for (const LoopResult& l : c.loops) {
      const auto& zn = l.reaction.ziegler_nichols;
      out += fmt::format(
          "| {:g} | {:g} | {:g} | {} | {:.4g}, {:.4g}, {:.4g} | {:.3g} | {:.3g}, {:.3g}, {:.3g} | "
          "{:.4g}, {:.4g}, {:.4g} | {:.3g} | {:.2f} → {:.2f} | {:.2f} → {:.2f} | {:.1f} → {:.1f} | "
          "{:.0f} → {:.0f} |\n",
          c.condition.sweep_deg, c.condition.mach, c.condition.altitude_ft, to_string(l.loop),
          l.table6[0], l.table6[1], l.table6[2], l.before.cost, zn[0], zn[1], zn[2], l.tuned[0],
          l.tuned[1], l.tuned[2], l.after.cost, l.before.overshoot, l.after.overshoot,
          l.before.tracking_error, l.after.tracking_error, l.before.gain_margin_db,
          l.after.gain_margin_db, l.before.phase_margin_deg, l.after.phase_margin_deg);
    }
  }
  return out;
}

void progress_bar(int done, int total, const ConditionResult& r) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::cerr << fmt::format("\rtune [{}{}] {}/{} conditions (last: sweep {:g}, M {:g}, {:g} ft{})",
                           std::string(static_cast<std::size_t>(filled), '#'),
                           std::string(static_cast<std::size_t>(kWidth - filled), '.'), done, total,
                           r.condition.sweep_deg, r.condition.mach, r.condition.altitude_ft,
                           r.trimmed ? "" : ", no trim")
            << (done == total ? "\n" : "") << std::flush;
}

std::vector<ConditionResult> read_shards(const std::filesystem::path& dir,
                                         const TuneOptions& options) {
  std::vector<ConditionResult> all;
  int shards = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("shard_", 0) != 0 || entry.path().extension() != ".json") {
      continue;
    }
    const json j = json::parse(read_input_file(entry.path(), "a tune shard file", 64U << 20U));
    if (j.at("options") != options_json(options)) {
      throw InputError({entry.path().string(), "options", j.at("options").dump(),
                        "the options of this merge: " + options_json(options).dump(),
                        "a shard of another tuning"});
    }
    for (const json& c : j.at("conditions")) {
      all.push_back(condition_from(c));
    }
    ++shards;
  }
  if (shards == 0) {
    throw option_error("--merge", dir.string(), "a folder holding shard_K_of_N.json files");
  }
  if (all.size() != options.conditions().size()) {
    throw InputError({dir.string(), "shards", fmt::format("{} conditions", all.size()),
                      fmt::format("all {} conditions of the grid", options.conditions().size()),
                      "a shard is missing"});
  }
  return all;
}

// The grid (this shard's) tuned on the command's database into --out.
TuneSummary tune_grid(const TuneCommandOptions& c, const TuneOptions& options) {
  const auto database =
      std::make_shared<const AircraftDatabase>(load_database_for("tune", c.data_dir, c.database));
  check_output_dir("--out", c.out_dir);
  return tune_gains(database, options, c.quiet ? TuneProgress{} : TuneProgress(progress_bar));
}

int write_shard(const TuneSummary& summary, const std::filesystem::path& out) {
  const TuneOptions& options = summary.options;
  json conditions = json::array();
  for (const ConditionResult& r : summary.conditions) {
    conditions.push_back(condition_json(r));
  }
  const std::filesystem::path file =
      out / fmt::format("shard_{}_of_{}.json", options.shard_index + 1, options.shard_count);
  write_file_atomically(
      file, json{{"options", options_json(options)}, {"conditions", conditions}}.dump(1));
  std::cout << summary.BriefReport() << "Shard written to " << file.string() << "\n";
  return kExitOk;
}

// The schedule, conditions.json, gains.csv and report.md, then the figures
// (tune_figures.h), which rewrite report.md with their section.
int write_outputs(const TuneCommandOptions& c, const TuneSummary& summary) {
  const TuneOptions& options = summary.options;
  const std::filesystem::path out = c.out_dir;
  const std::string command =
      fmt::format("f111sim tune --database {} --grid {} --evaluations {} --activity-limit {:g}",
                  c.database, c.grid, c.evaluations, c.activity_limit);
  const GainSchedule schedule = fit_gain_schedule(options, summary.conditions);
  json conditions = json::array();
  for (const ConditionResult& r : summary.conditions) {
    conditions.push_back(condition_json(r));
  }
  const json tuning = {{"command", command}, {"options", options_json(options)}};
  const std::filesystem::path schedule_file =
      out / tuned_gain_schedule_file({}, c.database).filename();
  write_file_atomically(schedule_file, format_gain_schedule(schedule, tuning));
  write_file_atomically(
      out / "conditions.json",
      json{{"options", options_json(options)}, {"conditions", conditions}}.dump(1));
  write_file_atomically(out / "gains.csv", gains_csv(summary.conditions));
  const std::string report = report_markdown(summary, command);
  write_file_atomically(out / "report.md", report);
  std::cout << summary.BriefReport();
  fmt::print("Schedule written to {}\n", schedule_file.string());
  return write_tune_figures(out, report, !c.no_plots);
}

int run_tune(const TuneCommandOptions& c) {
  const TuneOptions options = tune_options(c);
  TuneSummary summary;
  if (c.merge) {
    summary.options = options;
    summary.conditions = read_shards(c.out_dir, options);
  } else {
    summary = tune_grid(c, options);
    if (options.shard_count > 1) {
      return write_shard(summary, c.out_dir);
    }
  }
  return write_outputs(c, summary);
}

}  // namespace

void add_tune_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<TuneCommandOptions>(
      parent, exit_status, "tune",
      "Tune the bank, airspeed, altitude, angle-of-attack and climb-angle controllers on this\n"
      "database by the report's\n"
      "method (§3.3): reaction curves with Ziegler-Nichols estimates, then gains fitted by\n"
      "flying manoeuvres at a grid of conditions; writes the tuned schedule\n"
      "(tuned_<database>.json) and its report into --out.\nSee " +
          doc_reference("tuning.md") + ".",
      run_tune);
  cmd->add_option("--database", options->database, "Database variant (default windtunnel)")
      ->check(CLI::IsMember({"windtunnel", "flighttest"}));
  add_data_dir_option(*cmd, options->data_dir);
  cmd->add_option("--out", options->out_dir, "Output folder (default tune)");
  cmd->add_option("--grid", options->grid,
                  "full (Λ 16/26/35/45/55/65/72.5°, M 0.4/0.6/0.8/0.95, 400/10k/20k/30k ft) or "
                  "small (CI)");
  cmd->add_option("--sweeps-deg", options->sweeps_deg, "Sweep breakpoints, replacing the grid's");
  cmd->add_option("--machs", options->machs, "Mach breakpoints");
  cmd->add_option("--altitudes-ft", options->altitudes_ft, "Altitude breakpoints");
  cmd->add_option("--masses-kg", options->masses_kg, "Mass breakpoints (default 30000)");
  cmd->add_option("--evaluations", options->evaluations,
                  "Flown cost evaluations per loop and condition (default 40)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--activity-limit", options->activity_limit,
                  "Bound on control activity in moderate turbulence, x Table 6's (default 1.5; "
                  "0 = off)")
      ->check(finite_range(0.0, 100.0));
  cmd->add_option("--min-gain-margin-db", options->min_gain_margin_db,
                  "Gain margin the bank, airspeed and altitude loops must keep, dB (default 6; 0 = "
                  "off)")
      ->check(finite_range(0.0, 40.0));
  cmd->add_option(
         "--min-phase-margin-deg", options->min_phase_margin_deg,
         "Phase margin the bank, airspeed and altitude loops must keep, deg (default 30; 0 "
         "= off)")
      ->check(finite_range(0.0, 90.0));
  cmd->add_option("--min-cell-bank-gain-margin-db", options->min_cell_bank_gain_margin_db,
                  "Bank loop gain margin half-way to the neighbouring nodes and at mass +-15 %, "
                  "dB (default 1; 0 = off)")
      ->check(finite_range(0.0, 40.0));
  cmd->add_option("--jobs", options->jobs, "Conditions tuned in parallel (default 1)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", options->shard, "Tune shard K/N of the grid only");
  cmd->add_flag("--merge", options->merge, "Merge the shard files in --out into the schedule");
  cmd->add_flag("--quiet", options->quiet, "No progress bar");
  cmd->add_flag("--no-plots", options->no_plots,
                "Do not draw the gains against condition (gains_<loop>.png; the schedule and "
                "report are still written)");
}

}  // namespace f111::app
