#include "f111/scenario/object_shape.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace f111 {

namespace {

using nlohmann::json;

std::string lower(const std::string& word) {
  std::string out = word;
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    previous[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// A key written without its unit suffix ("sweep" for "sweep_deg") or with
// extra words ("mach_number" for "mach") is as good as a one-letter typo.
constexpr std::size_t kMinPrefixLength = 3;

bool prefix_related(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() < b.size() ? a : b;
  const std::string& longer = a.size() < b.size() ? b : a;
  return shorter.size() >= kMinPrefixLength && longer.compare(0, shorter.size(), shorter) == 0;
}

std::string number_text(double value) { return fmt::format("{}", value); }

std::string range_text(const NumberRange& r) {
  if (r.minimum && r.maximum) {
    return fmt::format("from {} to {}", number_text(*r.minimum), number_text(*r.maximum));
  }
  std::vector<std::string> parts;
  if (r.minimum) {
    parts.push_back(">= " + number_text(*r.minimum));
  }
  if (r.exclusive_minimum) {
    parts.push_back("> " + number_text(*r.exclusive_minimum));
  }
  if (r.maximum) {
    parts.push_back("<= " + number_text(*r.maximum));
  }
  if (r.exclusive_maximum) {
    parts.push_back("< " + number_text(*r.exclusive_maximum));
  }
  std::string text;
  for (const auto& part : parts) {
    text += (text.empty() ? "" : " and ") + part;
  }
  return text;
}

std::string in_quotes(const std::string& word) {
  std::string text(1, '"');
  text.append(word);
  text.push_back('"');
  return text;
}

std::vector<std::string> in_quotes_all(const std::vector<std::string>& words) {
  std::vector<std::string> out;
  for (const auto& w : words) {
    out.push_back(in_quotes(w));
  }
  return out;
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string nearest = nearest_name(word, candidates);
  return nearest.empty() ? std::string() : " (did you mean " + in_quotes(nearest) + "?)";
}

void add_problem(std::vector<ScenarioProblem>& problems, std::string path, std::string message,
                 std::string allowed) {
  problems.push_back({std::move(path), std::move(message), std::move(allowed), 0, 0});
}

void wrong_type(const json& value, const ValueRule& rule, const std::string& pointer,
                const char* expected, std::vector<ScenarioProblem>& problems) {
  add_problem(problems, pointer,
              std::string("expected ") + expected + ", got " + describe_json_value(value),
              describe_allowed(rule));
}

bool check_range(double number, const ValueRule& rule, const std::string& pointer,
                 std::vector<ScenarioProblem>& problems) {
  if (rule.range.contains(number)) {
    return true;
  }
  const std::string unit = rule.unit.empty() ? std::string() : " " + rule.unit;
  add_problem(problems, pointer, number_text(number) + unit + " is out of range",
              describe_allowed(rule));
  return false;
}

// The largest magnitude of an "integer" key without a range of its own:
// one that fits the int it is read into.
constexpr double kMaxInteger = 2147483647.0;
// Whole numbers up to 2^53 are exact in a double and in every JSON reader.
constexpr double kMaxExactInteger = 9007199254740992.0;

// A key whose range bounds it both ways within 2^53 (a turbulence seed, 0
// to 2^53) takes any whole number in it; the others fit an int.
double integer_limit(const ValueRule& rule) {
  const NumberRange& r = rule.range;
  if (r.minimum && r.maximum && *r.maximum <= kMaxExactInteger && *r.minimum >= -kMaxExactInteger) {
    return std::max({std::abs(*r.minimum), std::abs(*r.maximum), kMaxInteger});
  }
  return kMaxInteger;
}

bool is_integral(const json& value, const ValueRule& rule) {
  const double limit = integer_limit(rule);
  if (value.is_number_integer()) {
    return std::abs(value.get<double>()) <= limit;
  }
  if (value.is_number_float()) {
    const double v = value.get<double>();
    return std::floor(v) == v && std::abs(v) <= limit;
  }
  return false;
}

void put_range(json& schema, const NumberRange& r) {
  if (r.minimum) {
    schema["minimum"] = *r.minimum;
  }
  if (r.maximum) {
    schema["maximum"] = *r.maximum;
  }
  if (r.exclusive_minimum) {
    schema["exclusiveMinimum"] = *r.exclusive_minimum;
  }
  if (r.exclusive_maximum) {
    schema["exclusiveMaximum"] = *r.exclusive_maximum;
  }
}

bool is_known(const std::string& key, const std::vector<FieldShape>& fields,
              const std::vector<FreeKey>& free_keys) {
  const auto same = [&key](const auto& f) { return f.key == key; };
  return std::any_of(fields.begin(), fields.end(), same) ||
         std::any_of(free_keys.begin(), free_keys.end(), same);
}

std::vector<std::string> all_keys(const std::vector<FieldShape>& fields,
                                  const std::vector<FreeKey>& free_keys) {
  std::vector<std::string> keys;
  for (const auto& f : fields) {
    keys.push_back(f.key);
  }
  for (const auto& f : free_keys) {
    keys.push_back(f.key);
  }
  return keys;
}

void check_alternatives(const json& value, const std::string& pointer,
                        const std::vector<std::string>& keys,
                        std::vector<ScenarioProblem>& problems) {
  std::vector<std::string> present;
  for (const auto& key : keys) {
    if (value.contains(key)) {
      present.push_back(key);
    }
  }
  const std::string allowed = "exactly one of " + join_alternatives(in_quotes_all(keys));
  if (present.empty()) {
    add_problem(problems, pointer, "missing " + join_alternatives(in_quotes_all(keys)), allowed);
  } else if (present.size() > 1) {
    add_problem(problems, json_pointer_child(pointer, present[1]),
                in_quotes(present[1]) + " given together with " + in_quotes(present[0]), allowed);
  }
}

}  // namespace

std::string json_pointer_child(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (const char c : key) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return pointer + "/" + escaped;
}

std::string json_pointer_child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = lower(word);
  const std::size_t threshold = std::max<std::size_t>(2, w.size() / 3);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& candidate : candidates) {
    const std::string c = lower(candidate);
    const std::size_t distance =
        prefix_related(w, c) ? std::min<std::size_t>(1, edit_distance(w, c)) : edit_distance(w, c);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best_distance <= threshold ? best : std::string();
}

std::string join_alternatives(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      text += i + 1 == names.size() ? " or " : ", ";
    }
    text += names[i];
  }
  return text;
}

std::string describe_json_value(const json& value) {
  switch (value.type()) {
    case json::value_t::string:
      return "a string " + value.dump();
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "the number " + value.dump();
    case json::value_t::boolean:
      return value.dump();
    case json::value_t::null:
      return "null";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    default:
      return "an unsupported value";
  }
}

bool NumberRange::contains(double value) const {
  return std::isfinite(value) && (!minimum || value >= *minimum) &&
         (!maximum || value <= *maximum) && (!exclusive_minimum || value > *exclusive_minimum) &&
         (!exclusive_maximum || value < *exclusive_maximum);
}

std::string describe_allowed(const ValueRule& rule) {
  const auto with_range = [&rule](const char* noun) {
    std::string text = noun;
    const std::string range = range_text(rule.range);
    if (!range.empty()) {
      text += " " + range;
    }
    if (!rule.unit.empty()) {
      text += " " + rule.unit;
    }
    return text;
  };
  switch (rule.kind) {
    case ValueKind::kNumber:
      return with_range("a number");
    case ValueKind::kInteger:
      return with_range("an integer");
    case ValueKind::kBoolean:
      return "true or false";
    case ValueKind::kString:
      return "a string";
    case ValueKind::kChoice:
      return join_alternatives(in_quotes_all(rule.choices));
    case ValueKind::kObject:
      return rule.nested_keys.empty() ? std::string("an object")
                                      : "an object with keys " + rule.nested_keys;
    case ValueKind::kArray:
      return fmt::format("an array of at least {} {}", rule.min_items,
                         rule.nested_keys.empty() ? std::string("item(s)") : rule.nested_keys);
  }
  return {};
}

bool check_value(const json& value, const ValueRule& rule, const std::string& pointer,
                 std::vector<ScenarioProblem>& problems) {
  switch (rule.kind) {
    case ValueKind::kNumber:
      if (!value.is_number()) {
        wrong_type(value, rule, pointer, "a number", problems);
        return false;
      }
      return check_range(value.get<double>(), rule, pointer, problems);
    case ValueKind::kInteger:
      if (!is_integral(value, rule)) {
        wrong_type(value, rule, pointer, "an integer", problems);
        return false;
      }
      return check_range(value.get<double>(), rule, pointer, problems);
    case ValueKind::kBoolean:
      if (!value.is_boolean()) {
        wrong_type(value, rule, pointer, "true or false", problems);
        return false;
      }
      return true;
    case ValueKind::kString:
      if (!value.is_string()) {
        wrong_type(value, rule, pointer, "a string", problems);
        return false;
      }
      return true;
    case ValueKind::kChoice: {
      if (!value.is_string()) {
        wrong_type(value, rule, pointer, "a string", problems);
        return false;
      }
      const auto name = value.get<std::string>();
      if (std::find(rule.choices.begin(), rule.choices.end(), name) != rule.choices.end()) {
        return true;
      }
      add_problem(problems, pointer,
                  "unknown value " + in_quotes(name) + suggestion(name, rule.choices),
                  describe_allowed(rule));
      return false;
    }
    case ValueKind::kObject:
      if (!value.is_object()) {
        wrong_type(value, rule, pointer, "an object", problems);
        return false;
      }
      return true;
    case ValueKind::kArray:
      if (!value.is_array()) {
        wrong_type(value, rule, pointer, "an array", problems);
        return false;
      }
      if (value.size() < rule.min_items) {
        add_problem(problems, pointer, fmt::format("{} item(s)", value.size()),
                    describe_allowed(rule));
        return false;
      }
      return true;
  }
  return false;
}

json value_schema(const ValueRule& rule) {
  json schema = json::object();
  switch (rule.kind) {
    case ValueKind::kNumber:
      schema["type"] = "number";
      put_range(schema, rule.range);
      break;
    case ValueKind::kInteger:
      schema["type"] = "integer";
      put_range(schema, rule.range);
      break;
    case ValueKind::kBoolean:
      schema["type"] = "boolean";
      break;
    case ValueKind::kString:
      schema["type"] = "string";
      break;
    case ValueKind::kChoice:
      schema["type"] = "string";
      schema["enum"] = rule.choices;
      break;
    case ValueKind::kObject:
      schema = rule.nested_schema;
      break;
    case ValueKind::kArray:
      schema["type"] = "array";
      schema["minItems"] = rule.min_items;
      schema["items"] = rule.nested_schema;
      break;
  }
  return schema;
}

bool check_object_keys(const json& value, const std::string& pointer,
                       const std::vector<FieldShape>& fields, const std::vector<FreeKey>& free_keys,
                       const std::vector<std::vector<std::string>>& exactly_one_of,
                       std::vector<ScenarioProblem>& problems) {
  const std::vector<std::string> keys = all_keys(fields, free_keys);
  if (!value.is_object()) {
    add_problem(problems, pointer, "expected an object, got " + describe_json_value(value),
                "an object with keys " + join_alternatives(keys));
    return false;
  }
  for (const auto& [key, item] : value.items()) {
    if (!is_known(key, fields, free_keys)) {
      add_problem(problems, json_pointer_child(pointer, key),
                  "unknown key " + in_quotes(key) + suggestion(key, keys),
                  "keys " + join_alternatives(keys));
    }
  }
  for (const auto& free_key : free_keys) {
    const auto found = value.find(free_key.key);
    if (found != value.end() && !found->is_string()) {
      const ValueRule text_rule{ValueKind::kString, {}, {}, {}, {}, {}, 0};
      wrong_type(*found, text_rule, json_pointer_child(pointer, free_key.key), "a string",
                 problems);
    }
  }
  for (const auto& field : fields) {
    if (field.presence == Presence::kRequired && !value.contains(field.key)) {
      add_problem(problems, json_pointer_child(pointer, field.key),
                  "missing required key " + in_quotes(field.key), describe_allowed(field.rule));
    }
  }
  for (const auto& group : exactly_one_of) {
    check_alternatives(value, pointer, group, problems);
  }
  return true;
}

json object_schema(const std::string& description, const std::vector<FieldShape>& fields,
                   const std::vector<FreeKey>& free_keys,
                   const std::vector<std::vector<std::string>>& exactly_one_of) {
  json schema = {{"type", "object"}};
  if (!description.empty()) {
    schema["description"] = description;
  }
  json properties = json::object();
  json required = json::array();
  for (const auto& free_key : free_keys) {
    properties[free_key.key] = {{"type", "string"}, {"description", free_key.description}};
  }
  for (const auto& field : fields) {
    json property = value_schema(field.rule);
    if (!field.description.empty()) {
      property["description"] = field.description;
    }
    if (!field.default_value.is_null()) {
      property["default"] = field.default_value;
    }
    properties[field.key] = property;
    if (field.presence == Presence::kRequired) {
      required.push_back(field.key);
    }
  }
  schema["properties"] = properties;
  if (!required.empty()) {
    schema["required"] = required;
  }
  schema["additionalProperties"] = false;
  json groups = json::array();
  for (const auto& group : exactly_one_of) {
    json one_of = json::array();
    for (const auto& key : group) {
      one_of.push_back({{"required", {key}}});
    }
    groups.push_back({{"oneOf", one_of}});
  }
  if (groups.size() == 1) {
    schema["oneOf"] = groups[0]["oneOf"];
  } else if (groups.size() > 1) {
    schema["allOf"] = groups;
  }
  return schema;
}

bool any_problem_under(const std::vector<ScenarioProblem>& problems, std::size_t first,
                       const std::string& pointer, const std::vector<std::string>& keys) {
  for (std::size_t i = first; i < problems.size(); ++i) {
    const std::string& path = problems[i].path;
    if (path == pointer) {
      return true;
    }
    for (const auto& key : keys) {
      const std::string child = json_pointer_child(pointer, key);
      if (path == child || path.rfind(child + "/", 0) == 0) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace f111
