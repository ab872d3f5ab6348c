#pragma once

// The preliminary (unfiltered) reference signals of the discrete
// manoeuvres (report §4): ramps, holds and steps, as piecewise-linear
// functions of the time since the manoeuvre started.

#include <vector>

namespace f111 {

struct ProfileCorner {
  double time_s = 0.0;
  double value = 0.0;
};

// Straight lines between corners; the first value before the first corner
// and the last after the last. Two corners at the same time make a step
// (the later corner holds from that time on).
class PiecewiseLinear {
 public:
  // Throws InputError for no corners, a non-finite corner or corner times
  // that decrease.
  explicit PiecewiseLinear(std::vector<ProfileCorner> corners);

  double value(double time_s) const;
  // The slope at time_s (the later segment's at a corner; 0 outside).
  double rate(double time_s) const;
  double end_time_s() const { return corners_.back().time_s; }
  const std::vector<ProfileCorner>& corners() const { return corners_; }

 private:
  std::vector<ProfileCorner> corners_;
};

// A constant.
PiecewiseLinear constant_profile(double value);

// From `start_s`, ramps from `base` to `base + offset` over `rise_s`, holds
// `hold_s`, ramps back over `fall_s`. A zero rise or fall is a step. The
// acceleration/deceleration's triangle (§4.2, hold 0), the α turn's
// preliminary α (§4.6) and, with zero rise and fall, the throttle pulse of
// §4.1.
PiecewiseLinear trapezoid_profile(double start_s, double base, double offset, double rise_s,
                                  double hold_s, double fall_s);

// From `start_s`, ramps from `base` to `base + offset` over `rise_s` and
// holds: the one-way speed change (§4.2) and the throttle step or ramp
// (§4.3).
PiecewiseLinear ramp_and_hold_profile(double start_s, double base, double offset, double rise_s);

// The push-over/pull-up ramp doublet (§4.3): from `start_s`, at `rate_per_s`
// to `base - offset`, hold `hold_s`, to `base + offset`, hold `hold_s`, back
// to `base`. offset > 0 goes down first. Throws InputError unless rate > 0.
PiecewiseLinear ramp_doublet_profile(double start_s, double base, double offset, double rate_per_s,
                                     double hold_s);

// The pull-up (§4.4), one half of the doublet: at `rate_per_s` to
// `base + offset`, hold `hold_s`, back to `base` at the same rate.
PiecewiseLinear ramp_pulse_profile(double start_s, double base, double offset, double rate_per_s,
                                   double hold_s);

}  // namespace f111
