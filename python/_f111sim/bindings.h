#pragma once

// The pieces of the _f111sim extension module (docs/python.md), each
// registering its functions on the module.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace f111::python {

namespace py = pybind11;

void bind_errors(py::module_& module);
void bind_trim(py::module_& module);
void bind_linearize(py::module_& module);
void bind_run(py::module_& module);
void bind_batch(py::module_& module);
void bind_flight(py::module_& module);

// JSON values to and from Python objects: dict, list, str, float, int,
// bool and None (NumPy scalars as numbers). Throws py::type_error naming
// the JSON pointer of a value with no JSON form.
nlohmann::json to_json_value(py::handle value, const std::string& pointer = "");
py::object from_json_value(const nlohmann::json& value);

// A scenario or matrix argument: a path (str or os.PathLike) to a JSON
// file, or a dict holding the document itself.
struct DocumentArgument {
  bool is_file = false;
  std::filesystem::path file;  // when is_file
  nlohmann::json document;     // when not
};
DocumentArgument read_document_argument(py::handle argument);

// The source named in messages for a document given as a dict; relative
// paths in it (data_dir, track_file, base) resolve against the working
// folder.
inline const std::filesystem::path kDictSource = "<dict>";

// An optional path argument (None or "" for none).
std::filesystem::path optional_path(py::handle argument);
// An `out` argument made ready for writing: an existing file or a folder
// that cannot be created is an InputError naming f111sim.<function>'s out.
std::filesystem::path prepare_out_folder(const std::string& function,
                                         const std::filesystem::path& out);

// Raises the module's InputError for a bad argument of a binding function.
[[noreturn]] void throw_argument_error(const std::string& function, const std::string& argument,
                                       const std::string& value, const std::string& allowed);

// A read-only 1-D array owning `values` (moved, not copied).
py::array owning_array(std::vector<double>&& values);

}  // namespace f111::python
