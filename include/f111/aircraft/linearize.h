#pragma once

// Numerical linearisation of the full model about an equilibrium, and the
// classical modes of the result. Like Drake's Linearize(), it refuses a
// state that is not an equilibrium rather than return a meaningless model.

#include <Eigen/Core>
#include <array>
#include <complex>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"

namespace f111 {

struct LinearizeOptions {
  // Largest |dx/dt| allowed among the states that must rest in steady flight.
  double equilibrium_tolerance = 1e-6;
  // Central-difference perturbation of each state and input.
  double perturbation = 1e-6;
  bool IsValid(std::string* why) const;
};

// x' = A x + B u about the equilibrium. The states are the packed aircraft
// states less those that do not feed back in still air over a flat Earth
// (the four horizontal positions, Ze, both headings) and the mass; the
// inputs are stick_lon, stick_lat, pedal and throttle_lever.
//
// y = C x + D u are the outputs engineers read (output_names): an_g, the
// load factor normal to the flight path (A33 / g); alpha_rad, beta_rad,
// q_radps, p_radps, r_radps, tas_mps, altitude_m.
struct LinearModel {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
  Eigen::MatrixXd c;
  Eigen::MatrixXd d;
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
  std::vector<std::string> output_names;
};

// Throws ComputationError, naming the state and its rate, when `state` is
// not an equilibrium of the model with `inputs` held.
LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options = {});

// The same about a steady motion that is not an equilibrium of every state:
// `steady_rates` (field by field, see no_rates()) are the rates the reference
// keeps by design, e.g. a climb's altitude rate or a pull-up's θ̇, which the
// equilibrium check subtracts.
LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options,
                      const AircraftState& steady_rates);

// Every rate zero (AircraftState{} is not: its lagged throttle is 1).
AircraftState no_rates();

// The state sets a linear model is printed in: the full model (FCS and
// engine states, pilot inputs), or the bare airframe with the surfaces and
// lagged throttle as inputs: all rigid-body states, or its longitudinal
// (α, V, q, θ, h) or lateral (β, p, r, φ) block.
enum class StateSet { kFull, kRigidBody, kLongitudinal, kLateral };
const char* to_string(StateSet set);

// The model restricted to `set`. The bare sets hold the FCS and engine
// states frozen; their inputs are the surfaces (rad) and the lagged
// throttle, the columns of the full A at the actuator states.
LinearModel select_states(const LinearModel& full, StateSet set);

struct Mode {
  std::complex<double> eigenvalue;
  double natural_frequency_radps = 0.0;
  double damping_ratio = 0.0;  // 1 for a stable real root, negative if unstable
  bool found = false;
  // |φ/β| of the mode's eigenvector (set for the Dutch roll when the model
  // has both states): MIL-F-8785C 3.3.1.1 raises the ζω minimum with it.
  double roll_to_sideslip_ratio = 0.0;
};

// The classical modes of a linear model, picked out by modal participation
// (|v_ki w_ik|, right times left eigenvectors): short period (α, q), Dutch
// roll (β, r), roll (p, real), spiral (φ, real) and phugoid (V, θ).
struct AircraftModes {
  Mode short_period;
  Mode dutch_roll;
  Mode roll;
  Mode phugoid;
  Mode spiral;
  std::vector<std::complex<double>> eigenvalues;
};

AircraftModes identify_modes(const LinearModel& linear);

// A mode as engineers tabulate it; period_s is 0 for a real root, and
// time_to_half_or_double_s is ln 2 / |Re λ| (to half if stable).
struct ModeSummary {
  std::string name;  // short_period, phugoid, dutch_roll, roll, spiral
  bool found = false;
  std::complex<double> eigenvalue;
  double natural_frequency_radps = 0.0;
  double damping_ratio = 0.0;
  double period_s = 0.0;
  double time_to_half_or_double_s = 0.0;
};
std::vector<ModeSummary> summarize_modes(const AircraftModes& modes);

// MIL-F-8785C (1980) flight phase categories: A (non-terminal, rapid
// manoeuvring, precision tracking), B (gradual: climb, cruise), C
// (terminal: take-off, approach, landing). The aircraft is Class IV.
enum class FlightPhaseCategory { kA, kB, kC };
// "A", "B" or "C".
const char* to_string(FlightPhaseCategory category);

// One flying-quality criterion: the value, its level (1..3, or 4 when worse
// than Level 3, 0 when the mode is absent) and the table it comes from.
struct FlyingQualityCheck {
  std::string criterion;  // e.g. "short_period_damping"
  double value = 0.0;
  std::string unit;
  int level = 0;
  std::string level1_limits;
  std::string source;
};

struct FlyingQualities {
  FlightPhaseCategory category = FlightPhaseCategory::kA;
  double n_alpha_g_per_rad = 0.0;  // steady load factor per α (∂an/∂α)
  double cap_per_g_s2 = 0.0;       // control anticipation parameter ωsp² / (n/α)
  std::vector<FlyingQualityCheck> checks;
};

// A level's interval of one criterion; a side the specification leaves
// open is infinite.
struct LevelBand {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};
// [category A, B, C][level 1, 2, 3].
using LevelTable = std::array<std::array<LevelBand, 3>, 3>;

// The MIL-F-8785C limits the assessment applies, as data
// (data/handling/mil_f_8785c_class_iv.json cites each cell's source;
// docs/flying_qualities.md). The Dutch roll's bands hold ζ, ζω and ωn minima.
struct FlyingQualityLimits {
  LevelTable cap;
  LevelTable short_period_frequency;
  LevelTable short_period_damping;
  std::array<double, 2> phugoid_damping_min{};  // Levels 1 and 2
  double phugoid_time_to_double_min_s = 0.0;    // Level 3
  LevelTable dutch_roll_damping;
  LevelTable dutch_roll_zeta_omega;
  LevelTable dutch_roll_frequency;
  // Above ωn²|φ/β| = threshold the ζω minimum of level L rises by
  // slope[L] (ωn²|φ/β| − threshold) (MIL-F-8785C 3.3.1.1).
  double dutch_roll_phi_beta_threshold = 0.0;
  std::array<double, 3> dutch_roll_phi_beta_slope{};
  LevelTable roll_time_constant;
  LevelTable spiral_time_to_double;
};

// Reads the limits from a f111sim-tables/1 file of 0-D tables, one per cell,
// named <criterion>_<min|max>_cat<A|B|C>_level<1|2|3> (a cell without a
// table is open). Throws InputError naming the file and table for an
// unknown table, a table with axes, or a missing scalar.
FlyingQualityLimits load_flying_quality_limits(const std::filesystem::path& file);

// data_dir / "handling" / "mil_f_8785c_class_iv.json".
std::filesystem::path flying_quality_limits_file(const std::filesystem::path& data_dir);

// The Class IV levels of the short period (CAP and ωsp, §3.2.2.1.1 with
// Figures 1–3; damping, Table IV), phugoid (§3.2.1.2), Dutch roll (Table VI,
// with the ωn²|φ/β| rule), roll time constant and spiral (Table VIII).
FlyingQualities assess_flying_qualities(const AircraftModes& modes, double n_alpha_g_per_rad,
                                        FlightPhaseCategory category,
                                        const FlyingQualityLimits& limits);

// The bare airframe: the rigid-body block of the model with every FCS and
// engine state frozen (surfaces held), and without the air-path attitude
// states, which duplicate the body ones kinematically. Its modes are the
// aircraft's classical modes with the controls fixed.
LinearModel bare_airframe(const LinearModel& full);

// The closed-loop eigenvalue with the largest real part among those that
// are not neutral (|λ| > neutral_tolerance): the aircraft with its FCS is
// stable when this is negative.
std::complex<double> least_stable_eigenvalue(const LinearModel& linear,
                                             double neutral_tolerance = 1e-6);

}  // namespace f111
