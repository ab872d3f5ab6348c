#pragma once

// Helpers shared by the FCS tests: packing FcsState into vectors, a
// fixed-step RK4 integrator, numerical linearisation of fcs_derivatives
// about an operating point, and the frequency response of the result.

#include <Eigen/Dense>
#include <complex>
#include <functional>

#include "f111/fcs/fcs_config.h"
#include "f111/fcs/fcs_dynamics.h"
#include "f111/fcs/fcs_types.h"

namespace f111::test {

inline Eigen::VectorXd to_vector(const FcsState& state) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(kFcsStateCount));
  for (std::size_t i = 0; i < kFcsStateCount; ++i) {
    v(static_cast<Eigen::Index>(i)) = state.*kFcsStateFields[i].member;
  }
  return v;
}

inline FcsState to_state(const Eigen::VectorXd& v) {
  FcsState state;
  for (std::size_t i = 0; i < kFcsStateCount; ++i) {
    state.*kFcsStateFields[i].member = v(static_cast<Eigen::Index>(i));
  }
  return state;
}

// The FCS alone, inputs and sensors held over the step.
struct FcsOperatingPoint {
  FcsState state;
  PilotInputs inputs;
  FcsSensors sensors;
  FcsConfig config;
};

inline Eigen::VectorXd fcs_rate(const Eigen::VectorXd& x, const FcsOperatingPoint& op) {
  return to_vector(fcs_derivatives(to_state(x), op.inputs, op.sensors, op.config));
}

// Classical fourth-order Runge-Kutta for any x' = f(x).
template <typename Derivative>
Eigen::VectorXd rk4_step(const Derivative& f, const Eigen::VectorXd& x, double dt) {
  const Eigen::VectorXd k1 = f(x);
  const Eigen::VectorXd k2 = f(x + 0.5 * dt * k1);
  const Eigen::VectorXd k3 = f(x + 0.5 * dt * k2);
  const Eigen::VectorXd k4 = f(x + dt * k3);
  return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Integrates the FCS from op.state for `duration` seconds.
inline FcsState simulate_fcs(const FcsOperatingPoint& op, double duration, double dt) {
  Eigen::VectorXd x = to_vector(op.state);
  const auto f = [&op](const Eigen::VectorXd& xi) { return fcs_rate(xi, op); };
  const int steps = static_cast<int>(duration / dt + 0.5);
  for (int i = 0; i < steps; ++i) {
    x = rk4_step(f, x, dt);
  }
  return to_state(x);
}

// One scalar input (a pilot input or a sensor) perturbed by delta.
using InputPerturbation = std::function<void(PilotInputs&, FcsSensors&, double delta)>;
// One scalar output read from the signals (and, for surfaces, the state).
using OutputReading = std::function<double(const FcsSignals&, const FcsState&)>;

struct LinearModel {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::RowVectorXd c;
  double d = 0.0;
};

// Central differences about the operating point. The FCS is linear in its
// states, so the state step is large (exact up to rounding); inputs use a
// small step because gearing and sensor geometry are nonlinear.
inline LinearModel linearise(const FcsOperatingPoint& op, const InputPerturbation& input,
                             const OutputReading& output) {
  constexpr double kStateStep = 1.0;
  constexpr double kInputStep = 1e-4;
  const auto n = static_cast<Eigen::Index>(kFcsStateCount);
  const Eigen::VectorXd x0 = to_vector(op.state);
  LinearModel model{Eigen::MatrixXd(n, n), Eigen::VectorXd(n), Eigen::RowVectorXd(n), 0.0};
  const auto read = [&](const Eigen::VectorXd& x, const PilotInputs& u, const FcsSensors& s) {
    const FcsState state = to_state(x);
    return output(fcs_signals(state, u, s, op.config), state);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd plus = x0;
    Eigen::VectorXd minus = x0;
    plus(j) += kStateStep;
    minus(j) -= kStateStep;
    model.a.col(j) = (fcs_rate(plus, op) - fcs_rate(minus, op)) / (2.0 * kStateStep);
    model.c(j) = (read(plus, op.inputs, op.sensors) - read(minus, op.inputs, op.sensors)) /
                 (2.0 * kStateStep);
  }
  FcsOperatingPoint up = op;
  FcsOperatingPoint down = op;
  input(up.inputs, up.sensors, kInputStep);
  input(down.inputs, down.sensors, -kInputStep);
  model.b = (fcs_rate(x0, up) - fcs_rate(x0, down)) / (2.0 * kInputStep);
  model.d =
      (read(x0, up.inputs, up.sensors) - read(x0, down.inputs, down.sensors)) / (2.0 * kInputStep);
  return model;
}

// H(jw) = C (jw I - A)^-1 B + D.
inline std::complex<double> frequency_response(const LinearModel& m, double omega_radps) {
  const auto n = m.a.rows();
  const std::complex<double> s(0.0, omega_radps);
  const Eigen::MatrixXcd shifted =
      s * Eigen::MatrixXcd::Identity(n, n) - m.a.cast<std::complex<double>>();
  const Eigen::VectorXcd solved = shifted.partialPivLu().solve(m.b.cast<std::complex<double>>());
  return (m.c.cast<std::complex<double>>() * solved)(0) + m.d;
}

}  // namespace f111::test
