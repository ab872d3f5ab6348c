#pragma once

// Classical fourth-order Runge–Kutta, the report's integrator (§2.2, 60 Hz).
// Controls are held constant over the step; `derivative(x)` must be a pure
// function of the state, and `add_scaled(x, h, dx)` must return x + h dx.

namespace f111 {

// RK4's combination x + dt/6 k1 + dt/3 k2 + dt/3 k3 + dt/6 k4 by four
// add_scaled calls, summed in this order.
template <class State, class AddScaled>
State rk4_combination(const State& x, double dt_s, const State& k1, const State& k2,
                      const State& k3, const State& k4, AddScaled&& add_scaled) {
  State next = add_scaled(x, dt_s / 6.0, k1);
  next = add_scaled(next, dt_s / 3.0, k2);
  next = add_scaled(next, dt_s / 3.0, k3);
  return add_scaled(next, dt_s / 6.0, k4);
}

// The step with its combination by `combine(x, dt_s, k1, k2, k3, k4)`, for
// a state type that forms it in one pass: it must return rk4_combination's
// value exactly.
template <class State, class Derivative, class AddScaled, class Combine>
State rk4_step(const State& x, double dt_s, Derivative&& derivative, AddScaled&& add_scaled,
               Combine&& combine) {
  const State k1 = derivative(x);
  const State k2 = derivative(add_scaled(x, 0.5 * dt_s, k1));
  const State k3 = derivative(add_scaled(x, 0.5 * dt_s, k2));
  const State k4 = derivative(add_scaled(x, dt_s, k3));
  return combine(x, dt_s, k1, k2, k3, k4);
}

template <class State, class Derivative, class AddScaled>
State rk4_step(const State& x, double dt_s, Derivative&& derivative, AddScaled&& add_scaled) {
  return rk4_step(
      x, dt_s, derivative, add_scaled,
      [&](const State& x0, double h, const State& k1, const State& k2, const State& k3,
          const State& k4) { return rk4_combination(x0, h, k1, k2, k3, k4, add_scaled); });
}

// The same with a derivative that also depends on time, derivative(t, x):
// the stages are taken at t, t + dt/2 (twice) and t + dt, and the state
// arithmetic is exactly that of rk4_step.
template <class State, class Derivative, class AddScaled>
State rk4_step_in_time(double t_s, const State& x, double dt_s, Derivative&& derivative,
                       AddScaled&& add_scaled) {
  const double t_mid_s = t_s + 0.5 * dt_s;
  const State k1 = derivative(t_s, x);
  const State k2 = derivative(t_mid_s, add_scaled(x, 0.5 * dt_s, k1));
  const State k3 = derivative(t_mid_s, add_scaled(x, 0.5 * dt_s, k2));
  const State k4 = derivative(t_s + dt_s, add_scaled(x, dt_s, k3));
  return rk4_combination(x, dt_s, k1, k2, k3, k4, add_scaled);
}

}  // namespace f111
