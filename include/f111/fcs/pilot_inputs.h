#pragma once

#include "f111/fcs/fcs_types.h"

// Travel limits of the pilot's controls (Table C1, §2.2.2, §2.2.5) and the
// clamp that enforces them before the gearing sees the inputs.

namespace f111 {

// Longitudinal stick, normalised by its 22 deg full aft travel: 14 deg
// forward is 14/22 = 0.64 (§2.2.2, Table C1).
inline constexpr double kStickLonFullAft = -1.0;
inline constexpr double kStickLonFullForward = 0.64;

// Lateral stick and rudder pedals, normalised to +-1 (Table C1).
inline constexpr double kStickLatLimit = 1.0;
inline constexpr double kPedalLimit = 1.0;

// Throttle lever positions with thrust data: 1 (20 %) to 15 (maximum
// afterburner); 5 is maximum dry (military) thrust (§2.2.5).
inline constexpr double kThrottleLeverMin = 1.0;
inline constexpr double kThrottleLeverMax = 15.0;
inline constexpr double kThrottleLeverMilitary = 5.0;

// Each input clamped to its travel: u1 to 1..15, u2 to -1..0.64, u3 and u4
// to -1..1. The gearing and the FCS derivatives apply it to every input, so
// a controller demanding more than full stick gets full stick.
PilotInputs clamp_pilot_inputs(const PilotInputs& inputs);

}  // namespace f111
