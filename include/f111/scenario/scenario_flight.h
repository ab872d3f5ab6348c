#pragma once

// From a scenario file's contents to a flight plan: the database variant
// loaded from the data folder, the aircraft configured, the trim condition,
// the gain overrides and one generator per manoeuvre.

#include <filesystem>
#include <memory>

#include "f111/scenario/scenario.h"
#include "f111/sim/flight.h"

namespace f111 {

// `data_dir` holds database/ (and gains/, for the scenario's
// "controller_gains"); when empty, the scenario's data_dir, else the shipped
// data folder if one is found (find_data_dir), else the built-in database
// (AircraftDatabase::builtin; plan.database->is_builtin() says so). Throws
// InputError for an unknown database variant, unreadable files or a gain
// schedule that cannot be read.
FlightPlan make_flight_plan(const Scenario& scenario, const std::filesystem::path& data_dir = {});

// The same with a database already loaded (shared read-only, e.g. by the
// flights of a batch); `data_dir` is the folder the gain schedule is
// resolved in, as above. Throws InputError for a null database.
FlightPlan make_flight_plan(const Scenario& scenario,
                            std::shared_ptr<const AircraftDatabase> database,
                            const std::filesystem::path& data_dir = {});

}  // namespace f111
