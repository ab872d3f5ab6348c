#include "f111/trim/trim.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "f111/airframe/aero_build_up.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/pilot_inputs.h"
#include "trim_detail.h"

namespace f111::trim_detail {
namespace {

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

Bounds unknown_bounds(const AircraftModel& model) {
  const TableRange alpha = model.database().alpha_range_deg();
  const TableRange elevator = model.database().elevator_range_deg();
  Bounds b;
  b.lower = {deg_to_rad(alpha.min), deg_to_rad(elevator.min), kMinThrottle};
  b.upper = {deg_to_rad(alpha.max), deg_to_rad(elevator.max), kMaxThrottle};
  return b;
}

}  // namespace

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

// Stage two: every state's derivative at the assembled equilibrium, less
// the rate the steady motion is meant to have.
void check_equilibrium(const Problem& problem, TrimSummary& summary, const SteadyRates& steady) {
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

}  // namespace f111::trim_detail

namespace f111 {

double path_load_factor_g(const AircraftOutputs& outputs) {
  return outputs.airframe.air_path_accelerations.azw_mps2 / kGravity_mps2;
}

std::optional<InputErrorDetail> trim_condition_out_of_range(const TrimCondition& condition,
                                                            double sweep_deg) {
  using namespace trim_detail;
  // The atmosphere's range first: the Mach number of a true airspeed needs it.
  if (!altitude_in_range_ft(condition.altitude_ft)) return altitude_problem(condition.altitude_ft);
  const double mach =
      condition.mach ? *condition.mach
                     : mach_number(standard_atmosphere(condition.altitude_ft), *condition.tas_mps);
  if (auto problem = out_of_range(condition, sweep_deg, mach)) return problem;
  return steady_out_of_range(condition);
}

TrimSummary trim(const AircraftModel& model, const TrimCondition& condition,
                 const TrimOptions& options) {
  using namespace trim_detail;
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
