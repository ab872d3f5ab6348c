#pragma once

#include <optional>

#include "f111/control/controller_elements.h"
#include "f111/control/controller_gains.h"
#include "f111/fcs/throttle_profile.h"

// The true airspeed controller (§3.2.5, Fig. 11): PID on the speed error to
// a throttle lever demand, which the throttle profile (§2.2.5) clamps to
// [1, upper limit], moves out of the afterburner gaps and rate-limits:
//   δT = KVp e + KVi ∫e dt + KVd ė,  e = V_ref - V in m/s;  u1 = profile(δT).
// The gap resolution can make the lever chatter between two afterburner
// zones; the report accepts that and does not filter it (§3.2.5).
//
// The report gives no anti-windup here either; chosen as for the bank
// controller: integral term alone within [1, upper limit], and the
// integrator held while the demand is beyond that range and the error
// would push it further (docs/controllers.md).

namespace f111 {

struct VelocityControllerInput {
  double tas_ref_mps = 0.0;
  double tas_mps = 0.0;
  double tas_dot_mps2 = 0.0;  // V̇ (A5)
  // V̇_ref from the generator; if absent the reference is differenced.
  std::optional<double> tas_ref_rate_mps2;
  // A lever increment added to the PID's demand before the profile (the
  // generator's climb thrust feed-forward, VelocityGains::
  // climb_thrust_feedforward); 0 is the report's law.
  double lever_feedforward = 0.0;
};

class VelocityController {
 public:
  // Starts bumpless at `initial_lever` (the trimmed throttle, or the lever
  // the previous manoeuvre left). `upper_limit` is the profile's upper limit
  // (15, or e.g. 5 = military). Throws InputError for a lever or limit
  // outside 1..15.
  VelocityController(const VelocityGains& gains, double initial_lever,
                     double upper_limit = kThrottleLeverMax);

  // The lever position u1 for the coming step, after the profile. Throws
  // InputError unless dt_s > 0.
  double step(const VelocityControllerInput& input, double dt_s);

  // A manoeuvre boundary: profile at `lever`, integrator preloaded so that
  // zero error demands `lever`, reference history forgotten.
  void reset(double lever);

  // The PID's demand δT before the profile, last step.
  double demand() const { return demand_; }
  double lever() const { return profile_.output(); }
  double upper_limit() const { return profile_.upper_limit(); }
  const VelocityGains& gains() const { return gains_; }
  double integrator_m() const { return integrator_.value(); }

 private:
  VelocityGains gains_;
  ThrottleProfile profile_;
  LimitedIntegrator integrator_;
  ReferenceRate reference_rate_;
  double demand_ = 0.0;
};

}  // namespace f111
