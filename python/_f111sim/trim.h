#pragma once

// The trim binding's native types, shared with the linearize and Flight
// bindings: a loaded database, a trimmed aircraft (the model it was trimmed
// with and the summary), and the trim's keyword arguments.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"

namespace f111::python {

namespace py = pybind11;

struct LoadedDatabase {
  std::shared_ptr<const AircraftDatabase> database;
  std::string variant;
  std::filesystem::path data_dir;  // the folder holding database/; empty: built-in
};

// Loads `variant` from data_dir/database; when empty, from the shipped data
// folder if one is found (find_data_dir), else the built-in database.
LoadedDatabase load_database(const std::string& variant, const std::filesystem::path& data_dir);

// `database` is a variant name or an f111sim.Database already loaded (then
// data_dir must be None); bad arguments name f111sim.<function>.
LoadedDatabase database_argument(const std::string& function, py::handle database,
                                 py::handle data_dir);

// The aircraft of `database` with the wing at sweep_deg and the weapons'
// drag index; an out-of-range or NaN number is an InputError naming
// f111sim.<function>'s argument.
std::shared_ptr<const AircraftModel> make_model(const std::string& function,
                                                const LoadedDatabase& database, double sweep_deg,
                                                double drag_index);

// The condition arguments of f111sim.trim and f111sim.linearize, in the
// CLI's units (`f111sim trim --help`).
struct TrimArguments {
  double mass_kg = 0.0;
  double sweep_deg = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 0.0;
  double drag_index = 0.0;
  std::optional<double> turn_g;
  std::optional<double> turn_rate_degps;
  std::optional<double> bank_deg;
  std::optional<double> pullup_g;
  double gamma_deg = 0.0;
  std::optional<double> sideslip_deg;
};

struct TrimmedAircraft {
  std::shared_ptr<const AircraftModel> model;
  TrimSummary summary;
  std::filesystem::path data_dir;  // the folder holding the database/ it was loaded from
};

// Trims as `f111sim trim` does. NaN, infinity or a number outside the
// trim's limits is an InputError naming the argument; a condition with no
// equilibrium throws TrimFailure (the module's TrimError).
TrimmedAircraft trim_aircraft(const std::string& function, const TrimArguments& arguments,
                              py::handle database, py::handle data_dir);

// Reads the condition from a dict of those keywords (None for one not
// given): a value that is not a number is a TypeError, NaN or infinity an
// InputError naming f111sim.<function>'s argument.
TrimArguments read_trim_arguments(const std::string& function, const py::dict& arguments);

// A finite number, or an InputError naming f111sim.<function>'s argument.
double finite_argument(const std::string& function, const char* name, double value);

}  // namespace f111::python
