#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "f111/aircraft/linearize.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/gearing.h"
#include "f111/fcs/pilot_inputs.h"
#include "f111/trim/trim.h"
#include "trim_detail.h"

namespace f111::trim_detail {
namespace {

// A general steady flight (docs/trim.md, "Steady turns, pull-ups, climbs
// and sideslips"): the same two stages, with the lateral controls, the
// sideslip, the bank and the turn rate among the unknowns.
enum class SteadyKind { kWingsLevel, kTurnByRate, kTurnByBank, kSideslip };

// Unknown indices; the last one or two depend on the kind.
enum SteadyIndex : int {
  kAlpha,
  kElevator,
  kThrottle,
  kStickLon,
  kStickLat,
  kPedal,
  kLateral1,  // β, or φ in a sideslip
  kLateral2,  // φ in a turn of given rate, ψ̇ in a turn of given bank
};

struct SteadyProblem {
  explicit SteadyProblem(const Problem& p) : base(p) {}
  const Problem& base;
  SteadyKind kind = SteadyKind::kWingsLevel;
  double gamma_rad = 0.0;
  double turn_rate_radps = 0.0;  // held in kTurnByRate
  double bank_rad = 0.0;         // held in kTurnByBank
  double sideslip_rad = 0.0;     // held in kSideslip
  double pullup_q_radps = 0.0;
  FcsConfig fcs_config;  // scheduled at the trim's Mach and altitude
  Eigen::VectorXd lower, upper, scale;
  int size() const { return static_cast<int>(scale.size()); }
  bool turning() const {
    return kind == SteadyKind::kTurnByRate || kind == SteadyKind::kTurnByBank;
  }
};

struct SteadyUnknowns {
  double alpha_rad = 0.0;
  double elevator_rad = 0.0;
  PilotInputs inputs;
  double beta_rad = 0.0;
  double phi_rad = 0.0;
  double turn_rate_radps = 0.0;
};

SteadyUnknowns decode(const SteadyProblem& sp, const Eigen::VectorXd& z) {
  SteadyUnknowns u;
  u.alpha_rad = z[kAlpha];
  u.elevator_rad = z[kElevator];
  u.inputs.throttle_lever = z[kThrottle];  // C46 at rest: u1 = x51
  u.inputs.stick_lon = z[kStickLon];
  u.inputs.stick_lat = z[kStickLat];
  u.inputs.pedal = z[kPedal];
  switch (sp.kind) {
    case SteadyKind::kWingsLevel:
      u.beta_rad = z[kLateral1];
      break;
    case SteadyKind::kTurnByRate:
      u.beta_rad = z[kLateral1];
      u.phi_rad = z[kLateral2];
      u.turn_rate_radps = sp.turn_rate_radps;
      break;
    case SteadyKind::kTurnByBank:
      u.beta_rad = z[kLateral1];
      u.phi_rad = sp.bank_rad;
      u.turn_rate_radps = z[kLateral2];
      break;
    case SteadyKind::kSideslip:
      u.beta_rad = sp.sideslip_rad;
      u.phi_rad = z[kLateral1];
      break;
  }
  return u;
}

// The rate-of-climb constraint (Stevens & Lewis, Aircraft Control and
// Simulation, §3.6): the θ that puts the air velocity at climb angle γ,
// sin γ = a sin θ − b cos θ.
double pitch_for_climb(double alpha, double beta, double phi, double gamma) {
  const double a = std::cos(alpha) * std::cos(beta);
  const double b =
      std::sin(phi) * std::sin(beta) + std::cos(phi) * std::sin(alpha) * std::cos(beta);
  const double sg = std::sin(gamma);
  return std::atan2(a * b + sg * std::sqrt(a * a - sg * sg + b * b), a * a - sg * sg);
}

// The air-path angles φw, γw, ψw of the same attitude (A22–A27's axes): the
// wind axes' Euler angles, from C_wn = C_wb(α, β) C_bn(φ, θ, ψ).
void set_air_path_angles(AirframeState& a) {
  const double ca = std::cos(a.alpha_rad), sa = std::sin(a.alpha_rad);
  const double cb = std::cos(a.beta_rad), sb = std::sin(a.beta_rad);
  const double cf = std::cos(a.phi_rad), sf = std::sin(a.phi_rad);
  const double ct = std::cos(a.theta_rad), st = std::sin(a.theta_rad);
  const double cp = std::cos(a.psi_rad), sp = std::sin(a.psi_rad);
  Matrix3 c_bn;
  c_bn << ct * cp, ct * sp, -st, sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,
      cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  Matrix3 c_wb;
  c_wb << ca * cb, sb, sa * cb, -ca * sb, cb, -sa * sb, -sa, 0.0, ca;
  const Matrix3 c_wn = c_wb * c_bn;
  a.psiw_rad = std::atan2(c_wn(0, 1), c_wn(0, 0));
  a.gammaw_rad = -std::asin(std::clamp(c_wn(0, 2), -1.0, 1.0));
  a.phiw_rad = std::atan2(c_wn(1, 2), c_wn(2, 2));
}

FcsSensors steady_sensors(const AirframeState& a) {
  FcsSensors s;  // every derivative zero: the motion is steady
  s.tas_mps = a.tas_mps;
  s.alpha_rad = a.alpha_rad;
  s.p_radps = a.p_radps;
  s.q_radps = a.q_radps;
  s.r_radps = a.r_radps;
  s.phi_rad = a.phi_rad;
  s.theta_rad = a.theta_rad;
  return s;
}

struct SteadyPoint {
  AircraftState state;
  PilotInputs inputs;
  double pitch_error_degps = 0.0;
};

SteadyPoint steady_point(const SteadyProblem& sp, const Eigen::VectorXd& z) {
  const SteadyUnknowns u = decode(sp, z);
  const Problem& problem = sp.base;
  SteadyPoint point;
  point.inputs = u.inputs;
  AirframeState& a = point.state.airframe;
  a.alpha_rad = u.alpha_rad;
  a.beta_rad = u.beta_rad;
  a.tas_mps = problem.tas_mps;
  a.phi_rad = u.phi_rad;
  a.theta_rad = pitch_for_climb(u.alpha_rad, u.beta_rad, u.phi_rad, sp.gamma_rad);
  a.psi_rad = problem.condition.heading_rad;
  // A16–A18 with φ̇ = θ̇ = 0 and ψ̇ held (Stevens & Lewis' turn kinematics),
  // plus the pull-up's pitch rate.
  a.p_radps = -u.turn_rate_radps * std::sin(a.theta_rad);
  a.q_radps = u.turn_rate_radps * std::sin(a.phi_rad) * std::cos(a.theta_rad) + sp.pullup_q_radps;
  a.r_radps = u.turn_rate_radps * std::cos(a.phi_rad) * std::cos(a.theta_rad);
  set_air_path_angles(a);
  a.altitude_m = problem.altitude_m;
  a.ze_m = -problem.altitude_m;
  a.mass_kg = problem.condition.mass_kg;
  const FcsSteadyState fcs =
      fcs_steady_state(gearing(clamp_pilot_inputs(u.inputs), sp.fcs_config), steady_sensors(a),
                       sp.fcs_config, u.elevator_rad, u.inputs.throttle_lever);
  point.state.fcs = fcs.state;
  point.pitch_error_degps = fcs.pitch_error_degps;
  return point;
}

// A3–A8 at rest, the pitch command loop at rest (its error in rad/s), and
// in a turn the coordination: no side force, so that the resultant lies in
// the plane of symmetry and the ball is centred.
Eigen::VectorXd steady_residual(const SteadyProblem& sp, const Eigen::VectorXd& z,
                                AircraftDerivative& derivative) {
  const SteadyPoint point = steady_point(sp, z);
  evaluate(sp.base.model, point.state, point.inputs, sp.base.scratch, derivative);
  const AirframeDerivatives& m = derivative.outputs.airframe;
  Eigen::VectorXd r(sp.size());
  r[0] = m.alpha_dot_radps;
  r[1] = m.tas_dot_mps2;
  r[2] = m.q_dot_radps2;
  r[3] = point.pitch_error_degps * kRadPerDeg;
  r[4] = m.beta_dot_radps;
  r[5] = m.p_dot_radps2;
  r[6] = m.r_dot_radps2;
  if (sp.turning()) {
    r[7] = m.aero_forces.side_N / (sp.base.condition.mass_kg * kGravity_mps2);
  }
  return r;
}

Eigen::VectorXd steady_residual(const SteadyProblem& sp, const Eigen::VectorXd& z) {
  AircraftDerivative derivative;
  return steady_residual(sp, z, derivative);
}

Eigen::MatrixXd steady_jacobian(const SteadyProblem& sp, const Eigen::VectorXd& z,
                                double relative_step) {
  Eigen::MatrixXd j(sp.size(), sp.size());
  for (int column = 0; column < sp.size(); ++column) {
    const double h = relative_step * sp.scale[column];
    Eigen::VectorXd plus = z;
    Eigen::VectorXd minus = z;
    plus[column] += h;
    minus[column] -= h;
    j.col(column) = (steady_residual(sp, plus) - steady_residual(sp, minus)) / (2.0 * h);
  }
  return j;
}

struct SteadyNewton {
  Eigen::VectorXd unknowns;
  Eigen::VectorXd residual;
  bool converged = false;
  int iterations = 0;
  std::vector<TrimIteration> history;
};

struct SteadyStep {
  Eigen::VectorXd unknowns;
  Eigen::VectorXd residual;
  double lambda = 1.0;
  bool accepted = false;
};

// As damped_step: the Newton step, halved until the residual falls (Armijo).
SteadyStep steady_damped_step(const SteadyProblem& sp, const Eigen::VectorXd& z,
                              const Eigen::VectorXd& r, const Eigen::MatrixXd& j) {
  const Eigen::VectorXd step = -j.colPivHouseholderQr().solve(r);
  SteadyStep search{z, r, 1.0, false};
  while (search.lambda >= kMinLineSearchStep) {
    search.unknowns = (z + search.lambda * step).cwiseMax(sp.lower).cwiseMin(sp.upper);
    search.residual = steady_residual(sp, search.unknowns);
    if (search.residual.norm() <= (1.0 - kArmijo * search.lambda) * r.norm()) {
      search.accepted = true;
      return search;
    }
    search.lambda *= 0.5;
  }
  return search;
}

double steady_step_norm(const SteadyProblem& sp, const Eigen::VectorXd& step) {
  return step.cwiseQuotient(sp.scale).norm();
}

SteadyNewton solve_steady(const SteadyProblem& sp, Eigen::VectorXd z, const TrimOptions& options) {
  constexpr int kWiderJacobian = 2;  // as solve_stage_one: see across table kinks
  constexpr double kWidening = 100.0;
  SteadyNewton result;
  Eigen::VectorXd r = steady_residual(sp, z);
  for (int it = 1; it <= options.max_iterations; ++it) {
    result.iterations = it;
    if (r.cwiseAbs().maxCoeff() < options.residual_tolerance) {
      result.converged = true;
      break;
    }
    double step = options.jacobian_step;
    SteadyStep search = steady_damped_step(sp, z, r, steady_jacobian(sp, z, step));
    for (int w = 0; w < kWiderJacobian && !search.accepted; ++w) {
      step *= kWidening;
      search = steady_damped_step(sp, z, r, steady_jacobian(sp, z, step));
    }
    result.history.push_back({it, rad_to_deg(search.unknowns[kAlpha]),
                              rad_to_deg(search.unknowns[kElevator]), search.unknowns[kThrottle],
                              search.residual.norm(), search.lambda});
    const double moved = steady_step_norm(sp, search.unknowns - z);
    z = search.unknowns;
    r = search.residual;
    if (!search.accepted || moved < options.step_tolerance) {
      result.converged = r.cwiseAbs().maxCoeff() < options.residual_tolerance;
      break;
    }
  }
  result.unknowns = z;
  result.residual = r;
  return result;
}

// The turn rate a load factor N normal to the flight path needs at climb
// angle γ: (V ψ̇ cos γ)² + (g cos γ)² = (N g)².
double turn_rate_for_load_factor(double n, double gamma_rad, double tas_mps) {
  const double cg = std::cos(gamma_rad);
  const double sign = n < 0.0 ? -1.0 : 1.0;
  return sign * kGravity_mps2 * std::sqrt(std::max(0.0, n * n - cg * cg)) / (tas_mps * cg);
}

constexpr double kMaxBank_rad = 85.0 * kRadPerDeg;
constexpr double kMaxSideslip_rad = 20.0 * kRadPerDeg;
constexpr double kMaxTurnRate_radps = 1.0;
constexpr double kMaxLoadFactor = 10.0;
constexpr double kMaxClimb_rad = 60.0 * kRadPerDeg;

SteadyProblem make_steady_problem(const Problem& problem, const FcsConfig& fcs_config) {
  const TrimCondition& c = problem.condition;
  SteadyProblem sp(problem);
  sp.fcs_config = fcs_config;
  sp.gamma_rad = c.gamma_rad;
  if (c.turn_load_factor) {
    sp.kind = SteadyKind::kTurnByRate;
    sp.turn_rate_radps =
        turn_rate_for_load_factor(*c.turn_load_factor, c.gamma_rad, problem.tas_mps);
  } else if (c.turn_rate_radps) {
    sp.kind = SteadyKind::kTurnByRate;
    sp.turn_rate_radps = *c.turn_rate_radps;
  } else if (c.bank_rad) {
    sp.kind = SteadyKind::kTurnByBank;
    sp.bank_rad = *c.bank_rad;
  } else if (c.sideslip_rad) {
    sp.kind = SteadyKind::kSideslip;
    sp.sideslip_rad = *c.sideslip_rad;
  }
  if (c.pullup_load_factor) {
    sp.pullup_q_radps = kGravity_mps2 * (*c.pullup_load_factor - 1.0) / problem.tas_mps;  // §2.4
  }
  const int n = sp.turning() ? 8 : 7;
  sp.lower.resize(n);
  sp.upper.resize(n);
  sp.scale.resize(n);
  sp.lower.head<3>() = problem.bounds.lower;
  sp.upper.head<3>() = problem.bounds.upper;
  sp.scale.head<3>() = Vector3(kUnknownScale[0], kUnknownScale[1], kUnknownScale[2]);
  sp.lower.segment<3>(kStickLon) = Vector3(kStickLonFullAft, -kStickLatLimit, -kPedalLimit);
  sp.upper.segment<3>(kStickLon) = Vector3(kStickLonFullForward, kStickLatLimit, kPedalLimit);
  sp.scale.segment<3>(kStickLon) = Vector3::Constant(0.01);
  const bool sideslip = sp.kind == SteadyKind::kSideslip;
  sp.lower[kLateral1] = sideslip ? -kMaxBank_rad : -kMaxSideslip_rad;
  sp.upper[kLateral1] = -sp.lower[kLateral1];
  sp.scale[kLateral1] = 0.01;
  if (sp.turning()) {
    const bool by_rate = sp.kind == SteadyKind::kTurnByRate;
    sp.upper[kLateral2] = by_rate ? kMaxBank_rad : kMaxTurnRate_radps;
    sp.lower[kLateral2] = -sp.upper[kLateral2];
    sp.scale[kLateral2] = by_rate ? 0.01 : 0.001;
  }
  return sp;
}

// The load factor normal to the path the guess must carry.
double required_load_factor(const SteadyProblem& sp) {
  const double v = sp.base.tas_mps;
  const double g_turn = sp.turn_rate_radps * v * std::cos(sp.gamma_rad) / kGravity_mps2;
  switch (sp.kind) {
    case SteadyKind::kTurnByRate:
      return std::hypot(g_turn, std::cos(sp.gamma_rad));
    case SteadyKind::kTurnByBank:
      return std::cos(sp.gamma_rad) / std::cos(sp.bank_rad);
    default:
      return std::cos(sp.gamma_rad) + sp.pullup_q_radps * v / kGravity_mps2;
  }
}

Eigen::VectorXd steady_guess(const SteadyProblem& sp, double alpha_rad) {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(sp.size());
  z[kAlpha] = alpha_rad;
  z[kThrottle] = 1.0;
  const double v = sp.base.tas_mps;
  if (sp.kind == SteadyKind::kTurnByRate) {
    z[kLateral2] = std::atan(sp.turn_rate_radps * v / kGravity_mps2);  // tan φ = V ψ̇ / g
  } else if (sp.kind == SteadyKind::kTurnByBank) {
    z[kLateral2] = kGravity_mps2 * std::tan(sp.bank_rad) / v;
  }
  AircraftDerivative derivative;
  steady_residual(sp, z, derivative);
  z[kThrottle] = throttle_for_thrust(sp.base, derivative.outputs.airframe.aero_forces.drag_N);
  return z;
}

bool pinned_at(const SteadyProblem& sp, const Eigen::VectorXd& z, int i) {
  return pinned(z[i], sp.lower[i], sp.upper[i]);
}

// Names the control at its stop, with the numbers; nullopt if none is.
std::optional<std::pair<TrimStatus, std::string>> control_at_stop(const SteadyProblem& sp,
                                                                  const SteadyNewton& newton) {
  const Eigen::VectorXd& z = newton.unknowns;
  const Eigen::VectorXd& r = newton.residual;
  if (pinned_at(sp, z, kStickLon)) {
    return std::pair{
        TrimStatus::kStickAtStop,
        fmt::format("the longitudinal stick is at its stop {:.3f} (range {:g} to {:g}): "
                    "the pitch loop is still {:.3g} deg/s from rest",
                    z[kStickLon], kStickLonFullAft, kStickLonFullForward, r[3] * kDegPerRad)};
  }
  if (pinned_at(sp, z, kStickLat)) {
    return std::pair{TrimStatus::kStickAtStop,
                     fmt::format("the lateral stick is at its stop {:.3f} (range ±{:g}): ṗ still "
                                 "{:.3g} rad/s², aileron {:.2f}°",
                                 z[kStickLat], kStickLatLimit, r[5],
                                 rad_to_deg(surfaces(steady_point(sp, z).state.fcs).aileron_rad))};
  }
  if (pinned_at(sp, z, kPedal)) {
    return std::pair{TrimStatus::kPedalAtStop,
                     fmt::format("the rudder pedal is at its stop {:.3f} (range ±{:g}): ṙ still "
                                 "{:.3g} rad/s², rudder {:.2f}°",
                                 z[kPedal], kPedalLimit, r[6],
                                 rad_to_deg(surfaces(steady_point(sp, z).state.fcs).rudder_rad))};
  }
  return std::nullopt;
}

// As diagnose_failure, for the general unknowns: thrust (lever), α, the
// stabilator, the sticks and pedal, the stall, else the residuals.
void diagnose_steady_failure(const SteadyProblem& sp, const SteadyNewton& newton,
                             TrimSummary& summary) {
  NewtonResult three;
  three.unknowns = newton.unknowns.head<3>();
  three.residual = Vector3(newton.residual[0], newton.residual[1], newton.residual[2]);
  three.iterations = newton.iterations;
  const Eigen::VectorXd& z = newton.unknowns;
  const bool lever = z[kThrottle] >= kMaxThrottle - 1e-9 && newton.residual[1] < 0.0;
  const bool table = pinned_at(sp, z, kAlpha) || pinned_at(sp, z, kElevator);
  if (!lever && !table) {
    if (auto stop = control_at_stop(sp, newton)) {
      summary.status = stop->first;
      summary.message = stop->second;
      return;
    }
  }
  if (lever) {
    AircraftDerivative derivative;
    steady_residual(sp, z, derivative);
    const double drag_N = derivative.outputs.airframe.aero_forces.drag_N;
    const double weight_along_path_N =
        sp.base.condition.mass_kg * kGravity_mps2 * std::sin(sp.gamma_rad);
    summary.status = TrimStatus::kInsufficientThrust;
    summary.message = fmt::format(
        "not enough thrust: the throttle lever is at its stop {:g}; drag {:.0f} N plus weight "
        "along the path {:.0f} N at α {:.2f}° exceeds maximum afterburner thrust {:.0f} N at "
        "Mach {:.3f}, {:g} ft (V̇ still {:.3g} m/s²)",
        kMaxThrottle, drag_N, weight_along_path_N, rad_to_deg(z[kAlpha]),
        thrust_N(sp.base, kMaxThrottle), sp.base.mach, sp.base.condition.altitude_ft,
        newton.residual[1]);
    return;
  }
  diagnose_failure(sp.base, three, summary);
  if (summary.status == TrimStatus::kNoConvergence) {
    summary.message += fmt::format(
        "; β̇ {:.3g} rad/s, ṗ {:.3g}, ṙ {:.3g} rad/s², pitch loop {:.3g} deg/s, stick_lon "
        "{:.4f}, stick_lat {:.4f}, pedal {:.4f}",
        newton.residual[4], newton.residual[5], newton.residual[6], newton.residual[3] * kDegPerRad,
        z[kStickLon], z[kStickLat], z[kPedal]);
  }
}

void fill_steady_summary(const SteadyProblem& sp, const SteadyNewton& newton,
                         TrimSummary& summary) {
  const SteadyPoint point = steady_point(sp, newton.unknowns);
  const SteadyUnknowns u = decode(sp, newton.unknowns);
  const Eigen::VectorXd& r = newton.residual;
  summary.iterations = newton.iterations;
  summary.history = newton.history;
  summary.alpha_dot_residual_radps = r[0];
  summary.tas_dot_residual_mps2 = r[1];
  summary.q_dot_residual_radps2 = r[2];
  summary.pitch_loop_residual_degps = r[3] * kDegPerRad;
  summary.beta_dot_residual_radps = r[4];
  summary.p_dot_residual_radps2 = r[5];
  summary.r_dot_residual_radps2 = r[6];
  summary.lateral_accel_residual_g = sp.turning() ? r[7] : 0.0;
  summary.state = point.state;
  summary.inputs = point.inputs;
  summary.turn_rate_radps = u.turn_rate_radps;
  summary.gamma_rad = sp.gamma_rad;
}

SteadyRates steady_rates(const SteadyProblem& sp, const TrimSummary& summary) {
  return {summary.turn_rate_radps, sp.pullup_q_radps, sp.base.tas_mps * std::sin(sp.gamma_rad)};
}

FcsConfig scheduled_fcs_config(const Problem& problem) {
  AircraftDerivative derivative;
  stage_one_residual(problem, Vector3(0.0, 0.0, 1.0), derivative);
  return derivative.outputs.fcs_config;
}

}  // namespace

// The requested motion is physical and within what the trim searches.
std::optional<InputErrorDetail> steady_out_of_range(const TrimCondition& c) {
  if (!(std::abs(c.gamma_rad) <= kMaxClimb_rad)) {
    return range_problem(
        "gamma_rad", c.gamma_rad, "-60 to 60 deg",
        fmt::format("climb angle {:g} deg is outside -60 to 60 deg", rad_to_deg(c.gamma_rad)));
  }
  if (c.turn_load_factor && !(std::abs(*c.turn_load_factor) > std::cos(c.gamma_rad) &&
                              std::abs(*c.turn_load_factor) <= kMaxLoadFactor)) {
    return range_problem(
        "turn_load_factor", *c.turn_load_factor,
        fmt::format("{:.4g} (exclusive) to {:g} g in magnitude (|N| > cos gamma)",
                    std::cos(c.gamma_rad), kMaxLoadFactor),
        fmt::format("turn load factor {:g} g is outside {:.4g} to {:g} g (|N| > cos γ)",
                    *c.turn_load_factor, std::cos(c.gamma_rad), kMaxLoadFactor));
  }
  if (c.turn_rate_radps && !(std::abs(*c.turn_rate_radps) <= kMaxTurnRate_radps)) {
    return range_problem("turn_rate_radps", *c.turn_rate_radps, "-57.3 to 57.3 deg/s (1 rad/s)",
                         fmt::format("turn rate {:g} deg/s is outside -57.3 to 57.3 deg/s",
                                     rad_to_deg(*c.turn_rate_radps)));
  }
  if (c.bank_rad && !(std::abs(*c.bank_rad) < kMaxBank_rad)) {
    return range_problem(
        "bank_rad", *c.bank_rad, "-85 to 85 deg (exclusive)",
        fmt::format("bank {:g} deg is outside -85 to 85 deg", rad_to_deg(*c.bank_rad)));
  }
  if (c.pullup_load_factor &&
      !(*c.pullup_load_factor >= -kMaxLoadFactor && *c.pullup_load_factor <= kMaxLoadFactor)) {
    return range_problem(
        "pullup_load_factor", *c.pullup_load_factor, "-10 to 10 g",
        fmt::format("pull-up load factor {:g} g is outside -10 to 10 g", *c.pullup_load_factor));
  }
  if (c.sideslip_rad && !(std::abs(*c.sideslip_rad) <= kMaxSideslip_rad)) {
    return range_problem(
        "sideslip_rad", *c.sideslip_rad, "-20 to 20 deg",
        fmt::format("sideslip {:g} deg is outside -20 to 20 deg", rad_to_deg(*c.sideslip_rad)));
  }
  return std::nullopt;
}

void require_one_motion(const TrimCondition& c) {
  const int turns = int{c.turn_load_factor.has_value()} + int{c.turn_rate_radps.has_value()} +
                    int{c.bank_rad.has_value()};
  const int motions =
      int{turns > 0} + int{c.pullup_load_factor.has_value()} + int{c.sideslip_rad.has_value()};
  if (turns > 1 || motions > 1 || (c.pullup_load_factor && c.gamma_rad != 0.0)) {
    throw InputError({.source = "trim",
                      .field = "turn / pull-up / sideslip",
                      .value = "",
                      .allowed = "at most one of turn load factor, turn rate or bank; or a pull-up "
                                 "(level, no climb angle); or a sideslip",
                      .problem = "more than one steady motion requested"});
  }
}

TrimSummary trim_steady(const Problem& problem, double cl_level, const TrimOptions& options,
                        TrimSummary summary) {
  const SteadyProblem sp = make_steady_problem(problem, scheduled_fcs_config(problem));
  const double cl_required = cl_level * required_load_factor(sp);
  const LiftScan lift = scan_lift(problem, cl_required);
  if (!lift.alpha_for_required_rad) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format(
        "required lift coefficient {:.3f} ({:.3f} g normal to the path) exceeds CLmax {:.3f} (at "
        "α {:.1f}°) at Mach {:.3f}, {:g} ft, {:g} kg",
        cl_required, required_load_factor(sp), lift.cl_max, rad_to_deg(lift.alpha_at_cl_max_rad),
        problem.mach, problem.condition.altitude_ft, problem.condition.mass_kg);
    return summary;
  }
  const SteadyNewton newton =
      solve_steady(sp, steady_guess(sp, *lift.alpha_for_required_rad), options);
  fill_steady_summary(sp, newton, summary);
  const SteadyRates rates = steady_rates(sp, summary);
  if (!newton.converged) {
    diagnose_steady_failure(sp, newton, summary);
    check_equilibrium(problem, summary, rates);
    return summary;
  }
  check_equilibrium(problem, summary, rates);
  summary.load_factor_g = path_load_factor_g(summary.outputs);
  if (newton.unknowns[kAlpha] > lift.alpha_at_cl_max_rad) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format("trim α {:.2f}° is beyond the stall (CLmax {:.3f} at α {:.1f}°)",
                                  rad_to_deg(newton.unknowns[kAlpha]), lift.cl_max,
                                  rad_to_deg(lift.alpha_at_cl_max_rad));
    return summary;
  }
  if (!settle_verdict(summary, options, newton.iterations)) {
    return summary;
  }
  return summary;
}

}  // namespace f111::trim_detail

namespace f111 {

AircraftState steady_rates(const TrimSummary& trim) {
  AircraftState rates = no_rates();
  rates.airframe.altitude_m = trim.state.airframe.tas_mps * std::sin(trim.gamma_rad);
  if (trim.condition.pullup_load_factor) {
    rates.airframe.theta_rad = trim.state.airframe.q_radps;
    rates.airframe.gammaw_rad = trim.state.airframe.q_radps;
  }
  return rates;
}

}  // namespace f111
