#pragma once

#include "f111/fcs/fcs_config.h"
#include "f111/fcs/fcs_types.h"

// Stick and pedal gearing (Appendix C, eqs C1-C9): the rate and surface
// demands u5..u10 the control system loops receive. The report's units are
// kept (deg, deg/s): these signals live inside the FCS, whose filters are
// all scaled in degrees.

namespace f111 {

struct PilotDemands {
  double pitch_rate_demand_degps = 0.0;  // u5, composite pitch rate (C1)
  double elevator_demand_deg = 0.0;      // u6, direct mechanical link (C2)
  double roll_rate_demand_degps = 0.0;   // u7 (C3, C6)
  double aileron_demand_deg = 0.0;       // u8, direct mechanical link (C4, C7)
  double spoiler_demand_deg = 0.0;       // u9 (C5, C8); zero at sweep >= 45 deg
  double rudder_demand_deg = 0.0;        // u10 (C9)
};

// C1: K1 = 3.43 deg/s per deg of stick times the 22 deg full aft travel,
// rounded by the report to 75 deg/s per unit stick.
inline constexpr double kPitchRateDemandPerStick_degps = 75.0;
// C2: the stick's full aft travel, mechanically geared one to one.
inline constexpr double kElevatorPerStick_deg = 22.0;

// The lateral stick detent, half-way in each direction (§2.2.3).
inline constexpr double kLateralStickDetent = 0.5;
// C3/C6: quadratic to 640 * 0.5^2 = 160 deg/s at the detent, then held.
inline constexpr double kRollRateDemandCurvature_degps = 640.0;
inline constexpr double kRollRateDemandMax_degps = 160.0;
// C4/C7: 4 deg per unit stick to the detent (2 deg), then 12 deg per unit
// to 8 deg at full stick.
inline constexpr double kAileronPerStickInner_deg = 4.0;
inline constexpr double kAileronPerStickOuter_deg = 12.0;
inline constexpr double kAileronOuterOffset_deg = 4.0;
// C5/C8: quadratic to 180 * 0.5^2 = 45 deg at the detent, then held.
inline constexpr double kSpoilerDemandCurvature_deg = 180.0;
inline constexpr double kSpoilerDemandMax_deg = 45.0;
// C9.
inline constexpr double kRudderPerPedal_deg = 11.25;

// u5..u10 from the pilot inputs, after clamp_pilot_inputs; the spoiler
// demand is zero unless spoilers_active(config).
PilotDemands gearing(const PilotInputs& inputs, const FcsConfig& config);

// The same for inputs already clamped by clamp_pilot_inputs (which is
// idempotent, so the result equals gearing's), for a caller that clamped
// them for its own use.
PilotDemands gearing_of_clamped(const PilotInputs& clamped, const FcsConfig& config);

// The individual gearing laws of the lateral stick (C3-C8), odd in u3.
double roll_rate_demand_degps(double stick_lat);
double aileron_demand_deg(double stick_lat);
double spoiler_demand_deg(double stick_lat);

}  // namespace f111
