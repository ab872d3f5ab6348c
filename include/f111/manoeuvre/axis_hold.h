#pragma once

// Holds the axes a manoeuvre does not fly, for a host that wants the
// aircraft held rather than its controls (the report holds the stick and
// lever where they were, Table 7): wings level by the bank controller
// (§3.2.4), the speed at the start by the velocity controller (§3.2.5) and,
// when no manoeuvre flies the stick at all, the altitude at the start by the
// altitude controller (§3.2.2), with the gains scheduled there. The bank and
// velocity controllers start bumplessly from the controls in force; the
// altitude controller has no integrator to preload (the flight loop's
// transfer covers it).

#include <optional>

#include "f111/control/altitude_controller.h"
#include "f111/control/bank_controller.h"
#include "f111/control/velocity_controller.h"
#include "f111/manoeuvre/manoeuvre.h"

namespace f111 {

class AxisHold {
 public:
  // Holds every axis `flown` leaves out, from `start`.
  void start(const ManoeuvreStart& start, const ManoeuvreAxes& flown);
  // Replaces the held axes' controls of `command` (and sets their
  // references) for [t, t + dt).
  void apply(const ManoeuvreContext& context, ManoeuvreCommand& command);
  bool holds_bank() const { return bank_.has_value(); }
  bool holds_speed() const { return velocity_.has_value(); }
  bool holds_altitude() const { return altitude_.has_value(); }

 private:
  std::optional<AltitudeController> altitude_;
  double altitude_ref_m_ = 0.0;
  std::optional<BankController> bank_;
  std::optional<VelocityController> velocity_;
  double tas_ref_mps_ = 0.0;
};

}  // namespace f111
