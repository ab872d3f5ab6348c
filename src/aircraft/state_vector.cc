#include "f111/aircraft/state_vector.h"

namespace f111 {

AircraftStateVector pack(const AircraftState& state) {
  AircraftStateVector v;
  std::size_t i = 0;
  for (const AirframeStateField& field : kAirframeStateFields) {
    v[static_cast<Eigen::Index>(i++)] = state.airframe.*field.member;
  }
  for (const FcsStateField& field : kFcsStateFields) {
    v[static_cast<Eigen::Index>(i++)] = state.fcs.*field.member;
  }
  return v;
}

AircraftState unpack(const AircraftStateVector& vector) {
  AircraftState state;
  std::size_t i = 0;
  for (const AirframeStateField& field : kAirframeStateFields) {
    state.airframe.*field.member = vector[static_cast<Eigen::Index>(i++)];
  }
  for (const FcsStateField& field : kFcsStateFields) {
    state.fcs.*field.member = vector[static_cast<Eigen::Index>(i++)];
  }
  return state;
}

std::string_view state_name(std::size_t index) {
  if (index < kAirframeStateCount) {
    return kAirframeStateFields[index].name;
  }
  return kFcsStateFields[index - kAirframeStateCount].name;
}

}  // namespace f111
