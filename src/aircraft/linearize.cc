#include "f111/aircraft/linearize.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"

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

LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options) {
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
  auto rate = [&](const AircraftStateVector& x, const PilotInputs& u) {
    return pack(derivatives(model, unpack(x), u, scratch));
  };
  require_equilibrium(rate(x0, inputs), kept, options.equilibrium_tolerance);

  const auto n = static_cast<Eigen::Index>(kept.size());
  LinearModel linear;
  linear.a.resize(n, n);
  linear.b.resize(n, kInputCount);
  for (std::size_t i : kept) {
    linear.state_names.emplace_back(state_name(i));
  }
  linear.input_names = {"stick_lon", "stick_lat", "pedal", "throttle_lever"};

  for (Eigen::Index column = 0; column < n; ++column) {
    const auto index = static_cast<Eigen::Index>(kept[static_cast<std::size_t>(column)]);
    const double h = options.perturbation * std::max(1.0, std::abs(x0[index]));
    AircraftStateVector plus = x0;
    AircraftStateVector minus = x0;
    plus[index] += h;
    minus[index] -= h;
    const AircraftStateVector diff = (rate(plus, inputs) - rate(minus, inputs)) / (2.0 * h);
    for (Eigen::Index row = 0; row < n; ++row) {
      linear.a(row, column) = diff[static_cast<Eigen::Index>(kept[static_cast<std::size_t>(row)])];
    }
  }
  for (int column = 0; column < kInputCount; ++column) {
    const double h = options.perturbation;
    PilotInputs plus = inputs;
    PilotInputs minus = inputs;
    input_ref(plus, column) += h;
    input_ref(minus, column) -= h;
    const AircraftStateVector diff = (rate(x0, plus) - rate(x0, minus)) / (2.0 * h);
    for (Eigen::Index row = 0; row < n; ++row) {
      linear.b(row, column) = diff[static_cast<Eigen::Index>(kept[static_cast<std::size_t>(row)])];
    }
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
  modes.roll = best(e, n, {"p_radps"}, false);
  // The phugoid is the slow speed–attitude oscillation, well below the
  // short period; an overdamped phugoid is not reported.
  modes.phugoid = best(e, n, {"tas_mps", "theta_rad", "gammaw_rad", "altitude_m"}, true,
                       0.5 * modes.short_period.natural_frequency_radps);
  modes.spiral = best(e, n, {"phi_rad", "phiw_rad"}, false);
  return modes;
}

LinearModel bare_airframe(const LinearModel& full) {
  constexpr std::string_view kRigidBody[] = {"alpha_rad", "beta_rad",  "tas_mps",
                                             "p_radps",   "q_radps",   "r_radps",
                                             "phi_rad",   "theta_rad", "altitude_m"};
  std::vector<Eigen::Index> rows;
  LinearModel bare;
  for (std::size_t i = 0; i < full.state_names.size(); ++i) {
    if (std::find(std::begin(kRigidBody), std::end(kRigidBody), full.state_names[i]) !=
        std::end(kRigidBody)) {
      rows.push_back(static_cast<Eigen::Index>(i));
      bare.state_names.push_back(full.state_names[i]);
    }
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  bare.a.resize(n, n);
  bare.b.resize(n, full.b.cols());
  for (Eigen::Index r = 0; r < n; ++r) {
    for (Eigen::Index c = 0; c < n; ++c) {
      bare.a(r, c) = full.a(rows[static_cast<std::size_t>(r)], rows[static_cast<std::size_t>(c)]);
    }
    bare.b.row(r) = full.b.row(rows[static_cast<std::size_t>(r)]);
  }
  bare.input_names = full.input_names;
  return bare;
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

}  // namespace f111
