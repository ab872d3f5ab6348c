#include "f111/fcs/pilot_inputs.h"

#include <algorithm>

namespace f111 {

PilotInputs clamp_pilot_inputs(const PilotInputs& inputs) {
  PilotInputs clamped;
  clamped.throttle_lever = std::clamp(inputs.throttle_lever, kThrottleLeverMin, kThrottleLeverMax);
  clamped.stick_lon = std::clamp(inputs.stick_lon, kStickLonFullAft, kStickLonFullForward);
  clamped.stick_lat = std::clamp(inputs.stick_lat, -kStickLatLimit, kStickLatLimit);
  clamped.pedal = std::clamp(inputs.pedal, -kPedalLimit, kPedalLimit);
  return clamped;
}

}  // namespace f111
