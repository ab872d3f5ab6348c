#include "f111/aircraft/linearize.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/table_io.h"
#include "f111/fcs/fcs_dynamics.h"

namespace f111 {
namespace {

// States that never feed back into the dynamics (flat Earth, still air),
// and the mass, which the linear model treats as a parameter.
bool ignorable(std::string_view name) {
  constexpr std::string_view kIgnorable[] = {"xe_m",  "ye_m",    "ze_m",     "xew_m",
                                             "yew_m", "psi_rad", "psiw_rad", "mass_kg"};
  return std::find(std::begin(kIgnorable), std::end(kIgnorable), name) != std::end(kIgnorable);
}

std::vector<std::size_t> retained_states() {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < kAircraftStateCount; ++i) {
    if (!ignorable(state_name(i))) {
      kept.push_back(i);
    }
  }
  return kept;
}

constexpr int kInputCount = 4;
double& input_ref(PilotInputs& u, int i) {
  switch (i) {
    case 0:
      return u.stick_lon;
    case 1:
      return u.stick_lat;
    case 2:
      return u.pedal;
    default:
      return u.throttle_lever;
  }
}

void require_equilibrium(const AircraftStateVector& rate, const std::vector<std::size_t>& kept,
                         double tolerance) {
  for (std::size_t i : kept) {
    if (std::abs(rate[static_cast<Eigen::Index>(i)]) > tolerance) {
      throw ComputationError(
          fmt::format("linearize: not an equilibrium: d({})/dt = {:.3e} exceeds {:.1e}; trim first",
                      state_name(i), rate[static_cast<Eigen::Index>(i)], tolerance));
    }
  }
}

// Modal participation of the named states in mode i: the sum over them of
// |v_ki w_ik| (right times left eigenvector), which sums to 1 over all
// states. Unlike eigenvector magnitudes it does not depend on the states'
// units, and the FCS filter modes take their participation in their own
// states.
double participation(const Eigen::MatrixXcd& right, const Eigen::MatrixXcd& left, Eigen::Index i,
                     const std::vector<std::string>& names,
                     std::initializer_list<std::string_view> wanted) {
  double in = 0.0;
  double total = 0.0;
  for (Eigen::Index k = 0; k < right.rows(); ++k) {
    const double share = std::abs(right(k, i) * left(i, k));
    total += share;
    if (std::find(wanted.begin(), wanted.end(), names[static_cast<std::size_t>(k)]) !=
        wanted.end()) {
      in += share;
    }
  }
  return total > 0.0 ? in / total : 0.0;
}

Mode make_mode(std::complex<double> lambda) {
  Mode m;
  m.eigenvalue = lambda;
  m.natural_frequency_radps = std::abs(lambda);
  m.damping_ratio =
      m.natural_frequency_radps > 0.0 ? -lambda.real() / m.natural_frequency_radps : 0.0;
  m.found = true;
  return m;
}

struct Eigen_ {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd right;
  Eigen::MatrixXcd left;
};

Mode best(const Eigen_& e, const std::vector<std::string>& names,
          std::initializer_list<std::string_view> wanted, bool oscillatory,
          double max_frequency_radps = std::numeric_limits<double>::infinity()) {
  double best_share = 0.0;
  Mode mode;
  for (Eigen::Index i = 0; i < e.values.size(); ++i) {
    const std::complex<double> lambda = e.values[i];
    const bool is_oscillatory = std::abs(lambda.imag()) > 1e-9 * std::max(1.0, std::abs(lambda));
    if (is_oscillatory != oscillatory || lambda.imag() < 0.0 ||
        std::abs(lambda) > max_frequency_radps) {
      continue;
    }
    const double share = participation(e.right, e.left, i, names, wanted);
    if (share > best_share) {
      best_share = share;
      mode = make_mode(lambda);
    }
  }
  return mode;
}

// |φ/β| in the eigenvector of the mode (0 without both states or the mode).
double roll_to_sideslip_ratio(const Eigen_& e, const std::vector<std::string>& names,
                              const Mode& mode) {
  const auto phi = std::find(names.begin(), names.end(), "phi_rad");
  const auto beta = std::find(names.begin(), names.end(), "beta_rad");
  if (!mode.found || phi == names.end() || beta == names.end()) {
    return 0.0;
  }
  for (Eigen::Index i = 0; i < e.values.size(); ++i) {
    if (e.values[i] == mode.eigenvalue) {
      const double b = std::abs(e.right(beta - names.begin(), i));
      return b > 0.0 ? std::abs(e.right(phi - names.begin(), i)) / b : 0.0;
    }
  }
  return 0.0;
}

}  // namespace

bool LinearizeOptions::IsValid(std::string* why) const {
  if (!(equilibrium_tolerance > 0.0) || !(perturbation > 0.0 && perturbation < 1e-2)) {
    if (why != nullptr) {
      *why = "equilibrium_tolerance must be positive and perturbation in (0, 0.01)";
    }
    return false;
  }
  return true;
}

namespace {

constexpr std::string_view kOutputNames[] = {"an_g",    "alpha_rad", "beta_rad", "q_radps",
                                             "p_radps", "r_radps",   "tas_mps",  "altitude_m"};
constexpr Eigen::Index kOutputCount = 8;

// The outputs of LinearModel: an_g is A33 / g, the specific force normal to
// the flight path (1 in level flight); the rest are states.
Eigen::VectorXd output_vector(const AircraftState& x, const AircraftOutputs& o) {
  const AirframeState& a = x.airframe;
  Eigen::VectorXd y(kOutputCount);
  y << o.airframe.air_path_accelerations.azw_mps2 / kGravity_mps2, a.alpha_rad, a.beta_rad,
      a.q_radps, a.p_radps, a.r_radps, a.tas_mps, a.altitude_m;
  return y;
}

struct RateAndOutput {
  AircraftStateVector rate;
  Eigen::VectorXd output;
};

struct Perturbed {
  RateAndOutput plus;
  RateAndOutput minus;
  double h = 0.0;
};

void store_column(const Perturbed& p, const std::vector<std::size_t>& kept, Eigen::Index column,
                  Eigen::MatrixXd& state_matrix, Eigen::MatrixXd& output_matrix) {
  const AircraftStateVector diff = (p.plus.rate - p.minus.rate) / (2.0 * p.h);
  for (Eigen::Index row = 0; row < state_matrix.rows(); ++row) {
    state_matrix(row, column) =
        diff[static_cast<Eigen::Index>(kept[static_cast<std::size_t>(row)])];
  }
  output_matrix.col(column) = (p.plus.output - p.minus.output) / (2.0 * p.h);
}

}  // namespace

AircraftState no_rates() {
  AircraftState rates;
  rates.fcs.x51 = 0.0;
  return rates;
}

LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options) {
  return linearize(model, state, inputs, options, no_rates());
}

LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options,
                      const AircraftState& steady_rates) {
  std::string why;
  if (!options.IsValid(&why)) {
    throw InputError({.source = "linearize options",
                      .field = "LinearizeOptions",
                      .value = "",
                      .allowed = "see LinearizeOptions",
                      .problem = why});
  }
  AircraftScratch scratch;
  const std::vector<std::size_t> kept = retained_states();
  const AircraftStateVector x0 = pack(state);
  auto evaluate_at = [&](const AircraftStateVector& x, const PilotInputs& u) {
    AircraftDerivative derivative;
    const AircraftState s = unpack(x);
    evaluate(model, s, u, scratch, derivative);
    return RateAndOutput{pack(derivative.rates), output_vector(s, derivative.outputs)};
  };
  require_equilibrium(evaluate_at(x0, inputs).rate - pack(steady_rates), kept,
                      options.equilibrium_tolerance);

  const auto n = static_cast<Eigen::Index>(kept.size());
  LinearModel linear;
  linear.a.resize(n, n);
  linear.b.resize(n, kInputCount);
  linear.c.resize(kOutputCount, n);
  linear.d.resize(kOutputCount, kInputCount);
  for (std::size_t i : kept) {
    linear.state_names.emplace_back(state_name(i));
  }
  linear.input_names = {"stick_lon", "stick_lat", "pedal", "throttle_lever"};
  linear.output_names.assign(std::begin(kOutputNames), std::end(kOutputNames));

  for (Eigen::Index column = 0; column < n; ++column) {
    const auto index = static_cast<Eigen::Index>(kept[static_cast<std::size_t>(column)]);
    const double h = options.perturbation * std::max(1.0, std::abs(x0[index]));
    AircraftStateVector plus = x0;
    AircraftStateVector minus = x0;
    plus[index] += h;
    minus[index] -= h;
    store_column({evaluate_at(plus, inputs), evaluate_at(minus, inputs), h}, kept, column, linear.a,
                 linear.c);
  }
  for (int column = 0; column < kInputCount; ++column) {
    const double h = options.perturbation;
    PilotInputs plus = inputs;
    PilotInputs minus = inputs;
    input_ref(plus, column) += h;
    input_ref(minus, column) -= h;
    store_column({evaluate_at(x0, plus), evaluate_at(x0, minus), h}, kept, column, linear.b,
                 linear.d);
  }
  return linear;
}

AircraftModes identify_modes(const LinearModel& linear) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(linear.a);
  Eigen_ e{solver.eigenvalues(), solver.eigenvectors(), solver.eigenvectors().inverse()};
  AircraftModes modes;
  for (Eigen::Index i = 0; i < e.values.size(); ++i) {
    modes.eigenvalues.push_back(e.values[i]);
  }
  const auto& n = linear.state_names;
  modes.short_period = best(e, n, {"alpha_rad", "q_radps"}, true);
  modes.dutch_roll = best(e, n, {"beta_rad", "r_radps"}, true);
  modes.dutch_roll.roll_to_sideslip_ratio = roll_to_sideslip_ratio(e, n, modes.dutch_roll);
  modes.roll = best(e, n, {"p_radps"}, false);
  // The phugoid is the slow speed–attitude oscillation, well below the
  // short period; an overdamped phugoid is not reported.
  modes.phugoid = best(e, n, {"tas_mps", "theta_rad", "gammaw_rad", "altitude_m"}, true,
                       0.5 * modes.short_period.natural_frequency_radps);
  modes.spiral = best(e, n, {"phi_rad", "phiw_rad"}, false);
  return modes;
}

namespace {

std::vector<std::string_view> states_of(StateSet set) {
  switch (set) {
    case StateSet::kLongitudinal:
      return {"alpha_rad", "tas_mps", "q_radps", "theta_rad", "altitude_m"};
    case StateSet::kLateral:
      return {"beta_rad", "p_radps", "r_radps", "phi_rad"};
    default:
      return {"alpha_rad", "beta_rad", "tas_mps",   "p_radps",   "q_radps",
              "r_radps",   "phi_rad",  "theta_rad", "altitude_m"};
  }
}

// The bare airframe's inputs: the actuator states (D1–D4: surface = 20 x
// in degrees) and the lagged throttle (D5), per radian and per lever unit.
struct ActuatorInput {
  std::string_view state;
  std::string_view input;
  double state_per_input;
};
constexpr double kActuatorStatePerRad = kDegPerRad / kActuatorOutputScale_deg;
constexpr ActuatorInput kActuatorInputs[] = {{"x24", "elevator_rad", kActuatorStatePerRad},
                                             {"x36", "aileron_rad", kActuatorStatePerRad},
                                             {"x49", "rudder_rad", kActuatorStatePerRad},
                                             {"x50", "spoiler_rad", kActuatorStatePerRad},
                                             {"x51", "throttle_lagged", 1.0}};

Eigen::Index index_of(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw ComputationError(fmt::format("linear model has no state {}", name));
  }
  return static_cast<Eigen::Index>(it - names.begin());
}

}  // namespace

const char* to_string(StateSet set) {
  switch (set) {
    case StateSet::kFull:
      return "full";
    case StateSet::kRigidBody:
      return "rigid-body";
    case StateSet::kLongitudinal:
      return "longitudinal";
    case StateSet::kLateral:
      return "lateral";
  }
  return "unknown";
}

LinearModel select_states(const LinearModel& full, StateSet set) {
  if (set == StateSet::kFull) {
    return full;
  }
  std::vector<Eigen::Index> rows;
  LinearModel bare;
  for (std::string_view name : states_of(set)) {
    rows.push_back(index_of(full.state_names, name));
    bare.state_names.emplace_back(name);
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  constexpr auto kInputs = static_cast<Eigen::Index>(std::size(kActuatorInputs));
  bare.a.resize(n, n);
  bare.b.resize(n, kInputs);
  bare.c.resize(full.c.rows(), n);
  bare.d.resize(full.c.rows(), kInputs);
  for (Eigen::Index c = 0; c < n; ++c) {
    const Eigen::Index from = rows[static_cast<std::size_t>(c)];
    for (Eigen::Index r = 0; r < n; ++r) {
      bare.a(r, c) = full.a(rows[static_cast<std::size_t>(r)], from);
    }
    bare.c.col(c) = full.c.col(from);
  }
  for (Eigen::Index k = 0; k < kInputs; ++k) {
    const ActuatorInput& input = kActuatorInputs[k];
    const Eigen::Index from = index_of(full.state_names, input.state);
    for (Eigen::Index r = 0; r < n; ++r) {
      bare.b(r, k) = full.a(rows[static_cast<std::size_t>(r)], from) * input.state_per_input;
    }
    bare.d.col(k) = full.c.col(from) * input.state_per_input;
    bare.input_names.emplace_back(input.input);
  }
  bare.output_names = full.output_names;
  return bare;
}

LinearModel bare_airframe(const LinearModel& full) {
  return select_states(full, StateSet::kRigidBody);
}

namespace {

ModeSummary summarize(std::string name, const Mode& mode) {
  ModeSummary m;
  m.name = std::move(name);
  m.found = mode.found;
  if (!mode.found) {
    return m;
  }
  m.eigenvalue = mode.eigenvalue;
  m.natural_frequency_radps = mode.natural_frequency_radps;
  m.damping_ratio = mode.damping_ratio;
  const double two_pi = 2.0 * 3.14159265358979323846;
  m.period_s = mode.eigenvalue.imag() != 0.0 ? two_pi / std::abs(mode.eigenvalue.imag()) : 0.0;
  m.time_to_half_or_double_s = mode.eigenvalue.real() != 0.0
                                   ? std::log(2.0) / std::abs(mode.eigenvalue.real())
                                   : std::numeric_limits<double>::infinity();
  return m;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string band_text(const LevelBand& b, const char* unit) {
  if (b.max == kInf) {
    return fmt::format(">= {:g} {}", b.min, unit);
  }
  if (b.min == -kInf) {
    return fmt::format("<= {:g} {}", b.max, unit);
  }
  return fmt::format("{:g} to {:g} {}", b.min, b.max, unit);
}

// Level of a value against the Level 1..3 bands; 4 when outside Level 3.
int level_in(double value, const std::array<LevelBand, 3>& levels) {
  for (int i = 0; i < 3; ++i) {
    if (value >= levels[static_cast<std::size_t>(i)].min &&
        value <= levels[static_cast<std::size_t>(i)].max) {
      return i + 1;
    }
  }
  return 4;
}

FlyingQualityCheck check(std::string criterion, double value, std::string unit,
                         const std::array<LevelBand, 3>& levels, std::string source,
                         bool found = true) {
  FlyingQualityCheck c;
  c.criterion = std::move(criterion);
  c.value = value;
  c.level = found ? level_in(value, levels) : 0;
  c.level1_limits = band_text(levels[0], unit.c_str());
  c.unit = std::move(unit);
  c.source = std::move(source);
  return c;
}

// The Dutch roll meets a level when ζ, ζωn and ωn all reach its minima; the
// ζωn minimum rises with ωn²|φ/β| above the threshold (3.3.1.1).
int dutch_roll_level(const Mode& m, const FlyingQualityLimits& l, std::size_t k) {
  const double zeta = m.damping_ratio;
  const double wn = m.natural_frequency_radps;
  const double excess =
      std::max(0.0, wn * wn * m.roll_to_sideslip_ratio - l.dutch_roll_phi_beta_threshold);
  for (std::size_t i = 0; i < 3; ++i) {
    // Level 3 lists no ζωn minimum: the increase then counts from zero.
    const double listed = l.dutch_roll_zeta_omega[k][i].min;
    const double zeta_omega_min =
        excess > 0.0 ? std::max(listed, 0.0) + l.dutch_roll_phi_beta_slope[i] * excess : listed;
    if (zeta >= l.dutch_roll_damping[k][i].min && zeta * wn >= zeta_omega_min &&
        wn >= l.dutch_roll_frequency[k][i].min) {
      return static_cast<int>(i) + 1;
    }
  }
  return 4;
}

// The tables a limits file may hold, each naming the cell it fills.
struct LimitCell {
  std::string name;
  double* value;
};

std::vector<LimitCell> limit_cells(FlyingQualityLimits& l) {
  std::vector<LimitCell> cells;
  const char categories[] = {'A', 'B', 'C'};
  auto table = [&](std::string_view criterion, LevelTable& t, bool with_max) {
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::size_t i = 0; i < 3; ++i) {
        cells.push_back(
            {fmt::format("{}_min_cat{}_level{}", criterion, categories[k], i + 1), &t[k][i].min});
        if (with_max) {
          cells.push_back(
              {fmt::format("{}_max_cat{}_level{}", criterion, categories[k], i + 1), &t[k][i].max});
        }
      }
    }
  };
  table("cap", l.cap, true);
  table("short_period_frequency", l.short_period_frequency, false);
  table("short_period_damping", l.short_period_damping, true);
  table("dutch_roll_damping", l.dutch_roll_damping, false);
  table("dutch_roll_zeta_omega", l.dutch_roll_zeta_omega, false);
  table("dutch_roll_frequency", l.dutch_roll_frequency, false);
  table("roll_time_constant", l.roll_time_constant, true);
  table("spiral_time_to_double", l.spiral_time_to_double, false);
  return cells;
}

// Scalars every limits file must give.
std::vector<LimitCell> limit_scalars(FlyingQualityLimits& l) {
  return {{"phugoid_damping_min_level1", &l.phugoid_damping_min[0]},
          {"phugoid_damping_min_level2", &l.phugoid_damping_min[1]},
          {"phugoid_time_to_double_min_level3", &l.phugoid_time_to_double_min_s},
          {"dutch_roll_phi_beta_threshold", &l.dutch_roll_phi_beta_threshold},
          {"dutch_roll_phi_beta_slope_level1", &l.dutch_roll_phi_beta_slope[0]},
          {"dutch_roll_phi_beta_slope_level2", &l.dutch_roll_phi_beta_slope[1]},
          {"dutch_roll_phi_beta_slope_level3", &l.dutch_roll_phi_beta_slope[2]}};
}

double scalar_of(const TableSet& set, const std::string& name, const std::filesystem::path& file) {
  const Table& t = set.at(name);
  if (t.dimensions() != 0) {
    throw InputError({.source = file.string(),
                      .field = "tables." + name + ".axes",
                      .value = fmt::format("{} axes", t.dimensions()),
                      .allowed = "[] (one limit per table)",
                      .problem = "a flying-quality limit is a single number"});
  }
  return t.data()[0];
}

}  // namespace

std::filesystem::path flying_quality_limits_file(const std::filesystem::path& data_dir) {
  return data_dir / "handling" / "mil_f_8785c_class_iv.json";
}

FlyingQualityLimits load_flying_quality_limits(const std::filesystem::path& file) {
  const TableSet set = load_table_set(file);
  FlyingQualityLimits limits;
  std::vector<LimitCell> cells = limit_cells(limits);
  const std::vector<LimitCell> scalars = limit_scalars(limits);
  for (const LimitCell& s : scalars) {
    if (!set.contains(s.name)) {
      throw InputError({.source = file.string(),
                        .field = "tables." + s.name,
                        .value = "missing",
                        .allowed = "a 0-D table",
                        .problem = "every flying-quality limits file gives this limit"});
    }
  }
  cells.insert(cells.end(), scalars.begin(), scalars.end());
  for (const std::string& name : set.names()) {
    const auto it = std::find_if(cells.begin(), cells.end(),
                                 [&](const LimitCell& c) { return c.name == name; });
    if (it == cells.end()) {
      throw InputError({.source = file.string(),
                        .field = "tables." + name,
                        .value = name,
                        .allowed =
                            "<criterion>_<min|max>_cat<A|B|C>_level<1|2|3> or a named scalar "
                            "(docs/flying_qualities.md)",
                        .problem = "not a flying-quality limit"});
    }
    *it->value = scalar_of(set, name, file);
  }
  return limits;
}

std::vector<ModeSummary> summarize_modes(const AircraftModes& modes) {
  return {summarize("short_period", modes.short_period), summarize("phugoid", modes.phugoid),
          summarize("dutch_roll", modes.dutch_roll), summarize("roll", modes.roll),
          summarize("spiral", modes.spiral)};
}

FlyingQualities assess_flying_qualities(const AircraftModes& modes, double n_alpha_g_per_rad,
                                        FlightPhaseCategory category,
                                        const FlyingQualityLimits& limits) {
  const auto k = static_cast<std::size_t>(category);
  const FlyingQualityLimits& l = limits;
  FlyingQualities q;
  q.category = category;
  q.n_alpha_g_per_rad = n_alpha_g_per_rad;
  const Mode& sp = modes.short_period;
  q.cap_per_g_s2 = sp.found && n_alpha_g_per_rad > 0.0
                       ? sp.natural_frequency_radps * sp.natural_frequency_radps / n_alpha_g_per_rad
                       : 0.0;
  const char* figure = k == 0 ? "Figure 1" : (k == 1 ? "Figure 2" : "Figure 3");
  q.checks.push_back(check("control_anticipation_parameter", q.cap_per_g_s2, "1/(g s^2)", l.cap[k],
                           fmt::format("MIL-F-8785C 3.2.2.1.1, {}", figure),
                           sp.found && n_alpha_g_per_rad > 0.0));
  q.checks.push_back(check("short_period_frequency", sp.natural_frequency_radps, "rad/s",
                           l.short_period_frequency[k],
                           fmt::format("MIL-F-8785C 3.2.2.1.1, {}", figure), sp.found));
  q.checks.push_back(check("short_period_damping", sp.damping_ratio, "", l.short_period_damping[k],
                           "MIL-F-8785C 3.2.2.1.2, Table IV", sp.found));
  const Mode& ph = modes.phugoid;
  const std::array<LevelBand, 3> phugoid_bands = {LevelBand{l.phugoid_damping_min[0], kInf},
                                                  LevelBand{l.phugoid_damping_min[1], kInf},
                                                  LevelBand{-kInf, kInf}};
  FlyingQualityCheck phugoid = check("phugoid_damping", ph.damping_ratio, "", phugoid_bands,
                                     "MIL-F-8785C 3.2.1.2", ph.found);
  if (ph.found && ph.damping_ratio < 0.0 &&
      std::log(2.0) / ph.eigenvalue.real() < l.phugoid_time_to_double_min_s) {
    phugoid.level = 4;
  }
  q.checks.push_back(phugoid);
  const Mode& dr = modes.dutch_roll;
  FlyingQualityCheck dutch =
      check("dutch_roll_damping", dr.damping_ratio, "", l.dutch_roll_damping[k],
            "MIL-F-8785C 3.3.1.1, Table VI (Class IV)", dr.found);
  dutch.level = dr.found ? dutch_roll_level(dr, l, k) : 0;
  dutch.level1_limits = fmt::format(
      "zeta >= {:g}, zeta wn >= {:g} rad/s, wn >= {:g} rad/s", l.dutch_roll_damping[k][0].min,
      l.dutch_roll_zeta_omega[k][0].min, l.dutch_roll_frequency[k][0].min);
  q.checks.push_back(dutch);
  const Mode& roll = modes.roll;
  const double tau_r =
      roll.found && roll.eigenvalue.real() < 0.0 ? -1.0 / roll.eigenvalue.real() : kInf;
  q.checks.push_back(check("roll_time_constant", tau_r, "s", l.roll_time_constant[k],
                           "MIL-F-8785C 3.3.1.2 (Class IV)", roll.found));
  const Mode& spiral = modes.spiral;
  const double doubling = spiral.found && spiral.eigenvalue.real() > 0.0
                              ? std::log(2.0) / spiral.eigenvalue.real()
                              : kInf;
  q.checks.push_back(check("spiral_time_to_double", doubling, "s", l.spiral_time_to_double[k],
                           "MIL-F-8785C 3.3.1.3, Table VIII (Class IV)", spiral.found));
  return q;
}

std::complex<double> least_stable_eigenvalue(const LinearModel& linear, double neutral_tolerance) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(linear.a, /*computeEigenvectors=*/false);
  std::complex<double> worst(-std::numeric_limits<double>::infinity(), 0.0);
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    const std::complex<double> lambda = solver.eigenvalues()[i];
    if (std::abs(lambda) > neutral_tolerance && lambda.real() > worst.real()) {
      worst = lambda;
    }
  }
  return worst;
}

const char* to_string(FlightPhaseCategory category) {
  switch (category) {
    case FlightPhaseCategory::kA:
      return "A";
    case FlightPhaseCategory::kB:
      return "B";
    case FlightPhaseCategory::kC:
      return "C";
  }
  return "A";
}

}  // namespace f111
