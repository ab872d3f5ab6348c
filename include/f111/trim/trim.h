#pragma once

// Trim for steady, wings-level flight (report §2.4), in two stages:
//   1. the flight dynamics: Newton–Raphson on (α, δe, lagged throttle x51)
//      with θ = α, q = 0, γ = 0 so that the right-hand sides of A3, A5 and
//      A7 vanish;
//   2. the control system: every FCS state at its equilibrium for neutral
//      stick at 1 g (series trim x23 carries the elevator, eq. C19) and the
//      throttle lever equal to its lagged value (C46).
// The result is a solver summary in the manner of Ceres: a converged flag,
// the iterations, the residual of each equation, the full state and
// controls, and brief and full reports.

#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/fcs/fcs_types.h"

namespace f111 {

// The report's trim prompts (Appendix E) bound the request.
struct TrimLimits {
  static constexpr double kMinMass_kg = 22600.0;
  static constexpr double kMaxMass_kg = 40800.0;
  static constexpr double kMaxMach = 2.5;
  static constexpr double kMinAltitude_ft = 10.0;
  static constexpr double kMaxAltitude_ft = 50000.0;
};

struct TrimCondition {
  double mass_kg = 30000.0;
  double altitude_ft = 400.0;
  // Exactly one of the two.
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double heading_rad = 0.0;  // ψ of the trimmed flight (= ψw unless sideslipping)

  // Steady motions beyond straight and level (docs/trim.md). With none set
  // (the defaults) the trim is today's wings-level one, bit for bit.
  // A steady coordinated turn, by at most one of: the load factor normal to
  // the flight path N (φ ≈ arccos(1/N) level), the turn rate ψ̇, or the bank.
  std::optional<double> turn_load_factor;
  std::optional<double> turn_rate_radps;
  std::optional<double> bank_rad;
  // A wings-level pull-up at the instant of level flight: q = g (N − 1) / V.
  std::optional<double> pullup_load_factor;
  // A steady climb (> 0) or descent: the air-path climb angle γ.
  double gamma_rad = 0.0;
  // A steady-heading sideslip: β held, bank, aileron and rudder found.
  std::optional<double> sideslip_rad;

  bool wings_level() const;  // none of the above: the original §2.4 trim
};

struct TrimOptions {
  int max_iterations = 40;
  // Convergence when every stage-one residual is below its tolerance:
  // α̇ and q̇ in rad/s and rad/s², V̇ in m/s².
  double residual_tolerance = 1e-10;
  double step_tolerance = 1e-12;  // on the scaled Newton step
  double jacobian_step = 1e-6;    // central differences, per unknown (scaled)
  // The whole FCS and engine derivative after stage two must be this small.
  double equilibrium_tolerance = 1e-8;

  bool IsValid(std::string* why) const;
};

enum class TrimStatus {
  kConverged,
  kOutOfRange,          // a requested condition outside the report's limits
  kInsufficientThrust,  // drag exceeds maximum afterburner thrust
  kLiftLimit,           // required lift beyond CLmax, or α beyond the table
  kElevatorLimit,       // pitching moment cannot be balanced by the stabilator
  kNoConvergence,
  kStickAtStop,  // a stick (longitudinal or lateral) at its stop
  kPedalAtStop,  // the rudder pedal at its stop
};

const char* to_string(TrimStatus status);

struct TrimIteration {
  int iteration = 0;
  double alpha_deg = 0.0;
  double elevator_deg = 0.0;
  double throttle = 0.0;
  double residual_norm = 0.0;
  double step_scale = 1.0;
};

struct TrimSummary {
  TrimStatus status = TrimStatus::kNoConvergence;
  std::string message;  // why, with the numbers involved
  bool converged() const { return status == TrimStatus::kConverged; }
  int iterations = 0;
  std::vector<TrimIteration> history;

  // Stage-one residuals (A3, A5, A7) and the largest derivative of any
  // state that should be at rest after stage two.
  double alpha_dot_residual_radps = 0.0;
  double tas_dot_residual_mps2 = 0.0;
  double q_dot_residual_radps2 = 0.0;
  double max_equilibrium_residual = 0.0;
  std::string max_equilibrium_residual_state;
  // The further equations of a general trim (zero for wings-level): β̇, ṗ,
  // ṙ, the pitch command loop at rest (deg/s), and the coordination (lateral
  // specific force, g).
  double beta_dot_residual_radps = 0.0;
  double p_dot_residual_radps2 = 0.0;
  double r_dot_residual_radps2 = 0.0;
  double pitch_loop_residual_degps = 0.0;
  double lateral_accel_residual_g = 0.0;

  // The steady motion found: ψ̇ (turns), γ, and the load factor normal to the
  // flight path (A33 / g; the report's body-axis x13 is outputs.airframe).
  double turn_rate_radps = 0.0;
  double gamma_rad = 0.0;
  double load_factor_g = 0.0;

  TrimCondition condition;
  double sweep_deg = 0.0;
  double weapons_drag_index = 0.0;
  std::string database_variant;

  AircraftState state;
  PilotInputs inputs;
  AircraftOutputs outputs;  // at the trimmed state

  double max_residual() const;
  std::string BriefReport() const;  // the report's Appendix E trim block
  // The same in the console units of §UNITS: mass lb, speed kn, thrust lbf,
  // positions nmi (SI: identical to BriefReport()).
  std::string BriefReport(UnitSystem units) const;
  std::string FullReport() const;
};

// The report's flight-condition block (Appendix E) in the chosen units; SI is
// aircraft's flight_condition_block. British: thrust lbf, velocity kn, Xe and
// Ye nmi (altitude ft and angles deg in both).
std::string flight_condition_block(const AircraftState& state, const PilotInputs& inputs,
                                   const AircraftOutputs& outputs, UnitSystem units);

// The load factor normal to the flight path, g: the air-path z acceleration
// of A33 with thrust, positive up (1 in level flight, 1/cos φ in a level turn).
double path_load_factor_g(const AircraftOutputs& outputs);

// The first bound of the request that `condition` breaks with the wing at
// `sweep_deg` (the report's prompts, TrimLimits, and the steady-motion
// limits), or none: field is the TrimCondition member ("sweep_deg" for
// the wing), value its value in that member's unit, allowed the range, and
// problem the message trim() reports with kOutOfRange. A NaN is out of
// every range. Lets a host refuse bad input before trimming, with the
// trim's own limits (the Python binding raises InputError from it).
std::optional<InputErrorDetail> trim_condition_out_of_range(const TrimCondition& condition,
                                                            double sweep_deg);

// The rates the trimmed motion keeps by design, for linearize()'s
// steady_rates: a climb's altitude rate V sin γ, a pull-up's θ̇ = γ̇w = q;
// every other rate zero.
AircraftState steady_rates(const TrimSummary& trim);

// Trims `model` at `condition`. Never throws for a condition that cannot be
// trimmed: the summary says why. Throws InputError only for options that
// are not valid or a condition missing its speed.
TrimSummary trim(const AircraftModel& model, const TrimCondition& condition,
                 const TrimOptions& options = {});

}  // namespace f111
