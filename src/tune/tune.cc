#include "f111/tune/tune.h"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>

#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/trim/trim.h"
#include "f111/tune/loop_margins.h"
#include "loop_tests.h"

namespace f111 {

namespace {

using tune_detail::TestCondition;
using Gains = std::array<double, kScheduledGainCount>;

// The search box of each tuned gain, in the controllers' units. Wide
// enough to hold Table 6's values at every condition and the hand
// fine-tune of the feasibility study (issue 26: Kφp −0.03, Kφi −0.001,
// Kφd −0.015; KVp 3, KVi 0.5, KVd 4; Khd −0.02), with the signs the loops
// need (docs/controllers.md, "Row assignment by sign").
struct GainBox {
  const char* name;
  double lower;
  double upper;
};
constexpr std::array<GainBox, 15> kGainBoxes = {{
    {"bank_proportional_per_deg", -0.10, -0.004},
    {"bank_integral_per_deg_s", -0.02, 0.0},
    {"bank_derivative_per_degps", -0.06, 0.0},
    {"velocity_proportional_per_mps", 0.1, 5.0},
    {"velocity_integral_per_m", 0.0, 2.0},
    {"velocity_derivative_per_mps2", 0.0, 10.0},
    {"altitude_proportional_per_m", -0.015, -0.0005},
    {"altitude_derivative_per_mps", -0.04, -0.002},
    {"altitude_climb_angle_per_deg", 0.0, 0.06},
    // α (Table 6: −0.306, −1.358, 0.086 everywhere) and γ (Table 6:
    // Kγp −0.113 M, Kγi −0.014…−0.085, Kγ̇ 0.033…0.048 over the grid): about
    // four times Table 6's at most, with the loops' signs.
    {"alpha_proportional_per_deg", -1.2, -0.05},
    {"alpha_integral_per_deg_s", -5.5, 0.0},
    {"alpha_alpha_rate_per_degps", 0.0, 0.35},
    {"climb_angle_proportional_per_deg", -0.45, -0.01},
    {"climb_angle_integral_per_deg_s", -0.35, 0.0},
    {"climb_angle_climb_rate_per_degps", 0.0, 0.2},
}};

// The optimiser's relative tolerance on the normalised gains (0.2 % of
// each box): finer than any difference a flown metric can show.
constexpr double kRelativeTolerance = 2e-3;
// The optimiser's first step, a tenth of each box.
constexpr double kInitialStep = 0.1;

const GainBox& box(std::size_t gain_index) {
  const std::string_view name = scheduled_gain_names()[gain_index];
  for (const GainBox& b : kGainBoxes) {
    if (name == b.name) {
      return b;
    }
  }
  throw std::logic_error("no search box for a tuned gain");
}

struct NloptDeleter {
  void operator()(nlopt_opt_s* o) const { nlopt_destroy(o); }
};
using Optimizer = std::unique_ptr<nlopt_opt_s, NloptDeleter>;

struct Search {
  const TestCondition* condition;
  TunedLoop loop;
  Gains base;
  std::array<std::size_t, 3> indices;
  const TuneOptions* options;
  double table6_activity;
  int evaluations = 0;

  Gains gains_at(const double* u) const {
    Gains g = base;
    for (std::size_t k = 0; k < indices.size(); ++k) {
      const GainBox& b = box(indices[k]);
      g[indices[k]] = b.lower + std::clamp(u[k], 0.0, 1.0) * (b.upper - b.lower);
    }
    return g;
  }
};

double objective(unsigned /*n*/, const double* u, double* /*grad*/, void* data) {
  auto& search = *static_cast<Search*>(data);
  ++search.evaluations;
  try {
    return tune_detail::score_loop(*search.condition, search.loop, search.gains_at(u),
                                   *search.options, search.table6_activity)
        .cost;
  } catch (const std::exception&) {
    return std::numeric_limits<double>::max();  // a candidate the model cannot fly
  }
}

// The loop's best gains in their boxes from the current ones (Subplex:
// derivative-free, robust on the kinks of max-based flown costs).
Gains optimise_loop(Search& search) {
  std::array<double, 3> u{};
  for (std::size_t k = 0; k < 3; ++k) {
    const GainBox& b = box(search.indices[k]);
    u[k] = std::clamp((search.base[search.indices[k]] - b.lower) / (b.upper - b.lower), 0.0, 1.0);
  }
  const Optimizer opt(nlopt_create(NLOPT_LN_SBPLX, 3));
  const std::array<double, 3> lower{0.0, 0.0, 0.0};
  const std::array<double, 3> upper{1.0, 1.0, 1.0};
  nlopt_set_lower_bounds(opt.get(), lower.data());
  nlopt_set_upper_bounds(opt.get(), upper.data());
  nlopt_set_min_objective(opt.get(), objective, &search);
  nlopt_set_maxeval(opt.get(), search.options->max_evaluations);
  nlopt_set_xtol_rel(opt.get(), kRelativeTolerance);
  nlopt_set_initial_step1(opt.get(), kInitialStep);
  double best = 0.0;
  nlopt_optimize(opt.get(), u.data(), &best);  // any stop leaves the best point found in u
  return search.gains_at(u.data());
}

// The plants the margins are taken on: about the trim, and about the
// steady turn at the steep bank capture's angle when it trims.
std::vector<LoopPlant> margin_plants(const AircraftModel& model, const TrimCondition& level,
                                     const TestCondition& c) {
  std::vector<LoopPlant> plants;
  try {
    plants.push_back(loop_plant(model, c.trim));
    TrimCondition turn = level;
    turn.bank_rad = deg_to_rad(tune_detail::bank_test_angle(c, true));
    const TrimSummary steady = trim(model, turn);
    if (steady.converged()) {
      plants.push_back(loop_plant(model, steady));
    }
  } catch (const ComputationError&) {
    // the turn (or a perturbation) leaves the model's domain: the margins
    // are judged on the plants that could be built
  }
  return plants;
}

// Half-way from `x` to its neighbours on `axis` (none at an end).
std::vector<double> half_way_points(const std::vector<double>& axis, double x) {
  std::vector<double> out;
  const auto it = std::find(axis.begin(), axis.end(), x);
  if (it == axis.end()) {
    return out;
  }
  if (it != axis.begin()) {
    out.push_back(0.5 * (x + *(it - 1)));
  }
  if (it + 1 != axis.end()) {
    out.push_back(0.5 * (x + *(it + 1)));
  }
  return out;
}

// The mass spread the cell check covers (the held-out conditions fly 25 to
// 35 t about the grid's 30 t).
constexpr double kCellMassSpread = 0.15;

// The steep turn's plants about the cell around the node: half-way to each
// grid neighbour (one axis at a time) and the node at its mass ±15 %. A
// point that does not trim in the steep turn is left out.
std::vector<LoopPlant> cell_plants(const std::shared_ptr<const AircraftDatabase>& database,
                                   const TuneOptions& options, const TuneCondition& node,
                                   double bank_deg) {
  std::vector<TuneCondition> points;
  for (const double sweep : half_way_points(options.sweeps_deg, node.sweep_deg)) {
    points.push_back({sweep, node.mach, node.altitude_ft, node.mass_kg});
  }
  for (const double mach : half_way_points(options.machs, node.mach)) {
    points.push_back({node.sweep_deg, mach, node.altitude_ft, node.mass_kg});
  }
  for (const double altitude : half_way_points(options.altitudes_ft, node.altitude_ft)) {
    points.push_back({node.sweep_deg, node.mach, altitude, node.mass_kg});
  }
  for (const double f : {1.0 - kCellMassSpread, 1.0 + kCellMassSpread}) {
    points.push_back({node.sweep_deg, node.mach, node.altitude_ft, node.mass_kg * f});
  }
  std::vector<LoopPlant> plants;
  for (const TuneCondition& p : points) {
    AircraftConfig config;
    config.sweep_deg = p.sweep_deg;
    config.weapons_drag_index = options.drag_index;
    const AircraftModel model(database, config);
    TrimCondition turn;
    turn.mass_kg = p.mass_kg;
    turn.altitude_ft = p.altitude_ft;
    turn.mach = p.mach;
    turn.bank_rad = deg_to_rad(bank_deg);
    try {
      const TrimSummary steady = trim(model, turn);
      if (steady.converged()) {
        plants.push_back(loop_plant(model, steady));
      }
    } catch (const std::runtime_error&) {
      // outside the model's domain (ComputationError) or the mass limits (InputError): not part of
      // the cell
    }
  }
  return plants;
}

Gains table6_gains(const TuneCondition& c, double dynamic_pressure_Pa) {
  const ControllerGains g =
      schedule_controller_gains(c.sweep_deg, c.mach, c.altitude_ft, dynamic_pressure_Pa);
  Gains out{};
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    out[i] = scheduled_gain(g, i);
  }
  return out;
}

void check_axis(const std::vector<double>& values, const char* name, double low, double high,
                std::string* why, bool& ok) {
  if (!ok) {
    return;
  }
  if (values.empty()) {
    ok = false;
    *why = fmt::format("{}: at least one value", name);
    return;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= low && values[i] <= high) || (i > 0 && !(values[i] > values[i - 1]))) {
      ok = false;
      *why = fmt::format("{}[{}] = {:g}: values strictly increasing within {:g} to {:g}", name, i,
                         values[i], low, high);
      return;
    }
  }
}

}  // namespace

const char* to_string(TunedLoop loop) {
  switch (loop) {
    case TunedLoop::kBank:
      return "bank";
    case TunedLoop::kVelocity:
      return "velocity";
    case TunedLoop::kAltitude:
      return "altitude";
    case TunedLoop::kAlpha:
      return "alpha";
    case TunedLoop::kClimbAngle:
      return "climb_angle";
  }
  return "?";
}

std::array<std::size_t, 3> tuned_gain_indices(TunedLoop loop) {
  const auto at = [](std::string_view name) { return *scheduled_gain_index(name); };
  switch (loop) {
    case TunedLoop::kBank:
      return {at("bank_proportional_per_deg"), at("bank_integral_per_deg_s"),
              at("bank_derivative_per_degps")};
    case TunedLoop::kVelocity:
      return {at("velocity_proportional_per_mps"), at("velocity_integral_per_m"),
              at("velocity_derivative_per_mps2")};
    case TunedLoop::kAltitude:
      return {at("altitude_proportional_per_m"), at("altitude_derivative_per_mps"),
              at("altitude_climb_angle_per_deg")};
    case TunedLoop::kAlpha:
      return {at("alpha_proportional_per_deg"), at("alpha_integral_per_deg_s"),
              at("alpha_alpha_rate_per_degps")};
    case TunedLoop::kClimbAngle:
      return {at("climb_angle_proportional_per_deg"), at("climb_angle_integral_per_deg_s"),
              at("climb_angle_climb_rate_per_degps")};
  }
  return {};
}

bool TuneOptions::IsValid(std::string* why) const {
  std::string scratch;
  std::string* out = why != nullptr ? why : &scratch;
  bool ok = true;
  check_axis(sweeps_deg, "sweeps_deg", 16.0, 72.5, out, ok);
  check_axis(machs, "machs", 0.1, 2.5, out, ok);
  check_axis(altitudes_ft, "altitudes_ft", 0.0, 65000.0, out, ok);
  check_axis(masses_kg, "masses_kg", 20000.0, 45000.0, out, ok);
  if (!ok) {
    return false;
  }
  if (max_evaluations < 1 || max_evaluations > 100000) {
    *out = fmt::format("max_evaluations = {}: 1 to 100000", max_evaluations);
    return false;
  }
  if (!(turbulence_activity_limit >= 0.0) || !std::isfinite(turbulence_activity_limit)) {
    *out = fmt::format("turbulence_activity_limit = {:g}: finite and >= 0 (0 = no check)",
                       turbulence_activity_limit);
    return false;
  }
  if (!(min_cell_bank_gain_margin_db >= 0.0 && min_cell_bank_gain_margin_db <= 40.0)) {
    *out = fmt::format("min_cell_bank_gain_margin_db = {:g}: 0 to 40 dB (0 = no check)",
                       min_cell_bank_gain_margin_db);
    return false;
  }
  if (!(min_gain_margin_db >= 0.0 && min_gain_margin_db <= 40.0) ||
      !(min_phase_margin_deg >= 0.0 && min_phase_margin_deg <= 90.0)) {
    *out = fmt::format(
        "min_gain_margin_db = {:g}, min_phase_margin_deg = {:g}: 0 to 40 dB and 0 to 90 deg "
        "(0 = no check)",
        min_gain_margin_db, min_phase_margin_deg);
    return false;
  }
  if (!(smoothing >= 0.0 && smoothing <= 1.0)) {
    *out = fmt::format("smoothing = {:g}: 0 to 1", smoothing);
    return false;
  }
  if (jobs < 1 || jobs > 1024) {
    *out = fmt::format("jobs = {}: 1 to 1024", jobs);
    return false;
  }
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count) {
    *out = fmt::format("shard {}/{}: K/N with 1 <= K <= N", shard_index + 1, shard_count);
    return false;
  }
  if (!(drag_index >= 0.0) || !std::isfinite(drag_index)) {
    *out = fmt::format("drag_index = {:g}: finite and >= 0", drag_index);
    return false;
  }
  return true;
}

std::vector<TuneCondition> TuneOptions::conditions() const {
  std::vector<TuneCondition> out;
  for (const double sweep : sweeps_deg) {
    for (const double mach : machs) {
      for (const double altitude : altitudes_ft) {
        for (const double mass : masses_kg) {
          out.push_back({sweep, mach, altitude, mass});
        }
      }
    }
  }
  return out;
}

ConditionResult tune_condition(std::shared_ptr<const AircraftDatabase> database,
                               const TuneOptions& options, const TuneCondition& condition) {
  ConditionResult result;
  result.condition = condition;
  AircraftConfig config;
  config.sweep_deg = condition.sweep_deg;
  config.weapons_drag_index = options.drag_index;
  const auto model = std::make_shared<const AircraftModel>(database, config);
  TrimCondition level;
  level.mass_kg = condition.mass_kg;
  level.altitude_ft = condition.altitude_ft;
  level.mach = condition.mach;
  TestCondition c{model, {}, std::nullopt, {}, {}};
  try {
    c.trim = trim(*model, level);
  } catch (const ComputationError& error) {
    c.trim.message = error.what();
  }
  if (!c.trim.converged()) {
    result.reason = "no trim: " + c.trim.message;
    return result;
  }
  result.trimmed = true;
  result.dynamic_pressure_Pa = c.trim.outputs.dynamic_pressure_Pa;
  c.max_turn_g = tune_detail::feasible_turn_load_factor(*model, level);
  c.plants = margin_plants(*model, level, c);
  if (options.min_cell_bank_gain_margin_db > 0.0) {
    c.cell_plants =
        cell_plants(database, options, condition, tune_detail::bank_test_angle(c, true));
  }
  Gains gains = table6_gains(condition, result.dynamic_pressure_Pa);
  const Gains table6 = gains;
  for (const TunedLoop loop : kTunedLoops) {
    LoopResult r;
    r.loop = loop;
    const auto indices = tuned_gain_indices(loop);
    for (std::size_t k = 0; k < 3; ++k) {
      r.table6[k] = table6[indices[k]];
    }
    r.reaction = tune_detail::reaction_curve(c, loop);
    const double activity =
        options.turbulence_activity_limit > 0.0
            ? tune_detail::turbulence_activity(c, loop, table6, options.structure)
            : 0.0;
    r.before = tune_detail::score_loop(c, loop, table6, options, activity);
    Search search{&c, loop, gains, indices, &options, activity};
    const Gains candidate = optimise_loop(search);
    r.evaluations = search.evaluations;
    r.after = tune_detail::score_loop(c, loop, candidate, options, activity);
    // Never worse than the gains it started from (Table 6's for this loop).
    r.start = tune_detail::score_loop(c, loop, gains, options, activity);
    if (r.after.cost <= r.start.cost) {
      gains = candidate;
    } else {
      r.after = r.start;
    }
    for (std::size_t k = 0; k < 3; ++k) {
      r.tuned[k] = gains[indices[k]];
    }
    result.loops.push_back(r);
  }
  result.gains = gains;
  return result;
}

TuneSummary tune_gains(std::shared_ptr<const AircraftDatabase> database, const TuneOptions& options,
                       const TuneProgress& progress) {
  if (std::string why; !options.IsValid(&why)) {
    throw InputError({"tune options", "options", "", "valid tuning options", why});
  }
  if (!database) {
    throw InputError({"tune", "database", "none", "a loaded aircraft database", ""});
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<TuneCondition> mine;
  const std::vector<TuneCondition> all = options.conditions();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(options.shard_count)) ==
        options.shard_index) {
      mine.push_back(all[i]);
    }
  }
  TuneSummary summary;
  summary.options = options;
  summary.conditions.resize(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  int done = 0;
  const auto worker = [&] {
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      summary.conditions[i] = tune_condition(database, options, mine[i]);
      const std::lock_guard lock(report);
      ++done;
      if (progress) {
        progress(done, static_cast<int>(mine.size()), summary.conditions[i]);
      }
    }
  };
  std::vector<std::jthread> threads;
  const int jobs =
      std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(1, mine.size())));
  for (int j = 1; j < jobs; ++j) {
    threads.emplace_back(worker);
  }
  worker();
  threads.clear();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

namespace {

struct GridAxis {
  AxisKind kind;
  std::vector<double> values;
};

std::vector<GridAxis> grid_axes(const TuneOptions& o) {
  std::vector<GridAxis> axes;
  const auto add = [&](AxisKind kind, const std::vector<double>& v) {
    if (v.size() > 1) {
      axes.push_back({kind, v});
    }
  };
  add(AxisKind::kSweepDeg, o.sweeps_deg);
  add(AxisKind::kMach, o.machs);
  add(AxisKind::kAltitudeFt, o.altitudes_ft);
  add(AxisKind::kMassKg, o.masses_kg);
  return axes;
}

double condition_value(const TuneCondition& c, AxisKind kind) {
  switch (kind) {
    case AxisKind::kSweepDeg:
      return c.sweep_deg;
    case AxisKind::kMach:
      return c.mach;
    case AxisKind::kAltitudeFt:
      return c.altitude_ft;
    default:
      return c.mass_kg;
  }
}

// The multi-index of each node, last axis fastest.
std::vector<std::vector<std::size_t>> node_indices(const std::vector<GridAxis>& axes) {
  std::size_t count = 1;
  for (const GridAxis& a : axes) {
    count *= a.values.size();
  }
  std::vector<std::vector<std::size_t>> nodes(count, std::vector<std::size_t>(axes.size()));
  for (std::size_t n = 0; n < count; ++n) {
    std::size_t rest = n;
    for (std::size_t d = axes.size(); d-- > 0;) {
      nodes[n][d] = rest % axes[d].values.size();
      rest /= axes[d].values.size();
    }
  }
  return nodes;
}

}  // namespace

GainSchedule fit_gain_schedule(const TuneOptions& options,
                               const std::vector<ConditionResult>& conditions) {
  const std::vector<GridAxis> axes = grid_axes(options);
  const auto nodes = node_indices(axes);
  // Each node's tuned gains, where its condition trimmed.
  std::vector<const ConditionResult*> at(nodes.size(), nullptr);
  for (const ConditionResult& r : conditions) {
    if (!r.trimmed) {
      continue;
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      bool match = true;
      for (std::size_t d = 0; d < axes.size() && match; ++d) {
        match = axes[d].values[nodes[n][d]] == condition_value(r.condition, axes[d].kind);
      }
      if (match) {
        at[n] = &r;
      }
    }
  }
  if (std::none_of(at.begin(), at.end(), [](const ConditionResult* r) { return r != nullptr; })) {
    throw InputError({"tune", "conditions", "none trimmed", "at least one condition that trims",
                      "no gains to schedule"});
  }
  // Nodes without a trim take the nearest trimmed node's gains (index
  // distance: the grid's own notion of neighbour).
  std::vector<Gains> values(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::max();
    for (std::size_t m = 0; m < nodes.size(); ++m) {
      if (at[m] == nullptr) {
        continue;
      }
      double d2 = 0.0;
      for (std::size_t d = 0; d < axes.size(); ++d) {
        const double diff = static_cast<double>(nodes[n][d]) - static_cast<double>(nodes[m][d]);
        d2 += diff * diff;
      }
      if (d2 < best_distance) {
        best_distance = d2;
        best = m;
      }
    }
    values[n] = at[best]->gains;
  }
  // Smoothing: each node moves towards its axis neighbours' mean.
  std::vector<Gains> smoothed = values;
  if (options.smoothing > 0.0) {
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      Gains sum{};
      int count = 0;
      for (std::size_t m = 0; m < nodes.size(); ++m) {
        int differing = 0;
        bool adjacent = true;
        for (std::size_t d = 0; d < axes.size(); ++d) {
          const auto a = static_cast<long>(nodes[n][d]);
          const auto b = static_cast<long>(nodes[m][d]);
          if (a != b) {
            ++differing;
            adjacent = adjacent && std::abs(a - b) == 1;
          }
        }
        if (differing != 1 || !adjacent) {
          continue;
        }
        for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
          sum[i] += values[m][i];
        }
        ++count;
      }
      if (count == 0) {
        continue;
      }
      for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
        smoothed[n][i] = (1.0 - options.smoothing) * values[n][i] +
                         options.smoothing * sum[i] / static_cast<double>(count);
      }
    }
  }
  GainSchedule schedule;
  schedule.identity.name = "tuned";
  schedule.plant = options.database;
  schedule.form = GainScheduleForm::kGrid;
  schedule.structure = options.structure;
  schedule.description =
      fmt::format("Tuned by f111sim tune for the {} database over {} conditions (docs/tuning.md)",
                  options.database, nodes.size());
  std::vector<TableAxis> table_axes;
  for (const GridAxis& a : axes) {
    table_axes.push_back({a.kind, a.values});
  }
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    std::vector<double> data(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      data[n] = smoothed[n][i];
    }
    schedule.gains.emplace_back(std::string(scheduled_gain_names()[i]), "", table_axes,
                                std::move(data));
  }
  return schedule;
}

std::string TuneSummary::BriefReport() const {
  int trimmed = 0;
  double before = 0.0, after = 0.0;
  for (const ConditionResult& c : conditions) {
    if (!c.trimmed) {
      continue;
    }
    ++trimmed;
    for (const LoopResult& l : c.loops) {
      before += l.before.cost;
      after += l.after.cost;
    }
  }
  return fmt::format(
      "Tuned {} of {} conditions ({} not trimmed) in {:.1f} s; total cost {:.4g} with Table 6, "
      "{:.4g} tuned\n",
      trimmed, conditions.size(), conditions.size() - static_cast<std::size_t>(trimmed),
      wall_time_s, before, after);
}

std::string TuneSummary::FullReport() const {
  std::string out = BriefReport();
  for (const ConditionResult& c : conditions) {
    out += fmt::format("\nsweep {:g} deg, M {:g}, {:g} ft, {:g} kg: ", c.condition.sweep_deg,
                       c.condition.mach, c.condition.altitude_ft, c.condition.mass_kg);
    if (!c.trimmed) {
      out += c.reason + "\n";
      continue;
    }
    out += fmt::format("q {:.0f} Pa\n", c.dynamic_pressure_Pa);
    for (const LoopResult& l : c.loops) {
      out += fmt::format(
          "  {:<8} Table 6 [{:.4g} {:.4g} {:.4g}] cost {:.4g} | Z-N [{:.4g} {:.4g} {:.4g}] | "
          "tuned [{:.4g} {:.4g} {:.4g}] cost {:.4g} ({} evaluations) | GM {:.1f} -> {:.1f} dB, "
          "PM {:.0f} -> {:.0f} deg\n",
          to_string(l.loop), l.table6[0], l.table6[1], l.table6[2], l.before.cost,
          l.reaction.ziegler_nichols[0], l.reaction.ziegler_nichols[1],
          l.reaction.ziegler_nichols[2], l.tuned[0], l.tuned[1], l.tuned[2], l.after.cost,
          l.evaluations, l.before.gain_margin_db, l.after.gain_margin_db, l.before.phase_margin_deg,
          l.after.phase_margin_deg);
    }
  }
  return out;
}

}  // namespace f111
