#pragma once

#include <array>

// The climb-angle controller's stick filter (eq. 17): the second-order
// low-pass ωn² / (s² + 2ζωn s + ωn²), a Butterworth with ωn = 2π rad/s and
// ζ = 1/√2. The report runs it as the 60 Hz difference equation eq. 18; here
// it is discretised exactly for a zero-order-hold input at whatever step the
// caller uses, which at 1/60 s gives eq. 18's coefficients
// (1.8522, -0.8623, 0.005217, 0.004966) to their printed digits.

namespace f111 {

inline constexpr double kClimbAngleFilterNaturalFrequency_radps = 6.283185307179586;  // 2π
inline constexpr double kClimbAngleFilterDamping = 0.7071067811865476;                // 1/√2

// y(k) = a1 y(k-1) - a2 y(k-2) + b1 u(k-1) + b2 u(k-2), the form of eq. 18
// (the report prints -a2 as "-0.8623").
struct SecondOrderDifferenceCoefficients {
  double a1 = 0.0;
  double a2 = 0.0;
  double b1 = 0.0;
  double b2 = 0.0;
};

// The exact zero-order-hold discretisation of ωn²/(s² + 2ζωn s + ωn²) at
// step dt_s. Throws InputError unless ωn > 0, 0 < ζ < 1 and dt_s > 0.
SecondOrderDifferenceCoefficients zoh_second_order_coefficients(double natural_frequency_radps,
                                                                double damping, double dt_s);

// The filter as a two-state system (output and its rate) advanced exactly
// over each step with the input held: x(k+1) = Φ x(k) + Γ u(k), y(k) = x0(k).
// Its output sequence is eq. 18's, and a change of step length between
// calls is handled exactly because the state is physical.
class SecondOrderLowPass {
 public:
  // Throws InputError unless ωn > 0 and 0 < ζ < 1.
  SecondOrderLowPass(double natural_frequency_radps, double damping);

  // The output for the current instant (it depends on past inputs only, as
  // in eq. 18), then the state advanced over dt_s with `input` held.
  double step(double input, double dt_s);

  // At rest at `output` (rate zero), as after a long constant input.
  void reset(double output = 0.0);

  double output() const { return state_[0]; }

 private:
  void update_transition(double dt_s);

  double natural_frequency_radps_;
  double damping_;
  std::array<double, 2> state_ = {0.0, 0.0};          // y, dy/dt
  double transition_dt_s_ = 0.0;                      // step the matrices below are for
  std::array<double, 4> phi_ = {1.0, 0.0, 0.0, 1.0};  // row-major Φ
  std::array<double, 2> gamma_ = {0.0, 0.0};
};

}  // namespace f111
