#include "f111/aircraft/state_vector.h"

#include <cmath>
#include <utility>

namespace f111 {
namespace {

// Each member addressed directly (a fold over the constexpr field tables),
// and no early exit: a finite state, the usual case, reads every field anyway.
template <const auto& kFields, class Struct, std::size_t... I>
bool all_fields_finite(const Struct& s, std::index_sequence<I...> /*fields*/) {
  return (static_cast<int>(std::isfinite(s.*kFields[I].member)) & ...) != 0;
}

}  // namespace

bool all_finite(const AircraftState& state) {
  return all_fields_finite<kAirframeStateFields>(state.airframe,
                                                 std::make_index_sequence<kAirframeStateCount>{}) &&
         all_fields_finite<kFcsStateFields>(state.fcs, std::make_index_sequence<kFcsStateCount>{});
}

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
