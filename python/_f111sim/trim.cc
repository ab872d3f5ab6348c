#include "trim.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "errors.h"
#include "f111/common/data_path.h"
#include "f111/io/summary_json.h"

namespace f111::python {
namespace {

struct TrimArguments {
  double mass_kg = 0.0;
  double sweep_deg = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  double altitude_ft = 0.0;
  double drag_index = 0.0;
};

// NaN or infinity is a bad argument, as in a scenario (not a failed trim).
void check_finite(const char* name, std::optional<double> value) {
  if (value && !std::isfinite(*value)) {
    throw_argument_error("trim", name, fmt::format("{}", *value), "a finite number");
  }
}

TrimCondition trim_condition(const TrimArguments& arguments) {
  check_finite("mass_kg", arguments.mass_kg);
  check_finite("sweep_deg", arguments.sweep_deg);
  check_finite("mach", arguments.mach);
  check_finite("tas_mps", arguments.tas_mps);
  check_finite("altitude_ft", arguments.altitude_ft);
  check_finite("drag_index", arguments.drag_index);
  if (arguments.mach.has_value() == arguments.tas_mps.has_value()) {
    throw_argument_error("trim", "mach, tas_mps", arguments.mach ? "both given" : "neither given",
                         "exactly one of mach= and tas_mps=");
  }
  TrimCondition condition;
  condition.mass_kg = arguments.mass_kg;
  condition.altitude_ft = arguments.altitude_ft;
  condition.mach = arguments.mach;
  condition.tas_mps = arguments.tas_mps;
  return condition;
}

// `database` is a variant name or a Database already loaded.
LoadedDatabase database_argument(py::handle database, py::handle data_dir) {
  if (py::isinstance<LoadedDatabase>(database)) {
    if (!data_dir.is_none()) {
      throw_argument_error("trim", "data_dir", std::string(py::str(data_dir)),
                           "None when database= is a Database (it was loaded from its folder)");
    }
    return database.cast<LoadedDatabase>();
  }
  if (!py::isinstance<py::str>(database)) {
    throw_argument_error("trim", "database", std::string(py::repr(database)),
                         "a variant name (\"windtunnel\", \"flighttest\") or an f111sim.Database");
  }
  const auto variant = database.cast<std::string>();
  const std::filesystem::path folder = optional_path(data_dir);
  py::gil_scoped_release release;
  return load_database(variant, folder);
}

TrimmedAircraft trim_aircraft(const TrimArguments& arguments, py::handle database,
                              py::handle data_dir) {
  const TrimCondition condition = trim_condition(arguments);
  const LoadedDatabase loaded = database_argument(database, data_dir);
  py::gil_scoped_release release;
  AircraftConfig config;
  config.sweep_deg = arguments.sweep_deg;
  config.weapons_drag_index = arguments.drag_index;
  auto model = std::make_shared<const AircraftModel>(loaded.database, config);
  TrimSummary summary = trim(*model, condition);
  if (!summary.converged()) throw TrimFailure(summary);
  return {std::move(model), std::move(summary)};
}

void bind_database(py::module_& module) {
  py::class_<LoadedDatabase>(module, "Database",
                             "An aerodynamic and engine database loaded once, to share between "
                             "trims and flights (read-only, safe to share between threads).")
      .def(py::init([](const std::string& variant, py::handle data_dir) {
             const std::filesystem::path folder = optional_path(data_dir);
             py::gil_scoped_release release;
             return load_database(variant, folder);
           }),
           py::arg("variant") = "windtunnel", py::arg("data_dir") = py::none())
      .def_readonly("variant", &LoadedDatabase::variant)
      .def_property_readonly("data_dir",
                             [](const LoadedDatabase& d) { return d.data_dir.string(); })
      .def_property_readonly(
          "source", [](const LoadedDatabase& d) { return d.database->source(); },
          "The folder the tables were read from, or \"built-in\" (no data folder found).")
      .def("__repr__", [](const LoadedDatabase& d) {
        return "f111sim.Database(" + std::string(py::repr(py::str(d.variant))) +
               ", data_dir=" + std::string(py::repr(py::str(d.data_dir.string()))) +
               ", source=" + std::string(py::repr(py::str(d.database->source()))) + ")";
      });
}

}  // namespace

LoadedDatabase load_database(const std::string& variant, const std::filesystem::path& data_dir) {
  // No folder named or found: the built-in database (Database.source says so).
  const std::filesystem::path folder =
      data_dir.empty() ? find_data_dir().value_or(std::filesystem::path{}) : data_dir;
  auto database = std::make_shared<const AircraftDatabase>(
      folder.empty() ? AircraftDatabase::builtin(variant)
                     : AircraftDatabase::load(folder / "database", variant));
  return {std::move(database), variant, folder};
}

void bind_trim(py::module_& module) {
  bind_database(module);
  py::class_<TrimmedAircraft>(module, "TrimmedAircraft",
                              "A converged trim and the aircraft model it was found for.")
      .def("to_dict", [](const TrimmedAircraft& t) { return from_json_value(to_json(t.summary)); })
      .def("brief_report", [](const TrimmedAircraft& t) { return t.summary.BriefReport(); })
      .def("full_report", [](const TrimmedAircraft& t) { return t.summary.FullReport(); });
  module.def(
      "_trim",
      [](double mass_kg, double sweep_deg, std::optional<double> mach,
         std::optional<double> tas_mps, double altitude_ft, py::handle database, double drag_index,
         py::handle data_dir) {
        return trim_aircraft({mass_kg, sweep_deg, mach, tas_mps, altitude_ft, drag_index}, database,
                             data_dir);
      },
      py::kw_only(), py::arg("mass_kg"), py::arg("sweep_deg"), py::arg("mach") = py::none(),
      py::arg("tas_mps") = py::none(), py::arg("altitude_ft"), py::arg("database"),
      py::arg("drag_index"), py::arg("data_dir"));
}

}  // namespace f111::python
