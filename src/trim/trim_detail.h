#pragma once

// What trim.cc (the entry point and the wings-level stage-one solve) and
// steady_trim.cc (the steady turns, pull-ups, climbs and sideslips) share:
// the stage-one problem and its unknowns' scales and bounds, the lift scan,
// the throttle for a thrust, the failure diagnosis, stage two's equilibrium
// check and the verdict after it. Private to src/trim.

#include <Eigen/Dense>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/trim/trim.h"

namespace f111::trim_detail {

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

struct LiftScan {
  double cl_max = -std::numeric_limits<double>::infinity();
  double alpha_at_cl_max_rad = 0.0;
  std::optional<double> alpha_for_required_rad;
};

struct NewtonResult {
  Vector3 unknowns;
  Vector3 residual;
  bool converged = false;
  int iterations = 0;
  std::vector<TrimIteration> history;
};

// The rates a steady motion keeps: heading in a turn, altitude in a climb,
// pitch attitude and climb angle through a pull-up. Zero: straight and level.
struct SteadyRates {
  double heading_radps = 0.0;
  double pitch_radps = 0.0;
  double climb_mps = 0.0;
};

// Defined in trim.cc: the stage-one pieces the steady trim reuses, and
// stage two with its verdict.
bool settle_verdict(TrimSummary& summary, const TrimOptions& options, int iterations);
Vector3 stage_one_residual(const Problem& problem, const Vector3& unknowns,
                           AircraftDerivative& derivative);
Vector3 stage_one_residual(const Problem& problem, const Vector3& unknowns);
InputErrorDetail range_problem(std::string field, double value, std::string allowed,
                               std::string message);
LiftScan scan_lift(const Problem& problem, double cl_required);
double thrust_N(const Problem& problem, double throttle);
double throttle_for_thrust(const Problem& problem, double required_N);
bool pinned(double value, double lower, double upper);
void diagnose_failure(const Problem& problem, const NewtonResult& newton, TrimSummary& summary);
void check_equilibrium(const Problem& problem, TrimSummary& summary,
                       const SteadyRates& steady = {});

// Defined in steady_trim.cc: the steady motion's checks and its trim, for
// trim().
std::optional<InputErrorDetail> steady_out_of_range(const TrimCondition& c);
void require_one_motion(const TrimCondition& c);
TrimSummary trim_steady(const Problem& problem, double cl_level, const TrimOptions& options,
                        TrimSummary summary);

}  // namespace f111::trim_detail
