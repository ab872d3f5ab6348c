#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>

#include "f111/aircraft/aircraft.h"

// The aircraft state as a flat vector in the report's order, for numerical
// linearisation and for anything that wants the state as numbers. Each
// entry names its field, the report's state number (0 for the mass, which
// the report integrates separately) and our unit.

namespace f111 {

struct AirframeStateField {
  std::string_view name;
  int report_index;
  std::string_view unit;
  double AirframeState::*member;
};

inline constexpr std::size_t kAirframeStateCount = 19;
inline constexpr std::array<AirframeStateField, kAirframeStateCount> kAirframeStateFields = {{
    {"alpha_rad", 1, "rad", &AirframeState::alpha_rad},
    {"beta_rad", 2, "rad", &AirframeState::beta_rad},
    {"tas_mps", 3, "m/s", &AirframeState::tas_mps},
    {"p_radps", 4, "rad/s", &AirframeState::p_radps},
    {"q_radps", 5, "rad/s", &AirframeState::q_radps},
    {"r_radps", 6, "rad/s", &AirframeState::r_radps},
    {"phi_rad", 7, "rad", &AirframeState::phi_rad},
    {"theta_rad", 8, "rad", &AirframeState::theta_rad},
    {"psi_rad", 9, "rad", &AirframeState::psi_rad},
    {"xe_m", 10, "m", &AirframeState::xe_m},
    {"ye_m", 11, "m", &AirframeState::ye_m},
    {"ze_m", 12, "m", &AirframeState::ze_m},
    {"phiw_rad", 52, "rad", &AirframeState::phiw_rad},
    {"gammaw_rad", 53, "rad", &AirframeState::gammaw_rad},
    {"psiw_rad", 54, "rad", &AirframeState::psiw_rad},
    {"xew_m", 55, "m", &AirframeState::xew_m},
    {"yew_m", 56, "m", &AirframeState::yew_m},
    {"altitude_m", 57, "m", &AirframeState::altitude_m},
    {"mass_kg", 0, "kg", &AirframeState::mass_kg},
}};

inline constexpr std::size_t kAircraftStateCount = kAirframeStateCount + kFcsStateCount;

using AircraftStateVector = Eigen::Matrix<double, static_cast<int>(kAircraftStateCount), 1>;

AircraftStateVector pack(const AircraftState& state);
AircraftState unpack(const AircraftStateVector& vector);

// True when every one of the 53 states is finite: the same verdict as
// std::isfinite on each entry of pack(state), read straight from the fields
// (a simulation checks every step's state with it).
bool all_finite(const AircraftState& state);

// Name of entry i of the packed vector ("alpha_rad", ..., "x15", ...).
std::string_view state_name(std::size_t index);

}  // namespace f111
