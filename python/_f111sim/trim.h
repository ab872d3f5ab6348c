#pragma once

// The trim binding's native types, shared with the Flight binding: a
// loaded database and a trimmed aircraft (the model it was trimmed with
// and the summary).

#include <filesystem>
#include <memory>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"

namespace f111::python {

struct LoadedDatabase {
  std::shared_ptr<const AircraftDatabase> database;
  std::string variant;
  std::filesystem::path data_dir;  // the folder holding database/; empty: built-in
};

// Loads `variant` from data_dir/database; when empty, from the shipped data
// folder if one is found (find_data_dir), else the built-in database.
LoadedDatabase load_database(const std::string& variant, const std::filesystem::path& data_dir);

struct TrimmedAircraft {
  std::shared_ptr<const AircraftModel> model;
  TrimSummary summary;
};

}  // namespace f111::python
