#include "f111/batch/matrix.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "f111/common/error.h"
#include "f111/common/input_file.h"
#include "f111/common/units.h"
#include "f111/io/sample.h"
#include "f111/scenario/scenario.h"

namespace f111 {
namespace {

using json = nlohmann::json;
using Pointer = json::json_pointer;
using Problems = std::vector<ScenarioProblem>;

constexpr std::array<std::string_view, 10> kMatrixKeys = {
    "$schema",      "title",   "description", "base",   "axes",
    "include_only", "exclude", "figures",     "tables", "plots"};
constexpr std::array<std::string_view, 5> kAxisKeys = {"name", "pointer", "values", "patches",
                                                       "labels"};
constexpr std::array<std::string_view, 6> kFigureKeys = {"name", "manoeuvre", "column",
                                                         "at",   "units",     "difference"};
constexpr std::array<std::string_view, 6> kEventKeys = {"column",   "crosses", "direction",
                                                        "extremum", "time_s",  "from_manoeuvre"};
constexpr std::array<std::string_view, 3> kEventKinds = {"crosses", "extremum", "time_s"};
constexpr std::array<std::string_view, 3> kDirections = {"either", "up", "down"};
constexpr std::array<std::string_view, 2> kExtrema = {"max", "min"};
constexpr std::array<std::string_view, 7> kTableKeys = {"name",  "title", "rows",  "columns",
                                                        "cells", "where", "digits"};
constexpr std::array<std::string_view, 2> kCellKeys = {"figure", "heading"};
constexpr std::array<std::string_view, 2> kPlotKeys = {"script", "args"};
// The most decimals a table cell may show (format_value writes 10 digits).
constexpr int kMaxTableDigits = 9;
// A bound on the cases a matrix may make (each a flight and a folder): the
// product of the axes' sizes is checked against it before any is made, so
// that a few long axes cannot exhaust the memory or the int ordinals.
constexpr double kMaxMatrixCases = 100000;

// A figure's "units": what a column in the unit its name ends with
// (tas_mps: mps) may be converted to, and the factor.
struct UnitConversion {
  std::string_view from;
  std::string_view to;
  double scale;
};
constexpr std::array<UnitConversion, 8> kUnitConversions = {{
    {"mps", "kn", 1.0 / kMpsPerKnot},
    {"m", "ft", kFeetPerMetre},
    {"m", "nmi", 1.0 / kMetresPerNauticalMile},
    {"ft", "m", kMetresPerFoot},
    {"rad", "deg", kDegPerRad},
    {"deg", "rad", kRadPerDeg},
    {"kg", "lb", 1.0 / kKgPerPound},
    {"N", "lbf", 1.0 / kNewtonsPerPoundForce},
}};
// Columns of index.csv besides the axes and figures (batch_run.cc).
constexpr std::array<std::string_view, 3> kIndexColumns = {"case_id", "status", "reason"};

// Case ids list this many digits of the ordinal at least, so that a folder
// listing sorts in case order for matrices of up to 999 cases.
constexpr int kMinOrdinalWidth = 3;
// A problem shared by many cases names this many of them and counts the rest.
constexpr std::size_t kCasesNamedPerProblem = 4;

template <std::size_t N>
std::string joined(const std::array<std::string_view, N>& names) {
  std::string text;
  for (std::string_view name : names) {
    if (!text.empty()) text += ", ";
    text += name;
  }
  return text;
}

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string value_text(const json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string child(const std::string& path, std::string_view key) {
  return (Pointer(path) / std::string(key)).to_string();
}

std::string child(const std::string& path, std::size_t index) {
  return (Pointer(path) / index).to_string();
}

template <std::size_t N>
void check_keys(const json& object, const std::string& path,
                const std::array<std::string_view, N>& allowed, Problems& problems) {
  for (const auto& [key, value] : object.items()) {
    if (!contains(allowed, key)) {
      problems.push_back({child(path, key), fmt::format("unknown key '{}'", key), joined(allowed)});
    }
  }
}

// A non-empty string field, or a problem saying what it is for.
std::string read_name(const json& object, const std::string& path, std::string_view key,
                      const std::string& allowed, Problems& problems) {
  const std::string name(key);
  if (object.contains(name) && object[name].is_string() &&
      !object[name].get<std::string>().empty()) {
    return object[name].get<std::string>();
  }
  problems.push_back(
      {child(path, key),
       object.contains(name) ? object[name].dump() + " is not a non-empty string" : "missing",
       allowed});
  return {};
}

std::string read_text(const std::filesystem::path& file) {
  return read_input_file(file, "a readable JSON file", kMaxScenarioFileBytes);
}

struct Base {
  json document;
  std::filesystem::path source;
  bool ok = false;
};

Base read_base(const json& document, const std::filesystem::path& source, Problems& problems) {
  const std::string allowed =
      "a scenario file path relative to the matrix file's folder, or a scenario object";
  Base base;
  if (!document.contains("base")) {
    problems.push_back({"/base", "missing", allowed});
    return base;
  }
  const json& value = document["base"];
  if (value.is_object()) {
    return {value, source, true};
  }
  if (!value.is_string()) {
    problems.push_back(
        {"/base", fmt::format("{} is not a file name or object", value.dump()), allowed});
    return base;
  }
  base.source = source.parent_path() / value.get<std::string>();
  if (!std::filesystem::is_regular_file(base.source)) {
    problems.push_back(
        {"/base", fmt::format("'{}' is not a readable file", base.source.string()), allowed});
    return base;
  }
  Problems base_problems;
  try {
    base.document = parse_scenario_text(read_text(base.source), base.source, base_problems);
  } catch (const ScenarioError& error) {
    base_problems.insert(base_problems.end(), error.problems().begin(), error.problems().end());
  } catch (const InputError& error) {
    base_problems.push_back({"", error.detail().problem, error.detail().allowed, 0, 0});
  }
  for (const ScenarioProblem& problem : base_problems) {
    problems.push_back({"/base", format_scenario_problem(base.source, problem),
                        "a valid scenario file (docs/scenarios.md)"});
  }
  base.ok = base_problems.empty();
  return base;
}

// A pointer that parses and names a field the base has; the problem names
// the axis, the pointer and the base file otherwise.
bool check_pointer(const std::string& text, const std::string& path, const std::string& axis,
                   const Base& base, Problems& problems) {
  const std::string allowed =
      "an RFC 6901 pointer to a field the base scenario has, e.g. /aircraft/mass_kg or "
      "/manoeuvres/0/delay_s (give the field in the base first)";
  try {
    const Pointer pointer(text);
    if (base.ok && !base.document.contains(pointer)) {
      problems.push_back({path,
                          fmt::format("axis '{}': pointer '{}' does not resolve in the base {}",
                                      axis, text, base.source.string()),
                          allowed});
      return false;
    }
    return true;
  } catch (const json::exception& error) {
    problems.push_back(
        {path, fmt::format("axis '{}': '{}' is not a JSON pointer ({})", axis, text, error.what()),
         allowed});
    return false;
  }
}

constexpr std::array<std::string_view, 2> kRangeKeys = {"from", "count"};
// Whole numbers up to 2^53 are exact in a double and in every JSON reader.
constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;
constexpr std::string_view kRangeAllowed =
    "{\"from\": a whole number >= 0, \"count\": a whole number >= 1}, at most 100000 values, "
    "the last at most 2^53";

// `"values": {"from": N, "count": M}`: the M whole numbers N, N+1, ...
// (e.g. the seeds of a Monte Carlo axis).
std::vector<json> read_value_range(const json& range, const std::string& path, Problems& problems) {
  const std::size_t before = problems.size();
  check_keys(range, path, kRangeKeys, problems);
  auto whole = [&](std::string_view key, std::int64_t least) -> std::int64_t {
    const std::string name(key);
    // 3e9 is a whole number as much as 3000000000 is (as in a scenario's
    // integer keys); the double compares exactly up to 2^53.
    const json* value = range.contains(name) ? &range[name] : nullptr;
    bool ok = false;
    if (value != nullptr && value->is_number_unsigned()) {
      ok = value->get<std::uint64_t>() <= static_cast<std::uint64_t>(kMaxExactInteger) &&
           value->get<std::int64_t>() >= least;
    } else if (value != nullptr && value->is_number_integer()) {
      ok = value->get<std::int64_t>() >= least && value->get<std::int64_t>() <= kMaxExactInteger;
    } else if (value != nullptr && value->is_number_float()) {
      const double number = value->get<double>();
      ok = std::floor(number) == number && number >= static_cast<double>(least) &&
           number <= static_cast<double>(kMaxExactInteger);
    }
    if (!ok) {
      problems.push_back({child(path, key),
                          range.contains(name) ? range[name].dump() + " is not allowed" : "missing",
                          std::string(kRangeAllowed)});
      return 0;
    }
    return value->is_number_float() ? static_cast<std::int64_t>(value->get<double>())
                                    : value->get<std::int64_t>();
  };
  const std::int64_t from = whole("from", 0);
  const std::int64_t count = whole("count", 1);
  if (problems.size() != before) return {};
  if (static_cast<double>(count) > kMaxMatrixCases || from + count - 1 > kMaxExactInteger) {
    problems.push_back({path, fmt::format("{} values from {} is too many", count, from),
                        std::string(kRangeAllowed)});
    return {};
  }
  std::vector<json> values;
  for (std::int64_t k = 0; k < count; ++k) values.emplace_back(from + k);
  return values;
}

std::vector<json> read_axis_values(const json& object, const std::string& key,
                                   const std::string& path, Problems& problems) {
  if (key == "values" && object[key].is_object()) {
    return read_value_range(object[key], child(path, key), problems);
  }
  if (!object[key].is_array() || object[key].empty()) {
    problems.push_back({child(path, key),
                        fmt::format("{} is not a non-empty array", object[key].dump()),
                        key == "values" ? "an array of scenario values, or a range {\"from\": N, "
                                          "\"count\": M} of whole numbers"
                                        : "an array of objects {pointer: value, ...}"});
    return {};
  }
  return object[key].get<std::vector<json>>();
}

void check_patches(const MatrixAxis& axis, const std::string& path, const Base& base,
                   Problems& problems) {
  for (std::size_t j = 0; j < axis.values.size(); ++j) {
    const std::string patch_path = child(child(path, "patches"), j);
    if (!axis.values[j].is_object() || axis.values[j].empty()) {
      problems.push_back({patch_path, fmt::format("{} is not a patch", axis.values[j].dump()),
                          "an object {pointer: value, ...} with at least one pointer"});
      continue;
    }
    for (const auto& [pointer, value] : axis.values[j].items()) {
      check_pointer(pointer, child(patch_path, pointer), axis.name, base, problems);
    }
  }
}

std::vector<std::string> default_labels(const MatrixAxis& axis) {
  std::vector<std::string> labels;
  for (std::size_t j = 0; j < axis.values.size(); ++j) {
    const json& value = axis.values[j];
    const bool scalar = value.is_string() || value.is_number() || value.is_boolean();
    labels.push_back(!axis.is_patch() && scalar ? value_text(value) : std::to_string(j + 1));
  }
  return labels;
}

void read_labels(const json& object, const std::string& path, MatrixAxis& axis,
                 Problems& problems) {
  const std::string allowed =
      fmt::format("an array of {} distinct strings, one per value", axis.values.size());
  if (!object.contains("labels")) {
    axis.labels = default_labels(axis);
  } else if (const json& labels = object["labels"];
             !labels.is_array() || labels.size() != axis.values.size() ||
             !std::all_of(labels.begin(), labels.end(),
                          [](const json& label) { return label.is_string(); })) {
    problems.push_back({child(path, "labels"),
                        fmt::format("{} is not one string per value", labels.dump()), allowed});
    return;
  } else {
    axis.labels = labels.get<std::vector<std::string>>();
  }
  const std::set<std::string> distinct(axis.labels.begin(), axis.labels.end());
  if (distinct.size() != axis.labels.size()) {
    problems.push_back(
        {child(path, "labels"),
         fmt::format("axis '{}': labels {} are not distinct", axis.name, json(axis.labels).dump()),
         allowed + " (give \"labels\" when values repeat)"});
  }
}

MatrixAxis read_axis(const json& object, const std::string& path, const Base& base,
                     Problems& problems) {
  MatrixAxis axis;
  if (!object.is_object()) {
    problems.push_back({path, fmt::format("{} is not an axis", object.dump()),
                        "an object with name and either pointer + values or patches"});
    return axis;
  }
  check_keys(object, path, kAxisKeys, problems);
  axis.name = read_name(object, path, "name",
                        "a non-empty string naming the axis (an index column)", problems);
  const bool has_pointer = object.contains("pointer");
  const bool has_patches = object.contains("patches");
  if (has_pointer == has_patches) {
    problems.push_back(
        {path,
         fmt::format("axis '{}' has {}", axis.name,
                     has_pointer ? "both pointer and patches" : "neither pointer nor patches"),
         "\"pointer\" with \"values\", or \"patches\" (linked fields)"});
    return axis;
  }
  if (has_pointer) {
    if (!object["pointer"].is_string()) {
      problems.push_back({child(path, "pointer"), object["pointer"].dump() + " is not a string",
                          "a JSON pointer such as /aircraft/mass_kg"});
      return axis;
    }
    axis.pointer = object["pointer"].get<std::string>();
    if (axis.pointer.empty()) {
      problems.push_back({child(path, "pointer"), "the whole document cannot be an axis",
                          "a pointer to a field, e.g. /aircraft/mass_kg"});
      return axis;
    }
    check_pointer(axis.pointer, child(path, "pointer"), axis.name, base, problems);
    if (!object.contains("values")) {
      problems.push_back({child(path, "values"), "missing", "an array of scenario values"});
      return axis;
    }
    axis.values = read_axis_values(object, "values", path, problems);
  } else {
    if (object.contains("values")) {
      problems.push_back({child(path, "values"), "a patch axis takes no values",
                          "patches alone (each an object {pointer: value, ...})"});
    }
    axis.values = read_axis_values(object, "patches", path, problems);
    check_patches(axis, path, base, problems);
  }
  if (!axis.values.empty()) read_labels(object, path, axis, problems);
  return axis;
}

std::vector<MatrixAxis> read_axes(const json& document, const Base& base, Problems& problems) {
  std::vector<MatrixAxis> axes;
  if (!document.contains("axes") || !document["axes"].is_array() || document["axes"].empty()) {
    problems.push_back(
        {"/axes",
         document.contains("axes") ? document["axes"].dump() + " is not a list" : "missing",
         "a non-empty array of axes"});
    return axes;
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < document["axes"].size(); ++i) {
    const std::string path = child("/axes", i);
    MatrixAxis axis = read_axis(document["axes"][i], path, base, problems);
    if (!axis.name.empty() && !names.insert(axis.name).second) {
      problems.push_back({child(path, "name"), fmt::format("axis name '{}' repeats", axis.name),
                          "distinct axis names"});
    }
    if (contains(kIndexColumns, axis.name)) {
      problems.push_back({child(path, "name"),
                          fmt::format("axis name '{}' is an index column", axis.name),
                          "any name but " + joined(kIndexColumns)});
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::optional<std::size_t> axis_index(const std::vector<MatrixAxis>& axes, std::string_view name) {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i].name == name) return i;
  }
  return std::nullopt;
}

std::string axis_names(const std::vector<MatrixAxis>& axes) {
  std::string text;
  for (const MatrixAxis& axis : axes) text += (text.empty() ? "" : ", ") + axis.name;
  return text;
}

MatrixRule::Term read_term(const std::string& name, const json& value, const std::string& path,
                           const std::vector<MatrixAxis>& axes, Problems& problems) {
  const std::optional<std::size_t> axis = axis_index(axes, name);
  if (!axis) {
    problems.push_back(
        {path, fmt::format("'{}' is not an axis", name), "an axis name: " + axis_names(axes)});
    return {};
  }
  const std::vector<std::string>& known = axes[*axis].labels;
  const std::string allowed =
      "a label of axis '" + name + "' or an array of them: " + json(known).dump();
  MatrixRule::Term term{*axis, {}};
  const json labels = value.is_array() ? value : json::array({value});
  for (const json& label : labels) {
    if (!label.is_string() ||
        std::find(known.begin(), known.end(), label.get<std::string>()) == known.end()) {
      problems.push_back(
          {path, fmt::format("{} is not a label of axis '{}'", label.dump(), name), allowed});
      continue;
    }
    term.labels.push_back(label.get<std::string>());
  }
  return term;
}

std::vector<MatrixRule> read_rules(const json& document, const std::string& key,
                                   const std::vector<MatrixAxis>& axes, Problems& problems) {
  std::vector<MatrixRule> rules;
  if (!document.contains(key)) return rules;
  const std::string path = "/" + key;
  const std::string allowed =
      "an array of objects {axis name: label or [labels], ...} (docs/batch.md)";
  if (!document[key].is_array()) {
    problems.push_back({path, document[key].dump() + " is not an array", allowed});
    return rules;
  }
  for (std::size_t i = 0; i < document[key].size(); ++i) {
    const json& object = document[key][i];
    if (!object.is_object() || object.empty()) {
      problems.push_back({child(path, i), object.dump() + " is not a rule", allowed});
      continue;
    }
    MatrixRule rule;
    for (const auto& [name, value] : object.items()) {
      rule.terms.push_back(read_term(name, value, child(child(path, i), name), axes, problems));
    }
    rules.push_back(std::move(rule));
  }
  return rules;
}

bool is_column(std::string_view name) {
  for (const Column& column : all_columns()) {
    if (column.name == name) return true;
  }
  return false;
}

std::string column_unit(std::string_view column) {
  const std::size_t underscore = column.rfind('_');
  return underscore == std::string_view::npos ? std::string()
                                              : std::string(column.substr(underscore + 1));
}

std::string read_column(const json& object, const std::string& path, Problems& problems) {
  std::string column = read_name(object, path, "column",
                                 "an all.csv column name, e.g. tas_mps, gamma_deg, h_ft "
                                 "(docs/outputs.md)",
                                 problems);
  if (!column.empty() && !is_column(column)) {
    problems.push_back({child(path, "column"), json(column).dump() + " is not an all.csv column",
                        "an all.csv column name, e.g. tas_mps, gamma_deg, h_ft (docs/outputs.md)"});
    column.clear();
  }
  return column;
}

std::optional<int> read_manoeuvre_number(const json& object, const std::string& path,
                                         std::string_view key, Problems& problems) {
  const std::string name(key);
  if (object[name].is_number_integer() && object[name].get<int>() >= 1) {
    return object[name].get<int>();
  }
  problems.push_back({child(path, key), object[name].dump() + " is not a manoeuvre number",
                      "the 1-based index of a manoeuvre of the scenario"});
  return std::nullopt;
}

template <std::size_t N>
std::string read_choice(const json& object, const std::string& path, std::string_view key,
                        const std::array<std::string_view, N>& allowed, Problems& problems) {
  const std::string name(key);
  if (object[name].is_string() && contains(allowed, object[name].get<std::string>())) {
    return object[name].get<std::string>();
  }
  problems.push_back({child(path, key), object[name].dump() + " is not allowed", joined(allowed)});
  return std::string(allowed.front());
}

std::optional<double> read_number(const json& object, const std::string& path, std::string_view key,
                                  Problems& problems) {
  const std::string name(key);
  if (object[name].is_number()) return object[name].get<double>();
  problems.push_back({child(path, key), object[name].dump() + " is not a number", "a number"});
  return std::nullopt;
}

CrossingDirection direction_of(std::string_view text) {
  if (text == "up") return CrossingDirection::kUp;
  if (text == "down") return CrossingDirection::kDown;
  return CrossingDirection::kEither;
}

// {"column", "crosses", "direction"?, "from_manoeuvre"?}, {"column",
// "extremum", "from_manoeuvre"?} or {"time_s"} (t_s crossing upward).
FigureEvent read_event(const json& object, const std::string& path, Problems& problems) {
  FigureEvent event;
  const std::string allowed =
      "an object with one of crosses (with column, optional direction), extremum (with "
      "column) or time_s, and optional from_manoeuvre";
  if (!object.is_object()) {
    problems.push_back({path, object.dump() + " is not an event", allowed});
    return event;
  }
  check_keys(object, path, kEventKeys, problems);
  const auto kinds = std::count_if(kEventKinds.begin(), kEventKinds.end(),
                                   [&](std::string_view kind) { return object.contains(kind); });
  if (kinds != 1) {
    problems.push_back({path, "needs exactly one of " + joined(kEventKinds), allowed});
    return event;
  }
  if (object.contains("from_manoeuvre")) {
    event.from_manoeuvre =
        read_manoeuvre_number(object, path, "from_manoeuvre", problems).value_or(0);
  }
  if (object.contains("time_s")) {
    for (std::string_view key : {"column", "direction", "extremum"}) {
      if (object.contains(key)) {
        problems.push_back({child(path, key), "not with time_s", "time_s alone"});
      }
    }
    event.column = "t_s";
    event.level = read_number(object, path, "time_s", problems).value_or(0.0);
    event.direction = CrossingDirection::kUp;
    return event;
  }
  event.column = read_column(object, path, problems);
  if (object.contains("extremum")) {
    if (object.contains("direction")) {
      problems.push_back({child(path, "direction"), "not with extremum", "crosses and direction"});
    }
    event.kind = read_choice(object, path, "extremum", kExtrema, problems) == "max"
                     ? FigureEvent::Kind::kMaximum
                     : FigureEvent::Kind::kMinimum;
    return event;
  }
  event.level = read_number(object, path, "crosses", problems).value_or(0.0);
  if (object.contains("direction")) {
    event.direction = direction_of(read_choice(object, path, "direction", kDirections, problems));
  }
  return event;
}

void read_units(const json& object, const std::string& path, MatrixFigure& figure,
                Problems& problems) {
  figure.units = column_unit(figure.column);
  if (!object.contains("units") || figure.column.empty()) return;
  std::string options = figure.units.empty() ? "none (the column has no unit)" : figure.units;
  for (const UnitConversion& conversion : kUnitConversions) {
    if (conversion.from != figure.units) continue;
    options += ", " + std::string(conversion.to);
    if (object["units"].is_string() && object["units"].get<std::string>() == conversion.to) {
      figure.units = conversion.to;
      figure.scale = conversion.scale;
      return;
    }
  }
  if (!object["units"].is_string() || object["units"].get<std::string>() != figure.units ||
      figure.units.empty()) {
    problems.push_back({child(path, "units"),
                        fmt::format("{} is not a unit column '{}' converts to",
                                    object["units"].dump(), figure.column),
                        options});
  }
}

std::optional<std::size_t> figure_index(const std::vector<MatrixFigure>& figures,
                                        std::string_view name) {
  for (std::size_t i = 0; i < figures.size(); ++i) {
    if (figures[i].name == name) return i;
  }
  return std::nullopt;
}

// {"name", "difference": [a, b]}: a - b of two figures declared before it,
// in the same unit.
void read_difference(const json& object, const std::string& path,
                     const std::vector<MatrixFigure>& earlier, MatrixFigure& figure,
                     Problems& problems) {
  figure.kind = MatrixFigure::Kind::kDifference;
  const std::string allowed = "[minuend, subtrahend]: the names of two figures declared before";
  for (std::string_view key : {"column", "manoeuvre", "at", "units"}) {
    if (object.contains(key)) {
      problems.push_back({child(path, key), "not with difference", "name and difference alone"});
    }
  }
  const json& names = object["difference"];
  if (!names.is_array() || names.size() != 2) {
    problems.push_back({child(path, "difference"), names.dump() + " is not two names", allowed});
    return;
  }
  for (std::size_t k = 0; k < 2; ++k) {
    const std::optional<std::size_t> index =
        names[k].is_string() ? figure_index(earlier, names[k].get<std::string>()) : std::nullopt;
    if (!index) {
      problems.push_back({child(child(path, "difference"), k),
                          names[k].dump() + " is not a figure declared before", allowed});
      return;
    }
    figure.difference[k] = *index;
  }
  const MatrixFigure& minuend = earlier[figure.difference[0]];
  const MatrixFigure& subtrahend = earlier[figure.difference[1]];
  figure.units = minuend.units;
  if (minuend.units != subtrahend.units) {
    problems.push_back({child(path, "difference"),
                        fmt::format("'{}' is in '{}' but '{}' in '{}'", minuend.name, minuend.units,
                                    subtrahend.name, subtrahend.units),
                        "two figures in the same units"});
  }
}

MatrixFigure read_figure(const json& object, const std::string& path,
                         const std::vector<MatrixFigure>& earlier, Problems& problems) {
  MatrixFigure figure;
  if (!object.is_object()) {
    problems.push_back({path, object.dump() + " is not a figure",
                        "an object {name, column, manoeuvre or at, units?} or {name, "
                        "difference}"});
    return figure;
  }
  check_keys(object, path, kFigureKeys, problems);
  figure.name = read_name(object, path, "name", "a non-empty string (an index column)", problems);
  if (object.contains("difference")) {
    read_difference(object, path, earlier, figure, problems);
    return figure;
  }
  figure.column = read_column(object, path, problems);
  if (object.contains("manoeuvre") == object.contains("at")) {
    problems.push_back({path, "needs exactly one of manoeuvre and at",
                        "manoeuvre (its end) or at (an event, docs/batch.md)"});
  } else if (object.contains("at")) {
    figure.kind = MatrixFigure::Kind::kEvent;
    figure.at = read_event(object["at"], child(path, "at"), problems);
  } else {
    figure.manoeuvre = read_manoeuvre_number(object, path, "manoeuvre", problems).value_or(1);
  }
  read_units(object, path, figure, problems);
  return figure;
}

// An optional array of the matrix, each element read by read_one(element,
// path, items so far).
template <typename Item, typename ReadOne>
std::vector<Item> read_list(const json& document, const std::string& key,
                            const std::string& allowed, Problems& problems, ReadOne read_one) {
  std::vector<Item> items;
  if (!document.contains(key)) return items;
  const std::string path = "/" + key;
  if (!document[key].is_array()) {
    problems.push_back({path, document[key].dump() + " is not an array", allowed});
    return items;
  }
  for (std::size_t i = 0; i < document[key].size(); ++i) {
    items.push_back(read_one(document[key][i], child(path, i), items));
  }
  return items;
}

std::vector<MatrixFigure> read_figures(const json& document, const std::vector<MatrixAxis>& axes,
                                       Problems& problems) {
  std::set<std::string> names;
  const auto read_one = [&](const json& object, const std::string& path,
                            const std::vector<MatrixFigure>& earlier) {
    MatrixFigure figure = read_figure(object, path, earlier, problems);
    const bool clashes = contains(kIndexColumns, figure.name) || axis_index(axes, figure.name);
    if (!figure.name.empty() && (!names.insert(figure.name).second || clashes)) {
      problems.push_back({child(path, "name"),
                          fmt::format("figure name '{}' repeats an index column", figure.name),
                          "a name unlike the axes, other figures and " + joined(kIndexColumns)});
    }
    return figure;
  };
  return read_list<MatrixFigure>(document, "figures", "an array of figures (docs/batch.md)",
                                 problems, read_one);
}

std::optional<std::size_t> read_axis_name(const json& object, const std::string& path,
                                          std::string_view key, const std::vector<MatrixAxis>& axes,
                                          Problems& problems) {
  const std::string allowed = "an axis name: " + axis_names(axes);
  const std::string name = read_name(object, path, key, allowed, problems);
  const std::optional<std::size_t> axis = axis_index(axes, name);
  if (!name.empty() && !axis) {
    problems.push_back({child(path, key), fmt::format("'{}' is not an axis", name), allowed});
  }
  return axis;
}

std::vector<MatrixTable::Cell> read_cells(const json& object, const std::string& path,
                                          const std::vector<MatrixFigure>& figures,
                                          Problems& problems) {
  const std::string allowed = "a non-empty array of figure names or objects {figure, heading}";
  std::vector<MatrixTable::Cell> cells;
  if (!object.contains("cells") || !object["cells"].is_array() || object["cells"].empty()) {
    problems.push_back({child(path, "cells"), "missing or not a non-empty array", allowed});
    return cells;
  }
  for (std::size_t i = 0; i < object["cells"].size(); ++i) {
    const std::string cell_path = child(child(path, "cells"), i);
    const json entry =
        object["cells"][i].is_object() ? object["cells"][i] : json{{"figure", object["cells"][i]}};
    check_keys(entry, cell_path, kCellKeys, problems);
    const std::string name = read_name(entry, cell_path, "figure", allowed, problems);
    const std::optional<std::size_t> figure = figure_index(figures, name);
    if (!name.empty() && !figure) {
      problems.push_back(
          {cell_path, fmt::format("'{}' is not a figure of the matrix", name), allowed});
      continue;
    }
    if (figure) {
      cells.push_back({*figure, entry.contains("heading") && entry["heading"].is_string()
                                    ? entry["heading"].get<std::string>()
                                    : name});
    }
  }
  return cells;
}

// Every axis but the rows' and columns' must be fixed to one label, so that
// a cell is one case.
void check_table_axes(const MatrixTable& table, const std::string& path,
                      const std::vector<MatrixAxis>& axes, Problems& problems) {
  if (table.rows_axis == table.columns_axis) {
    problems.push_back({child(path, "columns"), "the same axis as rows", "another axis"});
  }
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (a == table.rows_axis || a == table.columns_axis) continue;
    const auto term = std::find_if(table.where.terms.begin(), table.where.terms.end(),
                                   [&](const MatrixRule::Term& t) { return t.axis == a; });
    const bool fixed =
        axes[a].values.size() == 1 || (term != table.where.terms.end() && term->labels.size() == 1);
    if (!fixed) {
      problems.push_back(
          {child(path, "where"),
           fmt::format("axis '{}' is neither rows, columns nor fixed to one label", axes[a].name),
           "{axis name: label} for every other axis"});
    }
  }
}

bool is_file_stem(const std::string& name) {
  return !name.empty() && name != "index" && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  });
}

MatrixTable read_table(const json& object, const std::string& path, const Matrix& matrix,
                       Problems& problems) {
  MatrixTable table;
  if (!object.is_object()) {
    problems.push_back({path, object.dump() + " is not a table",
                        "an object {name, rows, columns, cells, where?, title?, digits?}"});
    return table;
  }
  check_keys(object, path, kTableKeys, problems);
  table.name =
      read_name(object, path, "name", "a file name stem ([A-Za-z0-9._-], not index)", problems);
  if (!table.name.empty() && !is_file_stem(table.name)) {
    problems.push_back({child(path, "name"),
                        fmt::format("'{}' is not a file name stem", table.name),
                        "letters, digits, '.', '_', '-' (not index)"});
  }
  if (object.contains("title") && object["title"].is_string()) {
    table.title = object["title"].get<std::string>();
  }
  const auto rows = read_axis_name(object, path, "rows", matrix.axes, problems);
  const auto columns = read_axis_name(object, path, "columns", matrix.axes, problems);
  table.cells = read_cells(object, path, matrix.figures, problems);
  if (object.contains("where")) {
    for (const auto& [name, value] : object["where"].items()) {
      table.where.terms.push_back(
          read_term(name, value, child(child(path, "where"), name), matrix.axes, problems));
    }
  }
  if (object.contains("digits")) {
    if (object["digits"].is_number_integer() && object["digits"].get<int>() >= 0 &&
        object["digits"].get<int>() <= kMaxTableDigits) {
      table.digits = object["digits"].get<int>();
    } else {
      problems.push_back({child(path, "digits"), object["digits"].dump() + " is not allowed",
                          fmt::format("a whole number 0 to {}", kMaxTableDigits)});
    }
  }
  if (rows && columns) {
    table.rows_axis = *rows;
    table.columns_axis = *columns;
    check_table_axes(table, path, matrix.axes, problems);
  }
  return table;
}

std::vector<MatrixTable> read_tables(const json& document, const Matrix& matrix,
                                     Problems& problems) {
  std::set<std::string> names;
  const auto read_one = [&](const json& object, const std::string& path,
                            const std::vector<MatrixTable>&) {
    MatrixTable table = read_table(object, path, matrix, problems);
    if (!table.name.empty() && !names.insert(table.name).second) {
      problems.push_back({child(path, "name"), fmt::format("table name '{}' repeats", table.name),
                          "distinct table names"});
    }
    return table;
  };
  return read_list<MatrixTable>(document, "tables", "an array of tables (docs/batch.md)", problems,
                                read_one);
}

MatrixPlot read_plot(const json& object, const std::string& path, Problems& problems) {
  MatrixPlot plot;
  const std::string allowed = "an object {script: file name, args?: [strings]}";
  if (!object.is_object()) {
    problems.push_back({path, object.dump() + " is not a plot", allowed});
    return plot;
  }
  check_keys(object, path, kPlotKeys, problems);
  plot.script = read_name(object, path, "script",
                          "a script's file name (found beside f111sim or in scripts/)", problems);
  if (plot.script.find('/') != std::string::npos) {
    problems.push_back({child(path, "script"), fmt::format("'{}' is a path", plot.script),
                        "a file name alone, e.g. f111sim-plot-study"});
  }
  if (object.contains("args")) {
    const json& args = object["args"];
    if (args.is_array() &&
        std::all_of(args.begin(), args.end(), [](const json& arg) { return arg.is_string(); })) {
      plot.args = args.get<std::vector<std::string>>();
    } else {
      problems.push_back({child(path, "args"), args.dump() + " is not a list of strings", allowed});
    }
  }
  return plot;
}

std::vector<MatrixPlot> read_plots(const json& document, Problems& problems) {
  const auto read_one = [&](const json& object, const std::string& path,
                            const std::vector<MatrixPlot>&) {
    return read_plot(object, path, problems);
  };
  return read_list<MatrixPlot>(document, "plots", "an array of {script, args?}", problems,
                               read_one);
}

// The product of the axes' sizes, in double so that it cannot overflow.
double case_product(const std::vector<MatrixAxis>& axes) {
  double product = 1.0;
  for (const MatrixAxis& axis : axes) product *= static_cast<double>(axis.values.size());
  return product;
}

void check_case_count(const std::vector<MatrixAxis>& axes, Problems& problems) {
  if (axes.empty() || case_product(axes) <= kMaxMatrixCases) return;
  problems.push_back(
      {"/axes",
       fmt::format("the axes make {:.0f} cases (the product of their sizes)", case_product(axes)),
       fmt::format("at most {} cases; split the study into several matrices", kMaxMatrixCases)});
}

Matrix read_matrix(const json& document, const std::filesystem::path& source, Problems& problems) {
  Matrix matrix;
  matrix.source = source;
  if (!document.is_object()) {
    problems.push_back({"", "the matrix is not a JSON object", "an object (docs/batch.md)"});
    return matrix;
  }
  check_keys(document, "", kMatrixKeys, problems);
  if (document.contains("title")) {
    if (document["title"].is_string()) {
      matrix.title = document["title"].get<std::string>();
    } else {
      problems.push_back({"/title", document["title"].dump() + " is not a string", "a string"});
    }
  }
  const Base base = read_base(document, source, problems);
  matrix.base = base.document;
  matrix.base_source = base.source;
  matrix.axes = read_axes(document, base, problems);
  check_case_count(matrix.axes, problems);
  matrix.include_only = read_rules(document, "include_only", matrix.axes, problems);
  matrix.exclude = read_rules(document, "exclude", matrix.axes, problems);
  matrix.figures = read_figures(document, matrix.axes, problems);
  matrix.tables = read_tables(document, matrix, problems);
  matrix.plots = read_plots(document, problems);
  return matrix;
}

bool kept(const Matrix& matrix, const std::vector<std::string>& labels) {
  const auto match = [&](const MatrixRule& rule) { return rule_matches(rule, labels); };
  const bool included = matrix.include_only.empty() ||
                        std::any_of(matrix.include_only.begin(), matrix.include_only.end(), match);
  return included && std::none_of(matrix.exclude.begin(), matrix.exclude.end(), match);
}

// Later axes override earlier ones where they set the same field.
json apply_values(const Matrix& matrix, const std::vector<std::size_t>& value_index) {
  json scenario = matrix.base;
  for (std::size_t a = 0; a < matrix.axes.size(); ++a) {
    const MatrixAxis& axis = matrix.axes[a];
    const json& value = axis.values[value_index[a]];
    if (!axis.is_patch()) {
      scenario[Pointer(axis.pointer)] = value;
      continue;
    }
    for (const auto& [pointer, field] : value.items()) {
      scenario[Pointer(pointer)] = field;
    }
  }
  return scenario;
}

// The combinations in product order: the last axis varies fastest.
bool next_combination(const std::vector<MatrixAxis>& axes, std::vector<std::size_t>& index) {
  for (std::size_t a = axes.size(); a-- > 0;) {
    if (++index[a] < axes[a].values.size()) return true;
    index[a] = 0;
  }
  return false;
}

std::string case_list(const std::vector<std::string>& ids) {
  std::string text;
  for (std::size_t i = 0; i < std::min(ids.size(), kCasesNamedPerProblem); ++i) {
    text += (i == 0 ? "" : ", ") + ids[i];
  }
  if (ids.size() > kCasesNamedPerProblem) {
    text += fmt::format(" and {} more", ids.size() - kCasesNamedPerProblem);
  }
  return text;
}

int manoeuvre_count(const json& scenario) {
  return scenario.contains("manoeuvres") && scenario["manoeuvres"].is_array()
             ? static_cast<int>(scenario["manoeuvres"].size())
             : 0;
}

// The manoeuvre a figure needs the case to have, and where the matrix says so.
std::pair<std::string, int> figure_manoeuvre(const MatrixFigure& figure, const std::string& path) {
  switch (figure.kind) {
    case MatrixFigure::Kind::kManoeuvreEnd:
      return {child(path, "manoeuvre"), figure.manoeuvre};
    case MatrixFigure::Kind::kEvent:
      return {child(child(path, "at"), "from_manoeuvre"), figure.at.from_manoeuvre};
    case MatrixFigure::Kind::kDifference:
      break;
  }
  return {path, 0};
}

// Each generated scenario checked as a scenario file; a problem shared by
// several cases is reported once with the cases named.
void check_cases(const Matrix& matrix, Problems& problems) {
  const std::vector<BatchCase> cases = expand_cases(matrix);
  if (cases.empty()) {
    problems.push_back({"/include_only", "no combination of the axes is left after the rules",
                        "include_only and exclude rules that keep at least one case"});
    return;
  }
  using Key = std::tuple<std::string, std::string, std::string>;
  std::map<Key, std::vector<std::string>> by_problem;
  std::vector<Key> order;
  const auto note = [&](Key key, const std::string& id) {
    auto [it, inserted] = by_problem.try_emplace(key);
    if (inserted) order.push_back(key);
    it->second.push_back(id);
  };
  for (const BatchCase& c : cases) {
    for (const ScenarioProblem& problem : validate_scenario(c.scenario, matrix.base_source)) {
      note({problem.path, problem.message, problem.allowed}, c.id);
    }
    for (std::size_t f = 0; f < matrix.figures.size(); ++f) {
      const auto [where, manoeuvre] = figure_manoeuvre(matrix.figures[f], child("/figures", f));
      if (manoeuvre > manoeuvre_count(c.scenario)) {
        note({where,
              fmt::format("figure '{}' asks for manoeuvre {} of {}", matrix.figures[f].name,
                          manoeuvre, manoeuvre_count(c.scenario)),
              "a manoeuvre index the case's scenario has"},
             c.id);
      }
    }
  }
  for (const Key& key : order) {
    const std::vector<std::string>& ids = by_problem[key];
    problems.push_back({std::get<0>(key),
                        fmt::format("{} {}: {}", ids.size() == 1 ? "case" : "cases", case_list(ids),
                                    std::get<1>(key)),
                        std::get<2>(key)});
  }
}

}  // namespace

bool rule_matches(const MatrixRule& rule, const std::vector<std::string>& labels) {
  return std::all_of(rule.terms.begin(), rule.terms.end(), [&](const MatrixRule::Term& term) {
    return std::find(term.labels.begin(), term.labels.end(), labels[term.axis]) !=
           term.labels.end();
  });
}

std::vector<ScenarioProblem> validate_matrix(const json& document,
                                             const std::filesystem::path& source) {
  Problems problems;
  const Matrix matrix = read_matrix(document, source, problems);
  if (problems.empty()) check_cases(matrix, problems);
  return problems;
}

Matrix parse_matrix(const json& document, const std::filesystem::path& source) {
  Problems problems;
  Matrix matrix = read_matrix(document, source, problems);
  if (!problems.empty()) throw ScenarioError(source, std::move(problems));
  return matrix;
}

Matrix load_matrix(const std::filesystem::path& file, bool check_cases_too) {
  Problems problems;
  const json document = parse_scenario_text(
      read_input_file(file, "a readable matrix file (JSON, docs/batch.md)", kMaxScenarioFileBytes),
      file, problems);
  if (!check_cases_too) {
    if (!problems.empty()) throw ScenarioError(file, std::move(problems));
    return parse_matrix(document, file);
  }
  // validate_matrix's problems, from one reading of the matrix (and its base).
  Problems more;
  Matrix matrix = read_matrix(document, file, more);
  if (more.empty()) check_cases(matrix, more);
  problems.insert(problems.end(), more.begin(), more.end());
  if (!problems.empty()) throw ScenarioError(file, std::move(problems));
  return matrix;
}

std::string make_case_id(int ordinal, int ordinal_width, const std::vector<std::string>& labels) {
  std::string id = fmt::format("{:0{}d}", ordinal, ordinal_width);
  for (const std::string& label : labels) {
    id += '-';
    for (char c : label) {
      const bool safe =
          std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '+';
      id += safe ? c : '_';
    }
  }
  return id;
}

std::vector<BatchCase> expand_cases(const Matrix& matrix) {
  std::vector<BatchCase> cases;
  if (matrix.axes.empty() || case_product(matrix.axes) > kMaxMatrixCases) return cases;
  for (const MatrixAxis& axis : matrix.axes) {
    if (axis.values.empty() || axis.labels.size() != axis.values.size()) return cases;
  }
  std::vector<std::size_t> index(matrix.axes.size(), 0);
  do {
    std::vector<std::string> labels;
    for (std::size_t a = 0; a < matrix.axes.size(); ++a) {
      labels.push_back(matrix.axes[a].labels[index[a]]);
    }
    if (kept(matrix, labels)) {
      cases.push_back({0, {}, index, std::move(labels), apply_values(matrix, index)});
    }
  } while (next_combination(matrix.axes, index));
  const int width =
      std::max(kMinOrdinalWidth, static_cast<int>(std::to_string(cases.size()).size()));
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cases[i].ordinal = static_cast<int>(i + 1);
    cases[i].id = make_case_id(cases[i].ordinal, width, cases[i].labels);
  }
  return cases;
}

Shard parse_shard(std::string_view text, std::string_view option) {
  Shard shard;
  const std::size_t slash = text.find('/');
  const auto number = [](std::string_view part, int& value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    return error == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const bool ok = slash != std::string_view::npos && number(text.substr(0, slash), shard.index) &&
                  number(text.substr(slash + 1), shard.count) && shard.count >= 1 &&
                  shard.count <= kMaxShards && shard.index >= 1 && shard.index <= shard.count;
  if (!ok) {
    throw InputError(
        {.source = "command line",
         .field = std::string(option),
         .value = std::string(text),
         .allowed = fmt::format("K/N with whole numbers 1 <= K <= N <= {}, e.g. 3/8", kMaxShards),
         .problem = "not a shard"});
  }
  return shard;
}

std::vector<BatchCase> select_shard(const std::vector<BatchCase>& cases, Shard shard) {
  std::vector<BatchCase> selected;
  for (std::size_t i = static_cast<std::size_t>(shard.index - 1); i < cases.size();
       i += static_cast<std::size_t>(shard.count)) {
    selected.push_back(cases[i]);
  }
  return selected;
}

}  // namespace f111
