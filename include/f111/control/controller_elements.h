#pragma once

#include <cmath>
#include <optional>

#include "f111/fcs/pilot_inputs.h"

// Pieces shared by the state-variable controllers (§3.2): the stick
// limiters, an integrator with saturation limits on its state (the report's
// anti-windup, §3.2.1), and the backward difference a controller uses for a
// reference whose rate the manoeuvre generator does not supply.

namespace f111 {

// A band for the longitudinal stick. The physical travel is -1 (full aft)
// to 0.64 (full forward); the normal-acceleration limits of eqs. 25, 47 and
// 67 narrow it for some manoeuvres.
struct StickLonBounds {
  double lower = kStickLonFullAft;
  double upper = kStickLonFullForward;
};

// The stick limiter of Figs. 7–9: the demand clamped to the bounds and then
// to the physical travel, so that no bound can push the stick off its
// travel. Throws InputError if lower > upper.
double limit_stick_lon(double demand, const StickLonBounds& bounds = {});

// The band limit_stick_lon actually holds the stick in: both bounds clamped
// to the physical travel. Throws InputError if lower > upper.
StickLonBounds effective_stick_lon_bounds(const StickLonBounds& bounds);

// The lateral stick limiter of Fig. 10: -1..1.
double limit_stick_lat(double demand);

// The range of an integrator state I for which gain * I stays within
// [output_lower, output_upper]: the report's limits -1/Kαi and 0.64/Kαi
// (§3.2.1) and their analogue for the other controllers. Unbounded for a
// zero gain.
struct IntegratorLimits {
  double lower = 0.0;
  double upper = 0.0;
};
IntegratorLimits integrator_limits_for_output(double gain, double output_lower,
                                              double output_upper);

// ∫ e dt by the rectangle rule on the current sample, the state saturated
// at its limits after every update (the integrator limiter of Figs. 7, 9).
class LimitedIntegrator {
 public:
  explicit LimitedIntegrator(IntegratorLimits limits);

  // Adds rate * dt_s and saturates; returns the new state.
  double update(double rate, double dt_s);
  // Sets the state (saturated), e.g. to preload for a bumpless start.
  void reset(double value = 0.0);

  double value() const { return value_; }
  const IntegratorLimits& limits() const { return limits_; }

 private:
  IntegratorLimits limits_;
  double value_ = 0.0;
};

// Conditional integration (the clamping form of anti-windup): true when the
// demand computed with the integrator held is already beyond [lower, upper]
// and integrating `gain * error` would push it further out.
bool integration_would_deepen_saturation(double held_demand, double gain_times_error, double lower,
                                         double upper);

// The rate of a reference signal: the generator's analytic rate when it
// gives one, otherwise the backward difference of successive samples (zero
// on the first sample after a reset, so that a manoeuvre starts without a
// derivative kick).
class ReferenceRate {
 public:
  double update(double reference, std::optional<double> supplied_rate, double dt_s);
  void reset() { previous_.reset(); }

 private:
  std::optional<double> previous_;
};

// Throws InputError naming `source` for a bad step (out of line).
[[noreturn]] void throw_bad_time_step(double dt_s, const char* source);

// Throws InputError unless dt_s is finite and positive. Inline: every
// controller checks its step, every step.
inline void require_time_step(double dt_s, const char* source) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) [[unlikely]] {
    throw_bad_time_step(dt_s, source);
  }
}

}  // namespace f111
