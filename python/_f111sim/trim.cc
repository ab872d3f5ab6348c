#include "trim.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "bindings.h"
#include "errors.h"
#include "f111/common/data_path.h"
#include "f111/common/units.h"
#include "f111/io/summary_json.h"

namespace f111::python {
namespace {

// The condition's keywords, and for a TrimCondition member the keyword
// that sets it (a range problem names what the caller typed).
constexpr const char* kTrimKeywords[] = {
    "mass_kg", "sweep_deg",       "mach",     "tas_mps",  "altitude_ft", "drag_index",
    "turn_g",  "turn_rate_degps", "bank_deg", "pullup_g", "gamma_deg",   "sideslip_deg"};

const std::map<std::string, std::string>& keyword_of_member() {
  static const std::map<std::string, std::string> keywords = {
      {"mass_kg", "mass_kg"},
      {"altitude_ft", "altitude_ft"},
      {"mach", "mach"},
      {"tas_mps", "tas_mps"},
      {"sweep_deg", "sweep_deg"},
      {"gamma_rad", "gamma_deg"},
      {"turn_load_factor", "turn_g"},
      {"turn_rate_radps", "turn_rate_degps"},
      {"bank_rad", "bank_deg"},
      {"pullup_load_factor", "pullup_g"},
      {"sideslip_rad", "sideslip_deg"}};
  return keywords;
}

std::optional<double> number_argument(const std::string& function, const py::dict& arguments,
                                      const char* name) {
  if (!arguments.contains(name)) return std::nullopt;
  const py::handle value = arguments[name];
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) ||
        py::hasattr(value, "__float__"))) {
    throw py::type_error(fmt::format("f111sim.{}(): {} must be a number, got {}", function, name,
                                     std::string(py::repr(value))));
  }
  const double number = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  return finite_argument(function, name, number);
}

double required(const std::string& function, std::optional<double> value, const char* name) {
  if (!value) throw_argument_error(function, name, "None", "a number");
  return *value;
}

std::optional<double> radians(std::optional<double> degrees) {
  return degrees ? std::optional<double>(deg_to_rad(*degrees)) : std::nullopt;
}

// As the CLI's make_trim_condition (apps/f111sim/trim_command.cc).
TrimCondition trim_condition(const std::string& function, const TrimArguments& arguments) {
  if (arguments.mach.has_value() == arguments.tas_mps.has_value()) {
    throw_argument_error(function, "mach, tas_mps", arguments.mach ? "both given" : "neither given",
                         "exactly one of mach= and tas_mps=");
  }
  TrimCondition condition;
  condition.mass_kg = arguments.mass_kg;
  condition.altitude_ft = arguments.altitude_ft;
  condition.mach = arguments.mach;
  condition.tas_mps = arguments.tas_mps;
  condition.turn_load_factor = arguments.turn_g;
  condition.turn_rate_radps = radians(arguments.turn_rate_degps);
  condition.bank_rad = radians(arguments.bank_deg);
  condition.pullup_load_factor = arguments.pullup_g;
  condition.gamma_rad = deg_to_rad(arguments.gamma_deg);
  condition.sideslip_rad = radians(arguments.sideslip_deg);
  return condition;
}

// The value of `keyword` as the caller gave it.
double given_value(const TrimArguments& a, const std::string& keyword) {
  const std::map<std::string, std::optional<double>> values = {
      {"mass_kg", a.mass_kg},
      {"altitude_ft", a.altitude_ft},
      {"mach", a.mach},
      {"tas_mps", a.tas_mps},
      {"sweep_deg", a.sweep_deg},
      {"gamma_deg", a.gamma_deg},
      {"turn_g", a.turn_g},
      {"turn_rate_degps", a.turn_rate_degps},
      {"bank_deg", a.bank_deg},
      {"pullup_g", a.pullup_g},
      {"sideslip_deg", a.sideslip_deg}};
  return values.at(keyword).value_or(std::nan(""));
}

// The trim's own limits (the CLI reports the same as "out of range", exit
// status 2), raised before trimming with the caller's keyword and value.
void require_in_range(const std::string& function, const TrimArguments& arguments,
                      const TrimCondition& condition) {
  std::optional<InputErrorDetail> problem =
      trim_condition_out_of_range(condition, arguments.sweep_deg);
  if (!problem) return;
  const auto keyword = keyword_of_member().find(problem->field);
  if (keyword != keyword_of_member().end()) {
    problem->field = keyword->second;
    problem->value = fmt::format("{:g}", given_value(arguments, keyword->second));
  }
  problem->source = "f111sim." + function;
  throw InputError(*std::move(problem));
}

// The library's refusal of two motions at once (require_one_motion in
// trim.cc), naming the keywords the caller gave.
InputErrorDetail named_motions(const std::string& function, const TrimArguments& a,
                               InputErrorDetail detail) {
  detail.source = "f111sim." + function;
  if (detail.value.empty()) {
    std::string given;
    for (const auto& [name, value] :
         {std::pair{"turn_g", a.turn_g}, std::pair{"turn_rate_degps", a.turn_rate_degps},
          std::pair{"bank_deg", a.bank_deg}, std::pair{"pullup_g", a.pullup_g},
          std::pair{"gamma_deg", std::optional<double>(a.gamma_deg)},
          std::pair{"sideslip_deg", a.sideslip_deg}}) {
      if (value && (std::string(name) != "gamma_deg" || *value != 0.0)) {
        given += (given.empty() ? "" : ", ") + fmt::format("{}={:g}", name, *value);
      }
    }
    detail.value = given;
  }
  return detail;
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
           py::arg("variant") = "windtunnel", py::arg("data_dir") = py::none(),
           "Loads database/<variant> tables from data_dir (default: the shipped data, or the "
           "built-in copy when no data folder is found).")
      .def_readonly("variant", &LoadedDatabase::variant,
                    "The variant name (\"windtunnel\", \"flighttest\").")
      .def_property_readonly(
          "data_dir", [](const LoadedDatabase& d) { return d.data_dir.string(); },
          "The folder holding database/ it was read from (empty for the built-in copy).")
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

double finite_argument(const std::string& function, const char* name, double value) {
  // NaN or infinity is a bad argument, as in a scenario (not a failed trim
  // or a flight that "diverges").
  if (!std::isfinite(value)) {
    throw_argument_error(function, name, fmt::format("{}", value), "a finite number");
  }
  return value;
}

TrimArguments read_trim_arguments(const std::string& function, const py::dict& arguments) {
  for (const auto& [key, value] : arguments) {
    const auto name = key.cast<std::string>();
    if (std::find(std::begin(kTrimKeywords), std::end(kTrimKeywords), name) ==
        std::end(kTrimKeywords)) {
      throw py::type_error(
          fmt::format("f111sim.{}(): unknown condition keyword {}", function, name));
    }
  }
  auto number = [&](const char* name) { return number_argument(function, arguments, name); };
  TrimArguments out;
  out.mass_kg = required(function, number("mass_kg"), "mass_kg");
  out.sweep_deg = required(function, number("sweep_deg"), "sweep_deg");
  out.altitude_ft = required(function, number("altitude_ft"), "altitude_ft");
  out.mach = number("mach");
  out.tas_mps = number("tas_mps");
  out.drag_index = number("drag_index").value_or(0.0);
  out.turn_g = number("turn_g");
  out.turn_rate_degps = number("turn_rate_degps");
  out.bank_deg = number("bank_deg");
  out.pullup_g = number("pullup_g");
  out.gamma_deg = number("gamma_deg").value_or(0.0);
  out.sideslip_deg = number("sideslip_deg");
  return out;
}

LoadedDatabase load_database(const std::string& variant, const std::filesystem::path& data_dir) {
  // No folder named or found: the built-in database (Database.source says so).
  const std::filesystem::path folder =
      data_dir.empty() ? find_data_dir().value_or(std::filesystem::path{}) : data_dir;
  auto database = std::make_shared<const AircraftDatabase>(
      folder.empty() ? AircraftDatabase::builtin(variant)
                     : AircraftDatabase::load(folder / "database", variant));
  return {std::move(database), variant, folder};
}

LoadedDatabase database_argument(const std::string& function, py::handle database,
                                 py::handle data_dir) {
  if (py::isinstance<LoadedDatabase>(database)) {
    if (!data_dir.is_none()) {
      throw_argument_error(function, "data_dir", std::string(py::str(data_dir)),
                           "None when database= is a Database (it was loaded from its folder)");
    }
    return database.cast<LoadedDatabase>();
  }
  if (!py::isinstance<py::str>(database)) {
    throw_argument_error(function, "database", std::string(py::repr(database)),
                         "a variant name (\"windtunnel\", \"flighttest\") or an f111sim.Database");
  }
  const auto variant = database.cast<std::string>();
  const std::filesystem::path folder = optional_path(data_dir);
  py::gil_scoped_release release;
  return load_database(variant, folder);
}

std::shared_ptr<const AircraftModel> make_model(const std::string& function,
                                                const LoadedDatabase& database, double sweep_deg,
                                                double drag_index) {
  AircraftConfig config;
  config.sweep_deg = finite_argument(function, "sweep_deg", sweep_deg);
  config.weapons_drag_index = finite_argument(function, "drag_index", drag_index);
  try {
    return std::make_shared<const AircraftModel>(database.database, config);
  } catch (InputError& error) {
    InputErrorDetail detail = error.detail();
    detail.source = "f111sim." + function;
    throw InputError(std::move(detail));
  }
}

TrimmedAircraft trim_aircraft(const std::string& function, const TrimArguments& arguments,
                              py::handle database, py::handle data_dir) {
  const TrimCondition condition = trim_condition(function, arguments);
  require_in_range(function, arguments, condition);
  const LoadedDatabase loaded = database_argument(function, database, data_dir);
  auto model = make_model(function, loaded, arguments.sweep_deg, arguments.drag_index);
  TrimSummary summary;
  try {
    py::gil_scoped_release release;
    summary = trim(*model, condition);
  } catch (const InputError& error) {
    throw InputError(named_motions(function, arguments, error.detail()));
  }
  if (!summary.converged()) throw TrimFailure(summary);
  return {std::move(model), std::move(summary), loaded.data_dir};
}

void bind_trim(py::module_& module) {
  bind_database(module);
  py::class_<TrimmedAircraft>(module, "TrimmedAircraft",
                              "A converged trim and the aircraft model it was found for.")
      .def(
          "to_dict", [](const TrimmedAircraft& t) { return from_json_value(to_json(t.summary)); },
          "The `f111sim trim --json` object.")
      .def(
          "brief_report", [](const TrimmedAircraft& t) { return t.summary.BriefReport(); },
          "The report's Appendix E trim block.")
      .def(
          "full_report", [](const TrimmedAircraft& t) { return t.summary.FullReport(); },
          "The brief report with the iterations and residuals.");
  module.def(
      "_trim",
      [](const py::dict& condition, py::handle database, py::handle data_dir) {
        return trim_aircraft("trim", read_trim_arguments("trim", condition), database, data_dir);
      },
      py::arg("condition"), py::kw_only(), py::arg("database"), py::arg("data_dir"),
      "Trims at the condition keywords of f111sim.trim (a dict); see f111sim.trim.");
}

}  // namespace f111::python
