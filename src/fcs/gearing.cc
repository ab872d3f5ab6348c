#include "f111/fcs/gearing.h"

#include <cmath>

#include "f111/fcs/pilot_inputs.h"

namespace f111 {

namespace {

// A law f(|u3|) applied with the sign of u3 (the report's "sign u3").
double odd(double stick_lat, double magnitude) { return std::copysign(magnitude, stick_lat); }

bool inside_detent(double stick_lat) { return std::abs(stick_lat) <= kLateralStickDetent; }

// The laws, internal so that the gearing of every evaluation inlines them.
double roll_rate_demand(double stick_lat) {
  if (inside_detent(stick_lat)) {
    return odd(stick_lat, kRollRateDemandCurvature_degps * stick_lat * stick_lat);  // C3
  }
  return odd(stick_lat, kRollRateDemandMax_degps);  // C6
}

double aileron_demand(double stick_lat) {
  if (inside_detent(stick_lat)) {
    return kAileronPerStickInner_deg * stick_lat;  // C4
  }
  return odd(stick_lat,
             kAileronPerStickOuter_deg * std::abs(stick_lat) - kAileronOuterOffset_deg);  // C7
}

double spoiler_demand(double stick_lat) {
  if (inside_detent(stick_lat)) {
    return odd(stick_lat, kSpoilerDemandCurvature_deg * stick_lat * stick_lat);  // C5
  }
  return odd(stick_lat, kSpoilerDemandMax_deg);  // C8
}

}  // namespace

double roll_rate_demand_degps(double stick_lat) { return roll_rate_demand(stick_lat); }
double aileron_demand_deg(double stick_lat) { return aileron_demand(stick_lat); }
double spoiler_demand_deg(double stick_lat) { return spoiler_demand(stick_lat); }

PilotDemands gearing(const PilotInputs& inputs, const FcsConfig& config) {
  return gearing_of_clamped(clamp_pilot_inputs(inputs), config);
}

PilotDemands gearing_of_clamped(const PilotInputs& clamped, const FcsConfig& config) {
  PilotDemands demands;
  demands.pitch_rate_demand_degps = kPitchRateDemandPerStick_degps * clamped.stick_lon;  // C1
  demands.elevator_demand_deg = kElevatorPerStick_deg * clamped.stick_lon;               // C2
  demands.roll_rate_demand_degps = roll_rate_demand(clamped.stick_lat);
  demands.aileron_demand_deg = aileron_demand(clamped.stick_lat);
  demands.spoiler_demand_deg = spoilers_active(config) ? spoiler_demand(clamped.stick_lat) : 0.0;
  demands.rudder_demand_deg = kRudderPerPedal_deg * clamped.pedal;  // C9
  return demands;
}

}  // namespace f111
