#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "bindings.h"
#include "f111/io/linearize_json.h"
#include "f111/trim/trim_linearization.h"
#include "trim.h"

namespace f111::python {
namespace {

StateSet state_set_argument(const std::string& states) {
  static const std::map<std::string, StateSet> sets = {{"full", StateSet::kFull},
                                                       {"rigid-body", StateSet::kRigidBody},
                                                       {"longitudinal", StateSet::kLongitudinal},
                                                       {"lateral", StateSet::kLateral}};
  const auto found = sets.find(states);
  if (found == sets.end()) {
    throw_argument_error("linearize", "states", states,
                         "\"rigid-body\", \"full\", \"longitudinal\" or \"lateral\"");
  }
  return found->second;
}

FlightPhaseCategory category_argument(const std::string& category) {
  if (category == "A") return FlightPhaseCategory::kA;
  if (category == "B") return FlightPhaseCategory::kB;
  if (category == "C") return FlightPhaseCategory::kC;
  throw_argument_error("linearize", "category", category, "\"A\", \"B\" or \"C\" (MIL-F-8785C)");
}

// A read-only rows x columns array holding a copy of `m` (row-major, as
// the JSON's arrays of rows).
py::array matrix_array(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  }
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

py::dict linearize_binding(const py::dict& condition, py::handle database, py::handle data_dir,
                           const std::string& states, const std::string& category) {
  const StateSet set = state_set_argument(states);
  const FlightPhaseCategory phase = category_argument(category);
  const TrimmedAircraft trimmed =
      trim_aircraft("linearize", read_trim_arguments("linearize", condition), database, data_dir);
  // The limits beside the database the aircraft was loaded from, as the
  // CLI reads them beside its --data-dir.
  const std::filesystem::path limits_file = flying_quality_limits_file(trimmed.data_dir);
  TrimLinearization linear;
  nlohmann::json json;
  {
    py::gil_scoped_release release;
    linear = linearize_trim(*trimmed.model, trimmed.summary, set, phase,
                            load_flying_quality_limits(limits_file));
    json = to_json(linear, trimmed.summary);
  }
  py::dict out;
  out["A"] = matrix_array(linear.model.a);
  out["B"] = matrix_array(linear.model.b);
  out["C"] = matrix_array(linear.model.c);
  out["D"] = matrix_array(linear.model.d);
  for (const char* key :
       {"states_set", "states", "inputs", "outputs", "modes", "flying_qualities"}) {
    out[key] = from_json_value(json[key]);
  }
  out["trim"] = py::cast(trimmed);
  return out;
}

}  // namespace

void bind_linearize(py::module_& module) {
  module.def("_linearize", linearize_binding, py::arg("condition"), py::kw_only(),
             py::arg("database"), py::arg("data_dir"), py::arg("states"), py::arg("category"),
             "Trims at the condition keywords of f111sim.linearize (a dict) and linearises; see "
             "f111sim.linearize.");
}

}  // namespace f111::python
