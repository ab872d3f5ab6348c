#pragma once

#include <string>

#include "f111/aircraft/aircraft.h"

namespace f111 {

// The report's flight-condition block (Appendix E), printed after a trim
// and at the end of each manoeuvre: stick, throttle, elevator, thrust, then
// α β V / p q r / φ θ ψ / Xe Ye altitude, in the report's units (deg, ft).
std::string flight_condition_block(const AircraftState& state, const PilotInputs& inputs,
                                   const AircraftOutputs& outputs);

}  // namespace f111
