#include <pybind11/stl.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "bindings.h"
#include "f111/common/error.h"
#include "f111/scenario/scenario.h"

namespace f111::python {
namespace {

using json = nlohmann::json;

// The start of a message about the value at `pointer`.
std::string at(const std::string& pointer) {
  std::string text = "f111sim: ";
  text += pointer.empty() ? "/" : pointer;
  return text;
}

json number_to_json(py::handle value, const std::string& pointer) {
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    return py::int_(py::reinterpret_borrow<py::object>(value)).cast<long long>();
  }
  const double number = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!std::isfinite(number)) {
    throw py::value_error(at(pointer) + " = " + std::to_string(number) +
                          ": JSON has no NaN or infinity");
  }
  return number;
}

json mapping_to_json(py::handle value, const std::string& pointer) {
  json object = json::object();
  for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
    if (!py::isinstance<py::str>(key)) {
      throw py::type_error(at(pointer) + ": object keys must be str, got " +
                           std::string(py::repr(key)));
    }
    const auto name = key.cast<std::string>();
    object[name] = to_json_value(item, pointer + "/" + name);
  }
  return object;
}

}  // namespace

json to_json_value(py::handle value, const std::string& pointer) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) return mapping_to_json(value, pointer);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json array = json::array();
    std::size_t index = 0;
    for (py::handle item : value) {
      array.push_back(to_json_value(item, pointer + "/" + std::to_string(index++)));
    }
    return array;
  }
  if (py::isinstance<py::bool_>(value) || py::isinstance<py::int_>(value) ||
      py::isinstance<py::float_>(value) || py::hasattr(value, "__float__")) {
    return number_to_json(value, pointer);
  }
  throw py::type_error(at(pointer) + ": " + std::string(py::repr(value)) +
                       " has no JSON form (use dict, list, str, number, bool or None)");
}

py::object from_json_value(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case json::value_t::number_float:
      return py::float_(value.get<double>());
    case json::value_t::string:
      return py::str(value.get<std::string>());
    case json::value_t::array: {
      py::list list;
      for (const json& item : value) list.append(from_json_value(item));
      return list;
    }
    case json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = from_json_value(item);
      return dict;
    }
    default:
      return py::none();
  }
}

DocumentArgument read_document_argument(py::handle argument) {
  DocumentArgument out;
  if (py::isinstance<py::dict>(argument)) {
    out.document = to_json_value(argument);
    return out;
  }
  const py::object os = py::module_::import("os");
  if (py::isinstance<py::str>(argument) || py::isinstance(argument, os.attr("PathLike"))) {
    out.is_file = true;
    out.file = os.attr("fspath")(argument).cast<std::string>();
    return out;
  }
  throw py::type_error(
      "f111sim: expected a path (str or os.PathLike) to a JSON file or a dict, got " +
      std::string(py::repr(argument)));
}

std::filesystem::path optional_path(py::handle argument) {
  if (argument.is_none()) return {};
  return py::module_::import("os").attr("fspath")(argument).cast<std::string>();
}

void throw_argument_error(const std::string& function, const std::string& argument,
                          const std::string& value, const std::string& allowed) {
  throw InputError(
      InputErrorDetail{"f111sim." + function, argument, value, allowed, "bad argument"});
}

}  // namespace f111::python
