#include "f111/trim/trim.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "f111/aircraft/flight_report.h"
#include "f111/aircraft/linearize.h"
#include "f111/airframe/aero_build_up.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/gearing.h"
#include "f111/fcs/pilot_inputs.h"

namespace f111 {
namespace {

// The verdict once stage two has run: converged, or the state it left
// moving (checked after both stages of every trim). False when it failed.
bool settle_verdict(TrimSummary& summary, const TrimOptions& options, int iterations) {
  if (summary.max_equilibrium_residual > options.equilibrium_tolerance) {
    summary.status = TrimStatus::kNoConvergence;
    summary.message =
        fmt::format("stage two left state {} moving at {:.3e} per second (tolerance {:.1e})",
                    summary.max_equilibrium_residual_state, summary.max_equilibrium_residual,
                    options.equilibrium_tolerance);
    return false;
  }
  summary.status = TrimStatus::kConverged;
  summary.message = fmt::format("converged in {} iterations", iterations);
  return true;
}

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Stage-one unknowns, scaled so that one unit of each matters about as
// much: α and δe in units of 0.01 rad, the lagged throttle in lever units.
constexpr std::array<double, 3> kUnknownScale = {0.01, 0.01, 1.0};

constexpr double kMinThrottle = 1.0;
constexpr double kMaxThrottle = 15.0;
constexpr double kMinLineSearchStep = 1.0 / 256.0;
constexpr double kArmijo = 1e-4;

struct Bounds {
  Vector3 lower;
  Vector3 upper;
};

struct Problem {
  Problem(const AircraftModel& m, const TrimCondition& c) : model(m), condition(c) {}
  const AircraftModel& model;
  TrimCondition condition;
  double tas_mps = 0.0;
  double mach = 0.0;
  double altitude_m = 0.0;
  Bounds bounds;
  double alpha_at_cl_max_rad = 0.0;  // the stall with the elevator neutral
  mutable AircraftScratch scratch;
};

AircraftState trim_state(const Problem& problem, const Vector3& unknowns) {
  AircraftState state;
  AirframeState& a = state.airframe;
  a.alpha_rad = unknowns[0];
  a.theta_rad = unknowns[0];  // θ = α: γ = 0 (§2.4)
  a.tas_mps = problem.tas_mps;
  a.psi_rad = problem.condition.heading_rad;
  a.psiw_rad = problem.condition.heading_rad;
  a.altitude_m = problem.altitude_m;
  a.ze_m = -problem.altitude_m;
  a.mass_kg = problem.condition.mass_kg;
  state.fcs = fcs_trim_state(unknowns[1], unknowns[2]);
  return state;
}

PilotInputs trim_inputs(const Vector3& unknowns) {
  PilotInputs inputs;
  inputs.throttle_lever = unknowns[2];  // C46 at rest: u1 = x51
  return inputs;
}

Vector3 stage_one_residual(const Problem& problem, const Vector3& unknowns,
                           AircraftDerivative& derivative) {
  evaluate(problem.model, trim_state(problem, unknowns), trim_inputs(unknowns), problem.scratch,
           derivative);
  const AirframeDerivatives& motion = derivative.outputs.airframe;
  return {motion.alpha_dot_radps, motion.tas_dot_mps2, motion.q_dot_radps2};  // A3, A5, A7
}

Vector3 stage_one_residual(const Problem& problem, const Vector3& unknowns) {
  AircraftDerivative derivative;
  return stage_one_residual(problem, unknowns, derivative);
}

Vector3 clamp_to_bounds(const Vector3& z, const Bounds& bounds) {
  return z.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
}

Matrix3 jacobian(const Problem& problem, const Vector3& z, const TrimOptions& options) {
  Matrix3 j;
  for (int column = 0; column < 3; ++column) {
    const double h = options.jacobian_step * kUnknownScale[column];
    Vector3 plus = z;
    Vector3 minus = z;
    plus[column] += h;
    minus[column] -= h;
    j.col(column) =
        (stage_one_residual(problem, plus) - stage_one_residual(problem, minus)) / (2.0 * h);
  }
  return j;
}

bool residual_small(const Vector3& r, const TrimOptions& options) {
  return r.cwiseAbs().maxCoeff() < options.residual_tolerance;
}

double scaled_norm(const Vector3& step) {
  return std::sqrt(std::pow(step[0] / kUnknownScale[0], 2) +
                   std::pow(step[1] / kUnknownScale[1], 2) +
                   std::pow(step[2] / kUnknownScale[2], 2));
}

// A bound of trim()'s range broken: the message trim() reports with
// kOutOfRange in problem, the value in the field's own unit.
InputErrorDetail range_problem(std::string field, double value, std::string allowed,
                               std::string message) {
  return {.source = "trim",
          .field = std::move(field),
          .value = fmt::format("{:g}", value),
          .allowed = std::move(allowed),
          .problem = std::move(message)};
}

InputErrorDetail altitude_problem(double altitude_ft) {
  using L = TrimLimits;
  return range_problem("altitude_ft", altitude_ft,
                       fmt::format("{:g} to {:g} ft", L::kMinAltitude_ft, L::kMaxAltitude_ft),
                       fmt::format("altitude {:g} ft is outside {:g} to {:g} ft", altitude_ft,
                                   L::kMinAltitude_ft, L::kMaxAltitude_ft));
}

std::optional<InputErrorDetail> out_of_range(const TrimCondition& c, double sweep_deg,
                                             double mach) {
  using L = TrimLimits;
  if (!(c.mass_kg >= L::kMinMass_kg && c.mass_kg <= L::kMaxMass_kg)) {
    return range_problem("mass_kg", c.mass_kg,
                         fmt::format("{:g} to {:g} kg", L::kMinMass_kg, L::kMaxMass_kg),
                         fmt::format("mass {:g} kg is outside {:g} to {:g} kg", c.mass_kg,
                                     L::kMinMass_kg, L::kMaxMass_kg));
  }
  if (!(c.altitude_ft >= L::kMinAltitude_ft && c.altitude_ft <= L::kMaxAltitude_ft)) {
    return altitude_problem(c.altitude_ft);
  }
  if (!(mach > 0.0 && mach <= L::kMaxMach)) {
    const std::string message = fmt::format("Mach {:g} is outside 0 to {:g}", mach, L::kMaxMach);
    if (c.tas_mps) {
      return range_problem(
          "tas_mps", *c.tas_mps,
          fmt::format("a true airspeed of Mach 0 to {:g} at this altitude", L::kMaxMach), message);
    }
    return range_problem("mach", mach, fmt::format("0 (exclusive) to {:g}", L::kMaxMach), message);
  }
  if (!(sweep_deg >= 16.0 && sweep_deg <= 72.5)) {
    return range_problem("sweep_deg", sweep_deg, "16 to 72.5 deg",
                         fmt::format("sweep {:g} deg is outside 16 to 72.5 deg", sweep_deg));
  }
  return std::nullopt;
}

// Lift coefficient of the sliced database at α with the elevator neutral.
double lift_coefficient(const Problem& problem, double alpha_rad) {
  FlightCondition condition;
  condition.altitude_m = problem.altitude_m;
  condition.mach = problem.mach;
  condition.alpha_rad = alpha_rad;
  AeroCoefficients aero;
  problem.model.database().evaluate(condition, aero, problem.scratch.lookup);
  return aero.lift;
}

struct LiftScan {
  double cl_max = -std::numeric_limits<double>::infinity();
  double alpha_at_cl_max_rad = 0.0;
  std::optional<double> alpha_for_required_rad;
};

// Walks α up the table to find where the required lift is first reached
// (the initial guess) and the largest lift available below the stall.
LiftScan scan_lift(const Problem& problem, double cl_required) {
  LiftScan scan;
  constexpr int kSamples = 140;
  const double lo = problem.bounds.lower[0];
  const double hi = problem.bounds.upper[0];
  double previous_alpha = lo;
  double previous_cl = lift_coefficient(problem, lo);
  for (int i = 1; i <= kSamples; ++i) {
    const double alpha = lo + (hi - lo) * i / kSamples;
    const double cl = lift_coefficient(problem, alpha);
    if (cl > scan.cl_max) {
      scan.cl_max = cl;
      scan.alpha_at_cl_max_rad = alpha;
    }
    if (!scan.alpha_for_required_rad && previous_cl <= cl_required && cl >= cl_required) {
      const double t = (cl_required - previous_cl) / (cl - previous_cl);
      scan.alpha_for_required_rad = previous_alpha + t * (alpha - previous_alpha);
    }
    previous_alpha = alpha;
    previous_cl = cl;
  }
  return scan;
}

double thrust_N(const Problem& problem, double throttle) {
  return problem.model.database()
      .propulsion(problem.altitude_m, problem.mach, throttle, problem.scratch.lookup)
      .thrust_N;
}

// The throttle whose thrust first meets `required_N` (dry range first).
double throttle_for_thrust(const Problem& problem, double required_N) {
  constexpr int kSamples = 140;
  double previous = kMinThrottle;
  double previous_thrust = thrust_N(problem, previous);
  if (previous_thrust >= required_N) {
    return kMinThrottle;
  }
  for (int i = 1; i <= kSamples; ++i) {
    const double throttle = kMinThrottle + (kMaxThrottle - kMinThrottle) * i / kSamples;
    const double thrust = thrust_N(problem, throttle);
    if (thrust >= required_N) {
      return previous +
             (throttle - previous) * (required_N - previous_thrust) / (thrust - previous_thrust);
    }
    previous = throttle;
    previous_thrust = thrust;
  }
  return kMaxThrottle;
}

struct NewtonResult {
  Vector3 unknowns;
  Vector3 residual;
  bool converged = false;
  int iterations = 0;
  std::vector<TrimIteration> history;
};

// One damped Newton step: the full step, halved until the residual falls
// enough (Armijo) or the step is too small to matter.
struct LineSearch {
  Vector3 unknowns;
  Vector3 residual;
  double lambda = 1.0;
  bool accepted = false;
};

LineSearch damped_step(const Problem& problem, const Vector3& z, const Vector3& r,
                       const Matrix3& j) {
  const Vector3 step = -j.colPivHouseholderQr().solve(r);
  LineSearch search{z, r, 1.0, false};
  while (search.lambda >= kMinLineSearchStep) {
    search.unknowns = clamp_to_bounds(z + search.lambda * step, problem.bounds);
    search.residual = stage_one_residual(problem, search.unknowns);
    if (search.residual.norm() <= (1.0 - kArmijo * search.lambda) * r.norm()) {
      search.accepted = true;
      return search;
    }
    search.lambda *= 0.5;
  }
  return search;
}

NewtonResult solve_stage_one(const Problem& problem, Vector3 z, const TrimOptions& options) {
  // The tables are multilinear, so the residual has kinks at breakpoints;
  // when the local Jacobian leads nowhere, a wider difference step sees
  // across the kink. kWiderJacobian steps of x100 are tried.
  constexpr int kWiderJacobian = 2;
  constexpr double kWidening = 100.0;
  NewtonResult result;
  Vector3 r = stage_one_residual(problem, z);
  for (int it = 1; it <= options.max_iterations; ++it) {
    result.iterations = it;
    if (residual_small(r, options)) {
      result.converged = true;
      break;
    }
    TrimOptions widened = options;
    LineSearch search = damped_step(problem, z, r, jacobian(problem, z, widened));
    for (int w = 0; w < kWiderJacobian && !search.accepted; ++w) {
      widened.jacobian_step *= kWidening;
      search = damped_step(problem, z, r, jacobian(problem, z, widened));
    }
    result.history.push_back({it, rad_to_deg(search.unknowns[0]), rad_to_deg(search.unknowns[1]),
                              search.unknowns[2], search.residual.norm(), search.lambda});
    const double moved = scaled_norm(search.unknowns - z);
    z = search.unknowns;
    r = search.residual;
    if (!search.accepted || moved < options.step_tolerance) {
      result.converged = residual_small(r, options);
      break;
    }
  }
  result.unknowns = z;
  result.residual = r;
  return result;
}

bool pinned(double value, double lower, double upper) {
  constexpr double kEdge = 1e-9;
  return value <= lower + kEdge || value >= upper - kEdge;
}

// Names the physical reason a stage-one solve stopped short.
void diagnose_failure(const Problem& problem, const NewtonResult& newton, TrimSummary& summary) {
  const Vector3& z = newton.unknowns;
  AircraftDerivative derivative;
  stage_one_residual(problem, z, derivative);
  const double drag_N = derivative.outputs.airframe.aero_forces.drag_N;
  if (z[2] >= kMaxThrottle - 1e-9 && newton.residual[1] < 0.0) {
    summary.status = TrimStatus::kInsufficientThrust;
    summary.message = fmt::format(
        "not enough thrust: drag {:.0f} N at α {:.2f}° exceeds maximum afterburner thrust "
        "{:.0f} N at Mach {:.3f}, {:g} ft",
        drag_N, rad_to_deg(z[0]), thrust_N(problem, kMaxThrottle), problem.mach,
        problem.condition.altitude_ft);
    return;
  }
  if (pinned(z[0], problem.bounds.lower[0], problem.bounds.upper[0])) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format(
        "α would leave the table ({:.1f}° to {:.1f}°): the trim stopped at α {:.2f}°",
        rad_to_deg(problem.bounds.lower[0]), rad_to_deg(problem.bounds.upper[0]), rad_to_deg(z[0]));
    return;
  }
  if (pinned(z[1], problem.bounds.lower[1], problem.bounds.upper[1])) {
    summary.status = TrimStatus::kElevatorLimit;
    summary.message = fmt::format(
        "the stabilator cannot balance the pitching moment: elevator pinned at {:.2f}° "
        "(range {:.1f}° to {:.1f}°), q̇ residual {:.3g} rad/s²",
        rad_to_deg(z[1]), rad_to_deg(problem.bounds.lower[1]), rad_to_deg(problem.bounds.upper[1]),
        newton.residual[2]);
    return;
  }
  // Stuck at the stall: the tail load needed to trim there takes away the
  // last of the lift, so the weight cannot be carried (the trimmed CLmax is
  // below the untrimmed one that the initial scan checked).
  constexpr double kNearStall_rad = 1.0 * kRadPerDeg;
  if (z[0] > problem.alpha_at_cl_max_rad - kNearStall_rad) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format(
        "the weight needs more lift than the trimmed aircraft has at the stall: the solve stopped "
        "at α {:.2f}° (CLmax at α {:.1f}°) with δe {:.2f}°, lift coefficient {:.3f}, still "
        "{:.3g} m/s² and {:.3g} rad/s² from equilibrium",
        rad_to_deg(z[0]), rad_to_deg(problem.alpha_at_cl_max_rad), rad_to_deg(z[1]),
        derivative.outputs.aero.lift, newton.residual[1], newton.residual[0]);
    return;
  }
  summary.status = TrimStatus::kNoConvergence;
  summary.message = fmt::format(
      "Newton–Raphson did not converge in {} iterations: residuals α̇ {:.3g} rad/s, V̇ {:.3g} "
      "m/s², q̇ {:.3g} rad/s² at α {:.3f}°, δe {:.3f}°, throttle {:.3f}",
      newton.iterations, newton.residual[0], newton.residual[1], newton.residual[2],
      rad_to_deg(z[0]), rad_to_deg(z[1]), z[2]);
}

// The rates a steady motion keeps: heading in a turn, altitude in a climb,
// pitch attitude and climb angle through a pull-up. Zero: straight and level.
struct SteadyRates {
  double heading_radps = 0.0;
  double pitch_radps = 0.0;
  double climb_mps = 0.0;
};

// Stage two: every state's derivative at the assembled equilibrium, less
// the rate the steady motion is meant to have.
void check_equilibrium(const Problem& problem, TrimSummary& summary,
                       const SteadyRates& steady = {}) {
  AircraftDerivative derivative;
  evaluate(problem.model, summary.state, summary.inputs, problem.scratch, derivative);
  summary.outputs = derivative.outputs;
  const AirframeState& a = derivative.rates.airframe;
  struct Named {
    const char* name;
    double value;
  };
  // Positions, heading and mass move in steady flight; everything else rests.
  const Named airframe_rates[] = {{"alpha", a.alpha_rad},
                                  {"beta", a.beta_rad},
                                  {"tas", a.tas_mps},
                                  {"p", a.p_radps},
                                  {"q", a.q_radps},
                                  {"r", a.r_radps},
                                  {"phi", a.phi_rad},
                                  {"theta", a.theta_rad - steady.pitch_radps},
                                  {"psi", a.psi_rad - steady.heading_radps},
                                  {"phiw", a.phiw_rad},
                                  {"gammaw", a.gammaw_rad - steady.pitch_radps},
                                  {"psiw", a.psiw_rad - steady.heading_radps},
                                  {"altitude", a.altitude_m - steady.climb_mps}};
  summary.max_equilibrium_residual = 0.0;
  for (const Named& n : airframe_rates) {
    if (std::abs(n.value) > summary.max_equilibrium_residual) {
      summary.max_equilibrium_residual = std::abs(n.value);
      summary.max_equilibrium_residual_state = n.name;
    }
  }
  for (const FcsStateField& field : kFcsStateFields) {
    const double value = std::abs(derivative.rates.fcs.*field.member);
    if (value > summary.max_equilibrium_residual) {
      summary.max_equilibrium_residual = value;
      summary.max_equilibrium_residual_state = std::string(field.name);
    }
  }
}

Bounds unknown_bounds(const AircraftModel& model) {
  const TableRange alpha = model.database().alpha_range_deg();
  const TableRange elevator = model.database().elevator_range_deg();
  Bounds b;
  b.lower = {deg_to_rad(alpha.min), deg_to_rad(elevator.min), kMinThrottle};
  b.upper = {deg_to_rad(alpha.max), deg_to_rad(elevator.max), kMaxThrottle};
  return b;
}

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

}  // namespace

const char* to_string(TrimStatus status) {
  switch (status) {
    case TrimStatus::kConverged:
      return "converged";
    case TrimStatus::kOutOfRange:
      return "out of range";
    case TrimStatus::kInsufficientThrust:
      return "insufficient thrust";
    case TrimStatus::kLiftLimit:
      return "lift limit";
    case TrimStatus::kElevatorLimit:
      return "elevator limit";
    case TrimStatus::kNoConvergence:
      return "no convergence";
    case TrimStatus::kStickAtStop:
      return "stick limit";
    case TrimStatus::kPedalAtStop:
      return "pedal limit";
  }
  return "unknown";
}

bool TrimCondition::wings_level() const {
  return !turn_load_factor && !turn_rate_radps && !bank_rad && !pullup_load_factor &&
         gamma_rad == 0.0 && !sideslip_rad;
}

double path_load_factor_g(const AircraftOutputs& outputs) {
  return outputs.airframe.air_path_accelerations.azw_mps2 / kGravity_mps2;
}

bool TrimOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* text) {
    if (why != nullptr) {
      *why = text;
    }
    return false;
  };
  if (max_iterations < 1) {
    return fail("max_iterations must be at least 1");
  }
  if (!(residual_tolerance > 0.0)) {
    return fail("residual_tolerance must be positive");
  }
  if (!(step_tolerance > 0.0)) {
    return fail("step_tolerance must be positive");
  }
  if (!(jacobian_step > 0.0 && jacobian_step < 1e-2)) {
    return fail("jacobian_step must be in (0, 0.01)");
  }
  if (!(equilibrium_tolerance > 0.0)) {
    return fail("equilibrium_tolerance must be positive");
  }
  return true;
}

double TrimSummary::max_residual() const {
  return std::max({std::abs(alpha_dot_residual_radps), std::abs(tas_dot_residual_mps2),
                   std::abs(q_dot_residual_radps2), max_equilibrium_residual,
                   std::abs(beta_dot_residual_radps), std::abs(p_dot_residual_radps2),
                   std::abs(r_dot_residual_radps2), std::abs(pitch_loop_residual_degps),
                   std::abs(lateral_accel_residual_g)});
}

namespace {

// The steady motion and lateral controls of a general trim (none for the
// wings-level one, whose report stays the report's Appendix E block).
std::string steady_motion_block(const TrimSummary& s) {
  if (s.condition.wings_level()) {
    return "";
  }
  return fmt::format(
             "  Turn rate (deg/s) {:9.4f}  Climb angle (deg) {:8.3f}  Load factor (g) {:7.4f}\n",
             rad_to_deg(s.turn_rate_radps), rad_to_deg(s.gamma_rad), s.load_factor_g) +
         fmt::format("  Lateral Stick      : {:10.5f}    Aileron (deg)  : {:10.5f}\n",
                     s.inputs.stick_lat, rad_to_deg(s.outputs.surfaces.aileron_rad)) +
         fmt::format("  Pedal              : {:10.5f}    Rudder (deg)   : {:10.5f}\n",
                     s.inputs.pedal, rad_to_deg(s.outputs.surfaces.rudder_rad));
}

}  // namespace

std::string TrimSummary::BriefReport() const {
  if (!converged()) {
    return fmt::format("Trim failed ({}): {}\n", to_string(status), message);
  }
  return fmt::format("Trim: mass {:g} kg, sweep {:g} deg, Mach {:.4f} ({:.2f} m/s), {:g} ft\n",
                     condition.mass_kg, sweep_deg, outputs.mach, state.airframe.tas_mps,
                     condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs) + steady_motion_block(*this);
}

std::string TrimSummary::BriefReport(UnitSystem units) const {
  if (units == UnitSystem::kSI || !converged()) {
    return BriefReport();
  }
  return fmt::format("Trim: mass {:.0f} lb, sweep {:g} deg, Mach {:.4f} ({:.2f} kn), {:g} ft\n",
                     kg_to_lb(condition.mass_kg), sweep_deg, outputs.mach,
                     mps_to_kn(state.airframe.tas_mps), condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs, units) + steady_motion_block(*this);
}

std::string flight_condition_block(const AircraftState& state, const PilotInputs& inputs,
                                   const AircraftOutputs& outputs, UnitSystem units) {
  if (units == UnitSystem::kSI) {
    return flight_condition_block(state, inputs, outputs);
  }
  // The SI block's layout with §UNITS' British units: lbf, kn, nmi.
  const AirframeState& a = state.airframe;
  std::string out;
  out += fmt::format("  Longitudinal Stick : {:10.5f}    Elevator (deg) : {:10.5f}\n",
                     inputs.stick_lon, rad_to_deg(outputs.surfaces.elevator_rad));
  out += fmt::format("  Thrust Lever       : {:10.5f}    Thrust (lbf)   : {:10.3f}\n",
                     inputs.throttle_lever, N_to_lbf(outputs.propulsion.thrust_N));
  out += fmt::format("  Alpha (deg) {:10.5f}   Beta (deg)  {:10.5f}   Vel (kn)  {:10.3f}\n",
                     rad_to_deg(a.alpha_rad), rad_to_deg(a.beta_rad), mps_to_kn(a.tas_mps));
  out += fmt::format("  p (r/s)     {:10.5f}   q (r/s)     {:10.5f}   r (r/s)   {:10.5f}\n",
                     a.p_radps, a.q_radps, a.r_radps);
  out += fmt::format("  Phi (deg)   {:10.3f}   Theta (deg) {:10.3f}   Psi (deg) {:10.3f}\n",
                     rad_to_deg(a.phi_rad), rad_to_deg(a.theta_rad), rad_to_deg(a.psi_rad));
  out += fmt::format("  Xe (nmi)    {:10.4f}   Ye (nmi)    {:10.4f}   Alt (ft)  {:10.1f}\n",
                     m_to_nmi(a.xe_m), m_to_nmi(a.ye_m), m_to_ft(a.altitude_m));
  return out;
}

std::string TrimSummary::FullReport() const {
  std::string out = BriefReport();
  out += fmt::format("Database {}, drag index {:g}, status {}, {} iterations\n", database_variant,
                     weapons_drag_index, to_string(status), iterations);
  for (const TrimIteration& it : history) {
    out += fmt::format(
        "  iter {:2d}: alpha {:9.5f} deg  elevator {:9.5f} deg  throttle {:8.5f}  |r| {:.3e}  "
        "step {:.4g}\n",
        it.iteration, it.alpha_deg, it.elevator_deg, it.throttle, it.residual_norm, it.step_scale);
  }
  out += fmt::format(
      "Residuals: alpha_dot {:.3e} rad/s, tas_dot {:.3e} m/s^2, q_dot {:.3e} rad/s^2; "
      "largest state derivative after stage two {:.3e} ({})\n",
      alpha_dot_residual_radps, tas_dot_residual_mps2, q_dot_residual_radps2,
      max_equilibrium_residual, max_equilibrium_residual_state);
  if (!condition.wings_level()) {
    out += fmt::format(
        "Steady-motion residuals: beta_dot {:.3e} rad/s, p_dot {:.3e}, r_dot {:.3e} rad/s^2, "
        "pitch loop {:.3e} deg/s, side force {:.3e} g\n",
        beta_dot_residual_radps, p_dot_residual_radps2, r_dot_residual_radps2,
        pitch_loop_residual_degps, lateral_accel_residual_g);
  }
  if (converged()) {
    out += fmt::format(
        "Dynamic pressure {:.1f} Pa, CL {:.5f}, normal acceleration {:.5f} g, fuel flow {:.0f} "
        "lb/h, series trim x23 {:.6f}, elevator actuator x24 {:.6f}\n",
        outputs.dynamic_pressure_Pa, outputs.aero.lift, outputs.airframe.normal_accel_g,
        outputs.propulsion.fuel_flow_lbph, state.fcs.x23, state.fcs.x24);
  }
  return out;
}

std::optional<InputErrorDetail> trim_condition_out_of_range(const TrimCondition& condition,
                                                            double sweep_deg) {
  // The atmosphere's range first: the Mach number of a true airspeed needs it.
  if (!altitude_in_range_ft(condition.altitude_ft)) return altitude_problem(condition.altitude_ft);
  const double mach =
      condition.mach ? *condition.mach
                     : mach_number(standard_atmosphere(condition.altitude_ft), *condition.tas_mps);
  if (auto problem = out_of_range(condition, sweep_deg, mach)) return problem;
  return steady_out_of_range(condition);
}

AircraftState steady_rates(const TrimSummary& trim) {
  AircraftState rates = no_rates();
  rates.airframe.altitude_m = trim.state.airframe.tas_mps * std::sin(trim.gamma_rad);
  if (trim.condition.pullup_load_factor) {
    rates.airframe.theta_rad = trim.state.airframe.q_radps;
    rates.airframe.gammaw_rad = trim.state.airframe.q_radps;
  }
  return rates;
}

TrimSummary trim(const AircraftModel& model, const TrimCondition& condition,
                 const TrimOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) {
    throw InputError({.source = "trim options",
                      .field = "TrimOptions",
                      .value = "",
                      .allowed = "see TrimOptions::IsValid",
                      .problem = why});
  }
  if (condition.mach.has_value() == condition.tas_mps.has_value()) {
    throw InputError({.source = "trim",
                      .field = "mach / tas_mps",
                      .value = "",
                      .allowed = "exactly one of Mach number or true airspeed",
                      .problem = "the trim speed is missing or given twice"});
  }
  require_one_motion(condition);
  TrimSummary summary;
  summary.condition = condition;
  summary.sweep_deg = model.config().sweep_deg;
  summary.weapons_drag_index = model.config().weapons_drag_index;
  summary.database_variant = model.full_database().variant();

  if (std::optional<InputErrorDetail> problem =
          trim_condition_out_of_range(condition, summary.sweep_deg)) {
    summary.status = TrimStatus::kOutOfRange;
    summary.message = std::move(problem->problem);
    return summary;
  }
  const AtmosphereSample air = standard_atmosphere(condition.altitude_ft);
  const double mach = condition.mach ? *condition.mach : mach_number(air, *condition.tas_mps);

  Problem problem(model, condition);
  problem.mach = mach;
  problem.tas_mps = true_airspeed_mps(air, mach);
  problem.altitude_m = ft_to_m(condition.altitude_ft);
  problem.bounds = unknown_bounds(model);

  // Initial guess: the α that gives the weight's lift with δe = 0, and the
  // throttle whose thrust meets the drag there.
  const double qbar_Pa = dynamic_pressure_Pa(air, mach);
  const double cl_required =
      condition.mass_kg * kGravity_mps2 / (qbar_Pa * model.config().geometry.wing_area_m2);
  if (!condition.wings_level()) {
    return trim_steady(problem, cl_required, options, std::move(summary));
  }
  const LiftScan lift = scan_lift(problem, cl_required);
  problem.alpha_at_cl_max_rad = lift.alpha_at_cl_max_rad;
  if (!lift.alpha_for_required_rad) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format(
        "required lift coefficient {:.3f} exceeds CLmax {:.3f} (at α {:.1f}°) at Mach {:.3f}, "
        "{:g} ft, {:g} kg",
        cl_required, lift.cl_max, rad_to_deg(lift.alpha_at_cl_max_rad), mach, condition.altitude_ft,
        condition.mass_kg);
    return summary;
  }
  Vector3 guess{*lift.alpha_for_required_rad, 0.0, 1.0};
  {
    AircraftDerivative derivative;
    stage_one_residual(problem, guess, derivative);
    const double drag_N = derivative.outputs.airframe.aero_forces.drag_N;
    if (!std::isfinite(drag_N)) {
      // Only the stores term can overflow: Cdw = 1e-4 Idw (Appendix D).
      summary.status = TrimStatus::kInsufficientThrust;
      summary.message = fmt::format(
          "the drag at the first guess (α {:.2f}°) is not finite: the weapons drag index "
          "Idw = {:g} gives Cdw = {:g}; no thrust balances it",
          rad_to_deg(guess[0]), model.config().weapons_drag_index,
          kWeaponsDragPerIndex * model.config().weapons_drag_index);
      return summary;
    }
    guess[2] = throttle_for_thrust(problem, drag_N);
  }

  const NewtonResult newton = solve_stage_one(problem, guess, options);
  summary.iterations = newton.iterations;
  summary.history = newton.history;
  summary.alpha_dot_residual_radps = newton.residual[0];
  summary.tas_dot_residual_mps2 = newton.residual[1];
  summary.q_dot_residual_radps2 = newton.residual[2];
  summary.state = trim_state(problem, newton.unknowns);
  summary.inputs = trim_inputs(newton.unknowns);
  if (!newton.converged) {
    diagnose_failure(problem, newton, summary);
    check_equilibrium(problem, summary);
    return summary;
  }
  if (newton.unknowns[0] > lift.alpha_at_cl_max_rad) {
    summary.status = TrimStatus::kLiftLimit;
    summary.message = fmt::format("trim α {:.2f}° is beyond the stall (CLmax {:.3f} at α {:.1f}°)",
                                  rad_to_deg(newton.unknowns[0]), lift.cl_max,
                                  rad_to_deg(lift.alpha_at_cl_max_rad));
    check_equilibrium(problem, summary);
    return summary;
  }

  check_equilibrium(problem, summary);
  if (!settle_verdict(summary, options, newton.iterations)) {
    return summary;
  }
  summary.load_factor_g = path_load_factor_g(summary.outputs);
  return summary;
}

}  // namespace f111
