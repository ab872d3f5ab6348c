#pragma once

// Shared helpers for tests that fly the full model with the shipped data.

#include <memory>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"

namespace f111::test {

// The shipped database of a variant, loaded once per test binary.
std::shared_ptr<const AircraftDatabase> shipped_database(const std::string& variant);

AircraftModel make_model(const std::string& variant, double sweep_deg, double drag_index = 0.0,
                         bool burn_fuel = true);

// Trims and fails the calling test (REQUIRE) unless the trim converged.
TrimSummary trimmed(const AircraftModel& model, double mass_kg, double mach, double altitude_ft);

}  // namespace f111::test
