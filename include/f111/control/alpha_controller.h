#pragma once

#include "f111/control/controller_elements.h"
#include "f111/control/controller_gains.h"

// The angle of attack controller (§3.2.1, Fig. 7):
//   I  <- sat(I + (α_ref - α) dt, [0.64/Kαi, -1/Kαi])
//   δlon = sat(Kαp (α_ref - α) + Kαi I + Kαd α̇, [-1, 0.64])
// with α in degrees. The integrator limits keep the integral term alone
// within the stick travel (the report's anti-windup).

namespace f111 {

struct AlphaControllerInput {
  double alpha_ref_rad = 0.0;
  double alpha_rad = 0.0;
  double alpha_dot_radps = 0.0;  // the model's α̇ (A3)
};

class AlphaController {
 public:
  explicit AlphaController(const AlphaGains& gains);

  // The longitudinal stick for the coming step. `bounds` narrows the
  // limiter (eqs. 25, 47, 67); the integrator limits stay the report's.
  // Throws InputError unless dt_s > 0.
  double step(const AlphaControllerInput& input, double dt_s, const StickLonBounds& bounds = {});

  // A manoeuvre boundary: the integrator preloaded so that zero error and
  // zero α̇ demand `initial_stick_lon` (bumpless start from trim or from the
  // previous manoeuvre's stick).
  void reset(double initial_stick_lon = 0.0);

  const AlphaGains& gains() const { return gains_; }
  double integrator_deg_s() const { return integrator_.value(); }

 private:
  AlphaGains gains_;
  LimitedIntegrator integrator_;
};

}  // namespace f111
