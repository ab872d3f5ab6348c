#pragma once

// Numerical linearisation of the full model about an equilibrium, and the
// classical modes of the result. Like Drake's Linearize(), it refuses a
// state that is not an equilibrium rather than return a meaningless model.

#include <Eigen/Core>
#include <complex>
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
struct LinearModel {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
};

// Throws ComputationError, naming the state and its rate, when `state` is
// not an equilibrium of the model with `inputs` held.
LinearModel linearize(const AircraftModel& model, const AircraftState& state,
                      const PilotInputs& inputs, const LinearizeOptions& options = {});

struct Mode {
  std::complex<double> eigenvalue;
  double natural_frequency_radps = 0.0;
  double damping_ratio = 0.0;  // 1 for a stable real root, negative if unstable
  bool found = false;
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
