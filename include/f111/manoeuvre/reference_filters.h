#pragma once

// The filters that smooth the manoeuvre generators' preliminary references
// (report §4): continuous forms discretised at whatever step the caller
// uses, in the way that reproduces the report's printed 60 Hz difference
// equations.
//
// First order, ω/(s + ω) (eqs. 22, 26): pole matched with the current
// input, y(k) = a y(k-1) + (1 - a) u(k), a = exp(-ω T). At 60 Hz this is
// eq. 23 (ω = 0.5: 0.9917, 0.0083) and eq. 27 (ω = 2: 0.9672, 0.0328).
//
// Critically damped second order, ωn²/(s + ωn)² (eqs. 29, 33, 37, 42): the
// matched pole-zero form, y(k) = 2p y(k-1) - p² y(k-2) + b [u(k-1) + u(k-2)],
// p = exp(-ωn T), b = (1 - p)²/2 (the poles exact, the zero at infinity
// mapped to z = -1, unit DC gain). At 60 Hz and ωn = 1.5 this is eqs. 30 and
// 34: 1.9506, 0.9512, 0.0003048. The zero-order-hold discretisation would
// give the same poles but b1 = 0.0003073, b2 = 0.0003023, which the report
// does not print (docs/manoeuvres.md).

#include <array>

#include "f111/control/second_order_filter.h"

namespace f111 {

// Eq. 22: V_ref = Ṽ_ref / (2 s + 1).
inline constexpr double kSpeedReferenceCorner_radps = 0.5;
// Eq. 26: α_ref = 2 / (s + 2) α̃_ref.
inline constexpr double kAlphaReferenceCorner_radps = 2.0;
// Eqs. 29, 33: the bank and heading reference filters, ωn = 1.5 rad/s.
inline constexpr double kTurnReferenceNaturalFrequency_radps = 1.5;

// A reference value and its rate of change.
struct ReferenceSample {
  double value = 0.0;
  double rate = 0.0;
};

// y(k) = a y(k-1) + b u(k).
struct FirstOrderCoefficients {
  double a = 0.0;
  double b = 0.0;
};

// Throws InputError unless corner_radps > 0 and dt_s > 0 (both finite).
FirstOrderCoefficients first_order_lag_coefficients(double corner_radps, double dt_s);

// The matched pole-zero coefficients of ωn²/(s + ωn)² in the form of
// eq. 30 (a1 = 2p, a2 = p², b1 = b2). Throws InputError unless ωn > 0 and
// dt_s > 0.
SecondOrderDifferenceCoefficients critically_damped_coefficients(double natural_frequency_radps,
                                                                 double dt_s);

// ω/(s + ω) in the form of eqs. 23 and 27.
class FirstOrderLag {
 public:
  // Throws InputError unless corner_radps > 0.
  explicit FirstOrderLag(double corner_radps);

  // Takes the input at the current instant and returns the output there.
  double step(double input, double dt_s);
  // At rest at `output`.
  void reset(double output);

  double output() const { return output_; }
  // dy/dt of the continuous filter for the last input, ω (u - y).
  double rate() const { return corner_radps_ * (input_ - output_); }

 private:
  double corner_radps_;
  double output_ = 0.0;
  double input_ = 0.0;
};

// ωn²/(s + ωn)² in the form of eqs. 30 and 34, held as a two-state system
// x(k+1) = Φ x(k) + Γ u(k), y(k) = x0(k), with Φ = exp(A T) exact for the
// double pole and Γ chosen for the matched zero. Between steps the state is
// kept as the output and a rate estimate that is exactly zero at rest (the
// matched zero biases x1 by a constant times y), so that it survives a
// change of ωn or of the step: eq. 42's segments change ωn in flight.
class CriticallyDampedFilter {
 public:
  // Throws InputError unless ωn > 0.
  explicit CriticallyDampedFilter(double natural_frequency_radps);

  // The output at the current instant (it depends on past inputs only, as
  // in eq. 30) with its rate estimate, then the state advanced over dt_s
  // with `input`.
  ReferenceSample step(double input, double dt_s);
  // At rest at `output`.
  void reset(double output);
  // A new ωn from the next step on; the output and its history are kept.
  // Throws InputError unless ωn > 0.
  void set_natural_frequency(double natural_frequency_radps);

  // The output the next step() returns, and its rate estimate: within
  // 0.1 % of the continuous filter's dy/dt for steps and ramps at 60 Hz
  // (tested).
  double output() const { return output_; }
  double rate() const { return rate_; }
  double natural_frequency_radps() const { return natural_frequency_radps_; }

 private:
  void update_matrices(double dt_s);

  double natural_frequency_radps_;
  double output_ = 0.0;
  double rate_ = 0.0;
  double matrices_dt_s_ = 0.0;  // the step Φ and Γ are for (0: stale)
  std::array<double, 4> phi_ = {1.0, 0.0, 0.0, 1.0};
  std::array<double, 2> gamma_ = {0.0, 0.0};
  double rest_bias_ = 0.0;  // x1 = rate + rest_bias * y
};

// The critically damped step response 1 - (1 + ωn t) e^(-ωn t) and its
// first two derivatives, for a unit step at t = 0 (zero before).
double critically_damped_step_response(double natural_frequency_radps, double time_s);
double critically_damped_step_rate(double natural_frequency_radps, double time_s);
double critically_damped_step_acceleration(double natural_frequency_radps, double time_s);

}  // namespace f111
