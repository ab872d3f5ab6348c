#include "f111/manoeuvre/axis_hold.h"

#include "channels.h"

namespace f111 {

void AxisHold::start(const ManoeuvreStart& start, const ManoeuvreAxes& flown) {
  const manoeuvre_detail::Measured m = manoeuvre_detail::measure(start);
  altitude_.reset();
  bank_.reset();
  velocity_.reset();
  if (!flown.longitudinal) {
    altitude_.emplace(start.gains.altitude);
    altitude_ref_m_ = m.altitude_m;
  }
  if (!flown.lateral) {
    bank_.emplace(start.gains.bank);
    manoeuvre_detail::start_bumpless(*bank_, start.inputs.stick_lat, m, 0.0);
  }
  if (!flown.throttle) {
    velocity_.emplace(start.gains.velocity, start.inputs.throttle_lever);
    tas_ref_mps_ = m.tas_mps;
  }
}

void AxisHold::apply(const ManoeuvreContext& context, ManoeuvreCommand& command) {
  const manoeuvre_detail::Measured m = manoeuvre_detail::measure(context);
  if (altitude_) {
    command.inputs.stick_lon = altitude_->step(
        manoeuvre_detail::altitude_input(altitude_ref_m_, 0.0, 0.0, m), context.dt_s);
    command.references.altitude_m = altitude_ref_m_;
  }
  if (bank_) {
    command.inputs.stick_lat = bank_->step(manoeuvre_detail::bank_input(0.0, 0.0, m), context.dt_s);
    command.references.phi_rad = 0.0;
  }
  if (velocity_) {
    command.inputs.throttle_lever =
        velocity_->step({tas_ref_mps_, m.tas_mps, m.tas_dot_mps2, 0.0}, context.dt_s);
    command.references.tas_mps = tas_ref_mps_;
  }
}

}  // namespace f111
