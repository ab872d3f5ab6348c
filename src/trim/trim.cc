#include "f111/trim/trim.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "f111/aircraft/flight_report.h"
#include "f111/common/error.h"
#include "f111/common/units.h"

namespace f111 {
namespace {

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

std::optional<std::string> out_of_range(const TrimCondition& c, double sweep_deg, double mach) {
  using L = TrimLimits;
  if (!(c.mass_kg >= L::kMinMass_kg && c.mass_kg <= L::kMaxMass_kg)) {
    return fmt::format("mass {:g} kg is outside {:g} to {:g} kg", c.mass_kg, L::kMinMass_kg,
                       L::kMaxMass_kg);
  }
  if (!(c.altitude_ft >= L::kMinAltitude_ft && c.altitude_ft <= L::kMaxAltitude_ft)) {
    return fmt::format("altitude {:g} ft is outside {:g} to {:g} ft", c.altitude_ft,
                       L::kMinAltitude_ft, L::kMaxAltitude_ft);
  }
  if (!(mach > 0.0 && mach <= L::kMaxMach)) {
    return fmt::format("Mach {:g} is outside 0 to {:g}", mach, L::kMaxMach);
  }
  if (!(sweep_deg >= 16.0 && sweep_deg <= 72.5)) {
    return fmt::format("sweep {:g} deg is outside 16 to 72.5 deg", sweep_deg);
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

// Stage two: every state's derivative at the assembled equilibrium.
void check_equilibrium(const Problem& problem, TrimSummary& summary) {
  AircraftDerivative derivative;
  evaluate(problem.model, summary.state, summary.inputs, problem.scratch, derivative);
  summary.outputs = derivative.outputs;
  const AirframeState& a = derivative.rates.airframe;
  struct Named {
    const char* name;
    double value;
  };
  // Positions, heading and mass move in steady flight; everything else rests.
  const Named airframe_rates[] = {
      {"alpha", a.alpha_rad},    {"beta", a.beta_rad},     {"tas", a.tas_mps},
      {"p", a.p_radps},          {"q", a.q_radps},         {"r", a.r_radps},
      {"phi", a.phi_rad},        {"theta", a.theta_rad},   {"psi", a.psi_rad},
      {"phiw", a.phiw_rad},      {"gammaw", a.gammaw_rad}, {"psiw", a.psiw_rad},
      {"altitude", a.altitude_m}};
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
  }
  return "unknown";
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
                   std::abs(q_dot_residual_radps2), max_equilibrium_residual});
}

std::string TrimSummary::BriefReport() const {
  if (!converged()) {
    return fmt::format("Trim failed ({}): {}\n", to_string(status), message);
  }
  return fmt::format("Trim: mass {:g} kg, sweep {:g} deg, Mach {:.4f} ({:.2f} m/s), {:g} ft\n",
                     condition.mass_kg, sweep_deg, outputs.mach, state.airframe.tas_mps,
                     condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs);
}

std::string TrimSummary::BriefReport(UnitSystem units) const {
  if (units == UnitSystem::kSI || !converged()) {
    return BriefReport();
  }
  return fmt::format("Trim: mass {:.0f} lb, sweep {:g} deg, Mach {:.4f} ({:.2f} kn), {:g} ft\n",
                     kg_to_lb(condition.mass_kg), sweep_deg, outputs.mach,
                     mps_to_kn(state.airframe.tas_mps), condition.altitude_ft) +
         flight_condition_block(state, inputs, outputs, units);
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
  if (converged()) {
    out += fmt::format(
        "Dynamic pressure {:.1f} Pa, CL {:.5f}, normal acceleration {:.5f} g, fuel flow {:.0f} "
        "lb/h, series trim x23 {:.6f}, elevator actuator x24 {:.6f}\n",
        outputs.dynamic_pressure_Pa, outputs.aero.lift, outputs.airframe.normal_accel_g,
        outputs.propulsion.fuel_flow_lbph, state.fcs.x23, state.fcs.x24);
  }
  return out;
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
  TrimSummary summary;
  summary.condition = condition;
  summary.sweep_deg = model.config().sweep_deg;
  summary.weapons_drag_index = model.config().weapons_drag_index;
  summary.database_variant = model.full_database().variant();

  if (!altitude_in_range_ft(condition.altitude_ft)) {
    summary.status = TrimStatus::kOutOfRange;
    summary.message =
        fmt::format("altitude {:g} ft is outside {:g} to {:g} ft", condition.altitude_ft,
                    TrimLimits::kMinAltitude_ft, TrimLimits::kMaxAltitude_ft);
    return summary;
  }
  const AtmosphereSample air = standard_atmosphere(condition.altitude_ft);
  const double mach = condition.mach ? *condition.mach : mach_number(air, *condition.tas_mps);
  if (auto problem_text = out_of_range(condition, summary.sweep_deg, mach)) {
    summary.status = TrimStatus::kOutOfRange;
    summary.message = *problem_text;
    return summary;
  }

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
    guess[2] = throttle_for_thrust(problem, derivative.outputs.airframe.aero_forces.drag_N);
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
  if (summary.max_equilibrium_residual > options.equilibrium_tolerance) {
    summary.status = TrimStatus::kNoConvergence;
    summary.message =
        fmt::format("stage two left state {} moving at {:.3e} per second (tolerance {:.1e})",
                    summary.max_equilibrium_residual_state, summary.max_equilibrium_residual,
                    options.equilibrium_tolerance);
    return summary;
  }
  summary.status = TrimStatus::kConverged;
  summary.message = fmt::format("converged in {} iterations", newton.iterations);
  return summary;
}

}  // namespace f111
