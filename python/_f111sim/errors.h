#pragma once

// The module's exception classes (docs/python.md, "Errors"): InputError
// (a ValueError) with the fields of f111::InputErrorDetail and, for a
// scenario, every problem; ComputationError (a RuntimeError) and its
// TrimError, which carries the trim's status, message and summary.

#include <pybind11/pybind11.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "f111/scenario/scenario_problem.h"
#include "f111/trim/trim.h"

namespace f111::python {

namespace py = pybind11;

// Thrown by the trim binding for a trim that did not converge; the
// translator raises the module's TrimError from it.
class TrimFailure : public std::runtime_error {
 public:
  explicit TrimFailure(const TrimSummary& summary);
  const TrimSummary& summary() const { return summary_; }

 private:
  TrimSummary summary_;
};

// A problem and the file (or "<dict>") it is in, as the module's Problem.
struct ProblemRecord {
  ScenarioProblem problem;
  std::string file;
};
py::object make_problem(const std::filesystem::path& file, const ScenarioProblem& problem);

}  // namespace f111::python
