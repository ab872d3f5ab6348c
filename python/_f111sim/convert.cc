#include <fmt/format.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "bindings.h"
#include "f111/common/error.h"
#include "f111/common/input_file.h"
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

// A Python value's JSON form is bad input, as the same text in a file
// would be: a NaN, a container holding itself (it has no finite JSON form:
// the walk would recurse until the stack overflows) or nesting deeper than
// the CLI's check_json_text allows.
[[noreturn]] void refuse(const std::string& pointer, std::string value, std::string allowed,
                         std::string problem) {
  throw InputError(InputErrorDetail{"f111sim (a dict or list argument)",
                                    pointer.empty() ? "/" : pointer, std::move(value),
                                    std::move(allowed), std::move(problem)});
}

json number_to_json(py::handle value, const std::string& pointer) {
  // bool before int: Python's bool is an int.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__")) {
    return py::int_(py::reinterpret_borrow<py::object>(value)).cast<long long>();
  }
  const double number = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!std::isfinite(number)) {
    refuse(pointer, std::string(py::repr(value)), "a finite number", "JSON has no NaN or infinity");
  }
  return number;
}

// The containers being converted, outermost first: a container met again
// on its own path holds itself.
class Walk {
 public:
  json value(py::handle item, const std::string& pointer) {
    if (item.is_none()) return nullptr;
    if (py::isinstance<py::str>(item)) return item.cast<std::string>();
    const bool mapping = py::isinstance<py::dict>(item);
    if (mapping || py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
      enter(item, pointer);
      json out = mapping ? object(item, pointer) : array(item, pointer);
      path_.pop_back();
      return out;
    }
    if (py::isinstance<py::bool_>(item) || py::isinstance<py::int_>(item) ||
        py::isinstance<py::float_>(item) || py::hasattr(item, "__float__")) {
      return number_to_json(item, pointer);
    }
    throw py::type_error(at(pointer) + ": " + std::string(py::repr(item)) +
                         " has no JSON form (use dict, list, str, number, bool or None)");
  }

 private:
  void enter(py::handle item, const std::string& pointer) {
    if (std::find(path_.begin(), path_.end(), item.ptr()) != path_.end()) {
      refuse(pointer, "(the container itself)", "dicts and lists that do not contain themselves",
             "a dict or list that contains itself has no JSON form");
    }
    if (static_cast<int>(path_.size()) >= kMaxJsonDepth) {
      refuse(pointer, fmt::format("nesting deeper than {}", kMaxJsonDepth),
             fmt::format("at most {} nested dicts and lists (as in a JSON file)", kMaxJsonDepth),
             "nested too deep");
    }
    path_.push_back(item.ptr());
  }

  json object(py::handle item, const std::string& pointer) {
    json out = json::object();
    for (const auto& [key, member] : py::reinterpret_borrow<py::dict>(item)) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error(at(pointer) + ": object keys must be str, got " +
                             std::string(py::repr(key)));
      }
      const auto name = key.cast<std::string>();
      out[name] = value(member, pointer + "/" + name);
    }
    return out;
  }

  json array(py::handle item, const std::string& pointer) {
    json out = json::array();
    std::size_t index = 0;
    for (py::handle member : item) {
      out.push_back(value(member, pointer + "/" + std::to_string(index++)));
    }
    return out;
  }

  std::vector<PyObject*> path_;
};

}  // namespace

json to_json_value(py::handle value, const std::string& pointer) {
  return Walk().value(value, pointer);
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

std::filesystem::path prepare_out_folder(const std::string& function,
                                         const std::filesystem::path& out) {
  std::error_code error;
  if (std::filesystem::exists(out, error) && !std::filesystem::is_directory(out, error)) {
    throw InputError(InputErrorDetail{"f111sim." + function, "out", out.string(),
                                      "a folder (created if missing)",
                                      "exists and is not a folder"});
  }
  std::filesystem::create_directories(out, error);
  if (error) {
    throw InputError(InputErrorDetail{"f111sim." + function, "out", out.string(),
                                      "a folder that exists or can be created", error.message()});
  }
  return out;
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
