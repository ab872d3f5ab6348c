#include "errors.h"

#include <pybind11/stl.h>

#include "bindings.h"
#include "f111/common/error.h"
#include "f111/io/summary_json.h"
#include "f111/scenario/scenario.h"

namespace f111::python {
namespace {

// The classes live as long as the process: the module object holds them,
// and these handles are references deliberately never released, so that
// no destructor runs after the interpreter has finalised.
struct ErrorTypes {
  py::handle input;
  py::handle computation;
  py::handle trim;
};

ErrorTypes& error_types() {
  static ErrorTypes types;
  return types;
}

py::list problem_list(const ScenarioError& error) {
  py::list problems;
  for (const ScenarioProblem& problem : error.problems()) {
    problems.append(make_problem(error.file(), problem));
  }
  return problems;
}

void raise_input_error(const InputError& error) {
  const InputErrorDetail& detail = error.detail();
  py::object instance = py::reinterpret_borrow<py::object>(error_types().input)(error.what());
  instance.attr("source") = detail.source;
  instance.attr("field") = detail.field;
  instance.attr("value") = detail.value;
  instance.attr("allowed") = detail.allowed;
  instance.attr("problem") = detail.problem;
  const auto* scenario = dynamic_cast<const ScenarioError*>(&error);
  instance.attr("problems") = scenario != nullptr ? problem_list(*scenario) : py::list();
  PyErr_SetObject(error_types().input.ptr(), instance.ptr());
}

void raise_trim_error(const TrimFailure& failure) {
  const TrimSummary& summary = failure.summary();
  py::object instance = py::reinterpret_borrow<py::object>(error_types().trim)(failure.what());
  instance.attr("status") = to_string(summary.status);
  instance.attr("message") = summary.message;
  instance.attr("summary") = from_json_value(to_json(summary));
  PyErr_SetObject(error_types().trim.ptr(), instance.ptr());
}

// By value: pybind11's translator type is void (*)(std::exception_ptr).
void translate(std::exception_ptr error) {  // NOLINT(performance-unnecessary-value-param)
  try {
    if (error) std::rethrow_exception(error);
  } catch (const InputError& e) {
    raise_input_error(e);
  } catch (const TrimFailure& e) {
    raise_trim_error(e);
  } catch (const ComputationError& e) {
    PyErr_SetString(error_types().computation.ptr(), e.what());
  }
}

py::handle new_error_type(py::module_& module, const char* name, py::handle base, const char* doc) {
  const std::string qualified = std::string("f111sim.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  module.add_object(name, py::handle(type).inc_ref());
  return type;
}

void bind_problem(py::module_& module) {
  py::class_<ProblemRecord>(module, "Problem",
                            "One problem of a scenario or matrix: its JSON pointer, what is "
                            "wrong, what is allowed; str() is the line `f111sim validate` prints.")
      .def_property_readonly(
          "pointer", [](const ProblemRecord& r) { return r.problem.path; },
          "The JSON pointer of the value (\"/manoeuvres/1/normal_accel_g\").")
      .def_property_readonly(
          "message", [](const ProblemRecord& r) { return r.problem.message; }, "What is wrong.")
      .def_property_readonly(
          "allowed", [](const ProblemRecord& r) { return r.problem.allowed; }, "What is allowed.")
      .def_property_readonly(
          "line", [](const ProblemRecord& r) { return r.problem.line; },
          "The line of a syntax error (0 otherwise).")
      .def_property_readonly(
          "column", [](const ProblemRecord& r) { return r.problem.column; },
          "The column of a syntax error (0 otherwise).")
      .def_readonly("file", &ProblemRecord::file, "The file, or \"<dict>\".")
      .def("__str__",
           [](const ProblemRecord& r) { return format_scenario_problem(r.file, r.problem); })
      .def("__repr__", [](const ProblemRecord& r) {
        return "Problem(" + std::string(py::repr(py::str(r.problem.path))) + ", " +
               std::string(py::repr(py::str(r.problem.message))) + ")";
      });
}

}  // namespace

py::object make_problem(const std::filesystem::path& file, const ScenarioProblem& problem) {
  return py::cast(ProblemRecord{problem, file.string()});
}

TrimFailure::TrimFailure(const TrimSummary& summary)
    : std::runtime_error(std::string("trim failed (") + to_string(summary.status) +
                         "): " + summary.message),
      summary_(summary) {}

void bind_errors(py::module_& module) {
  ErrorTypes& types = error_types();
  types.input = new_error_type(
      module, "InputError", PyExc_ValueError,
      "Bad input (f111::InputError): attributes source, field, value, allowed, problem, and "
      "problems (every Problem of a scenario or matrix; empty otherwise).");
  types.computation =
      new_error_type(module, "ComputationError", PyExc_RuntimeError,
                     "A computation failed with valid input (f111::ComputationError).");
  types.trim = new_error_type(module, "TrimError", types.computation,
                              "The trim found no equilibrium: attributes status (TrimStatus "
                              "name), message (why) and summary (the trim --json object).");
  bind_problem(module);
  module.def(
      "_argument_error",
      [](const std::string& function, const std::string& argument, const std::string& value,
         const std::string& allowed) { throw_argument_error(function, argument, value, allowed); },
      py::arg("function"), py::arg("argument"), py::arg("value"), py::arg("allowed"),
      "Raises InputError for a bad argument of f111sim.<function> (the package's Python checks).");
  py::register_exception_translator(translate);
}

}  // namespace f111::python
