#include <pybind11/pybind11.h>

#include "bindings.h"
#include "f111/build_config.h"

PYBIND11_MODULE(_f111sim, module) {
  module.doc() =
      "f111sim's C++ library (trim, linearize, fly, validate, batch) for Python; import the "
      "package "
      "f111sim, not this module (docs/python.md).";
  module.attr("__version__") = f111::build_config::kVersion;
  f111::python::bind_errors(module);
  f111::python::bind_trim(module);
  f111::python::bind_linearize(module);
  f111::python::bind_run(module);
  f111::python::bind_batch(module);
  f111::python::bind_flight(module);
}
