#pragma once

#include "f111/control/controller_elements.h"
#include "f111/control/controller_gains.h"
#include "f111/control/second_order_filter.h"

// The climb angle controller (§3.2.3, Fig. 9):
//   I  <- sat(I + (γ_ref - γ) dt, [0.64/Kγi, -1/Kγi])  (unless held, below)
//   δ̃lon = Kγp (γ_ref - γ) + Kγi I + Kγd γ̇
//   δlon = sat(F(s) δ̃lon, [-1, 0.64]),  F the Butterworth of eq. 17
// with γ in degrees. The filter's state is never clipped: the limiter acts
// on its output only. In addition to the report's integrator limits the
// integrator is held while the filtered stick is beyond the band in force
// (the physical travel narrowed by eq. 25/47/67) and the error would push
// it further: the limits alone let the small Kγi wind up on a narrow band
// (docs/controllers.md, "Anti-windup").

namespace f111 {

struct ClimbAngleControllerInput {
  double climb_angle_ref_rad = 0.0;
  double climb_angle_rad = 0.0;         // γ (x53)
  double climb_angle_rate_radps = 0.0;  // γ̇ (A26)
};

class ClimbAngleController {
 public:
  explicit ClimbAngleController(const ClimbAngleGains& gains);

  // Throws InputError unless dt_s > 0.
  double step(const ClimbAngleControllerInput& input, double dt_s,
              const StickLonBounds& bounds = {});

  // A manoeuvre boundary: integrator preloaded and filter at rest so that
  // zero error and zero γ̇ hold `initial_stick_lon` (bumpless start).
  void reset(double initial_stick_lon = 0.0);

  const ClimbAngleGains& gains() const { return gains_; }
  double integrator_deg_s() const { return integrator_.value(); }
  // The last unfiltered demand δ̃lon.
  double unfiltered_demand() const { return unfiltered_demand_; }

 private:
  ClimbAngleGains gains_;
  LimitedIntegrator integrator_;
  SecondOrderLowPass filter_;
  double unfiltered_demand_ = 0.0;
};

}  // namespace f111
