#pragma once

// A declarative description of one JSON object of a scenario file: its
// keys, the type and range of each value, which keys are required, which
// are alternatives, and the struct member each value goes to. The same
// description both reads a document (recording every problem, not just the
// first) and emits the JSON Schema published in docs/scenario.schema.json,
// so that the validator and the schema cannot drift apart.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "f111/scenario/scenario_problem.h"

namespace f111 {

// "/a/b" + "c~d" -> "/a/b/c~0d" (RFC 6901 escaping).
std::string json_pointer_child(const std::string& pointer, const std::string& key);
std::string json_pointer_child(const std::string& pointer, std::size_t index);

// The candidate closest to `word` by edit distance (ignoring case), if it
// is close enough to be a plausible typo; otherwise empty.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

// "a, b or c".
std::string join_alternatives(const std::vector<std::string>& names);

// A value's JSON type in words: "a string \"high\"", "an array", ...
std::string describe_json_value(const nlohmann::json& value);

// Inclusive and exclusive bounds of a number.
struct NumberRange {
  std::optional<double> minimum;
  std::optional<double> maximum;
  std::optional<double> exclusive_minimum;
  std::optional<double> exclusive_maximum;

  static NumberRange between(double lo, double hi) { return {lo, hi, {}, {}}; }
  static NumberRange at_least(double lo) { return {lo, {}, {}, {}}; }
  static NumberRange above(double lo) { return {{}, {}, lo, {}}; }
  static NumberRange above_up_to(double lo, double hi) { return {{}, hi, lo, {}}; }
  static NumberRange any() { return {}; }
  bool contains(double value) const;
};

enum class ValueKind { kNumber, kInteger, kBoolean, kString, kChoice, kObject, kArray };

// What one key accepts. For kObject and kArray the contents are read by
// the field's own reader (see ObjectShape::object and ObjectShape::field).
struct ValueRule {
  ValueKind kind = ValueKind::kNumber;
  NumberRange range;
  std::string unit;                  // appended to the range in messages
  std::vector<std::string> choices;  // kChoice
  nlohmann::json nested_schema;      // kObject: the object's schema; kArray: the items'
  std::string nested_keys;           // kObject: "a, b or c"; kArray: what each item is
  std::size_t min_items = 0;         // kArray
};

// "a number from 22600 to 40800 kg", "\"SI\" or \"British\"", ...
std::string describe_allowed(const ValueRule& rule);

// Checks a value against its rule; adds a problem at `pointer` and returns
// false when it does not conform. Nested objects are not descended into.
bool check_value(const nlohmann::json& value, const ValueRule& rule, const std::string& pointer,
                 std::vector<ScenarioProblem>& problems);

// The JSON Schema of one value (no description, no default).
nlohmann::json value_schema(const ValueRule& rule);

enum class Presence { kRequired, kOptional };

// The type-erased part of an object description.
struct FieldShape {
  std::string key;
  ValueRule rule;
  Presence presence = Presence::kOptional;
  std::string description;
  nlohmann::json default_value;  // null when there is none to show
};

// Keys that belong to no struct member but are accepted, such as "$schema".
struct FreeKey {
  std::string key;
  std::string description;
};

// The checks every object does before its values are assigned: the value
// is an object, no key is unknown, required keys are present, alternatives
// are respected. Returns false when the value is not an object at all.
bool check_object_keys(const nlohmann::json& value, const std::string& pointer,
                       const std::vector<FieldShape>& fields, const std::vector<FreeKey>& free_keys,
                       const std::vector<std::vector<std::string>>& exactly_one_of,
                       std::vector<ScenarioProblem>& problems);

// Whether problems[first..] holds one at or below pointer/key for any of
// the keys (or at the object itself).
bool any_problem_under(const std::vector<ScenarioProblem>& problems, std::size_t first,
                       const std::string& pointer, const std::vector<std::string>& keys);

nlohmann::json object_schema(const std::string& description, const std::vector<FieldShape>& fields,
                             const std::vector<FreeKey>& free_keys,
                             const std::vector<std::vector<std::string>>& exactly_one_of);

// The description of an object that is read into a Spec.
template <class Spec>
class ObjectShape {
 public:
  // Reads a conforming value into `out`; problems go to the list.
  using Assign = std::function<void(const nlohmann::json& value, const std::string& pointer,
                                    Spec& out, std::vector<ScenarioProblem>& problems)>;
  using Default = std::function<nlohmann::json(const Spec& defaults)>;

  explicit ObjectShape(std::string description) : description_(std::move(description)) {}

  ObjectShape& number(std::string key, double Spec::*member, NumberRange range, std::string unit,
                      Presence presence, std::string description) {
    ValueRule rule{ValueKind::kNumber, range, std::move(unit), {}, {}, {}, 0};
    return add({std::move(key), std::move(rule), presence, std::move(description), {}},
               assign_to(member), default_of(member, presence));
  }

  ObjectShape& number(std::string key, std::optional<double> Spec::*member, NumberRange range,
                      std::string unit, std::string description) {
    return alternative_number(std::move(key), member, range, std::move(unit),
                              std::move(description));
  }

  ObjectShape& integer(std::string key, int Spec::*member, NumberRange range, std::string unit,
                       Presence presence, std::string description) {
    ValueRule rule{ValueKind::kInteger, range, std::move(unit), {}, {}, {}, 0};
    return add({std::move(key), std::move(rule), presence, std::move(description), {}},
               assign_to(member), default_of(member, presence));
  }

  ObjectShape& boolean(std::string key, bool Spec::*member, Presence presence,
                       std::string description) {
    ValueRule rule{ValueKind::kBoolean, {}, {}, {}, {}, {}, 0};
    return add({std::move(key), std::move(rule), presence, std::move(description), {}},
               assign_to(member), default_of(member, presence));
  }

  ObjectShape& text(std::string key, std::string Spec::*member, Presence presence,
                    std::string description) {
    ValueRule rule{ValueKind::kString, {}, {}, {}, {}, {}, 0};
    return add({std::move(key), std::move(rule), presence, std::move(description), {}},
               assign_to(member), default_of(member, presence));
  }

  // A string naming one of a fixed set of values (an enum).
  template <class Value>
  ObjectShape& choice(std::string key, Value Spec::*member,
                      std::vector<std::pair<std::string, Value>> names, Presence presence,
                      std::string description) {
    ValueRule rule{ValueKind::kChoice, {}, {}, {}, {}, {}, 0};
    for (const auto& [name, value] : names) {
      rule.choices.push_back(name);
    }
    auto assign = [member, names](const nlohmann::json& v, const std::string&, Spec& out,
                                  std::vector<ScenarioProblem>&) {
      for (const auto& [name, value] : names) {
        if (v.get<std::string>() == name) {
          out.*member = value;
        }
      }
    };
    Default default_value = nullptr;
    if (presence == Presence::kOptional) {
      default_value = [member, names](const Spec& defaults) {
        for (const auto& [name, value] : names) {
          if (defaults.*member == value) {
            return nlohmann::json(name);
          }
        }
        return nlohmann::json();
      };
    }
    return add({std::move(key), std::move(rule), presence, std::move(description), {}},
               std::move(assign), std::move(default_value));
  }

  // One key of an exactly_one_of group, read into a plain or optional
  // number member; it has no default of its own. `to_member` converts a
  // value given in another unit than the member's (a British key such as
  // "mass_lb" for a kg member, docs/scenarios.md); absent: no conversion.
  template <class Member>
  ObjectShape& alternative_number(std::string key, Member Spec::*member, NumberRange range,
                                  std::string unit, std::string description,
                                  double (*to_member)(double) = nullptr) {
    ValueRule rule{ValueKind::kNumber, range, std::move(unit), {}, {}, {}, 0};
    return add(
        {std::move(key), std::move(rule), Presence::kOptional, std::move(description), {}},
        [member, to_member](const nlohmann::json& v, const std::string&, Spec& out,
                            std::vector<ScenarioProblem>&) {
          const double value = v.get<double>();
          out.*member = to_member == nullptr ? value : to_member(value);
        },
        nullptr);
  }

  // A nested object read into a member by its own shape.
  template <class Sub>
  ObjectShape& object(std::string key, Sub Spec::*member, ObjectShape<Sub> shape, Presence presence,
                      std::string description) {
    auto nested = std::make_shared<const ObjectShape<Sub>>(std::move(shape));
    ValueRule rule{ValueKind::kObject, {}, {}, {}, nested->schema(), nested->key_list(), 0};
    return add(
        {std::move(key), std::move(rule), presence, std::move(description), {}},
        [member, nested](const nlohmann::json& v, const std::string& pointer, Spec& out,
                         std::vector<ScenarioProblem>& problems) {
          nested->read(v, pointer, out.*member, problems);
        },
        nullptr);
  }

  // A key with a custom reader, for values the typed helpers do not cover.
  ObjectShape& field(FieldShape shape, Assign assign, Default default_value = nullptr) {
    return add(std::move(shape), std::move(assign), std::move(default_value));
  }

  // A key accepted and ignored, such as "$schema" or "description" (a string).
  ObjectShape& free_text(std::string key, std::string description) {
    free_keys_.push_back({std::move(key), std::move(description)});
    return *this;
  }

  // Exactly one of the keys must be present.
  ObjectShape& exactly_one_of(std::vector<std::string> keys) {
    exactly_one_of_.push_back(std::move(keys));
    return *this;
  }

  // A rule across several keys that the schema cannot express. It runs
  // only when none of the keys it depends on had a problem, with the
  // object as read (`object`, to tell which of alternative keys was given).
  using Check =
      std::function<void(const Spec&, const nlohmann::json& object, const std::string& pointer,
                         std::vector<ScenarioProblem>& problems)>;
  ObjectShape& check(std::vector<std::string> depends_on, Check rule) {
    checks_.push_back({std::move(depends_on), std::move(rule)});
    return *this;
  }

  void read(const nlohmann::json& value, const std::string& pointer, Spec& out,
            std::vector<ScenarioProblem>& problems) const {
    const std::size_t before = problems.size();
    if (!check_object_keys(value, pointer, fields_, free_keys_, exactly_one_of_, problems)) {
      return;
    }
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const auto found = value.find(fields_[i].key);
      if (found == value.end()) {
        continue;
      }
      const std::string at = json_pointer_child(pointer, fields_[i].key);
      if (check_value(*found, fields_[i].rule, at, problems)) {
        assigns_[i](*found, at, out, problems);
      }
    }
    for (const auto& [depends_on, rule] : checks_) {
      if (!any_problem_under(problems, before, pointer, depends_on)) {
        rule(out, value, pointer, problems);
      }
    }
  }

  nlohmann::json schema() const {
    std::vector<FieldShape> fields = fields_;
    const Spec defaults{};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (defaults_[i]) {
        fields[i].default_value = defaults_[i](defaults);
      }
    }
    return object_schema(description_, fields, free_keys_, exactly_one_of_);
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> names;
    for (const auto& f : fields_) {
      names.push_back(f.key);
    }
    return names;
  }

  std::string key_list() const { return join_alternatives(keys()); }

 private:
  ObjectShape& add(FieldShape shape, Assign assign, Default default_value) {
    fields_.push_back(std::move(shape));
    assigns_.push_back(std::move(assign));
    defaults_.push_back(std::move(default_value));
    return *this;
  }

  template <class Member>
  static Assign assign_to(Member Spec::*member) {
    return [member](const nlohmann::json& v, const std::string&, Spec& out,
                    std::vector<ScenarioProblem>&) { out.*member = v.get<Member>(); };
  }

  template <class Member>
  static Default default_of(Member Spec::*member, Presence presence) {
    if (presence == Presence::kRequired) {
      return nullptr;
    }
    return [member](const Spec& defaults) { return nlohmann::json(defaults.*member); };
  }

  std::string description_;
  std::vector<FieldShape> fields_;
  std::vector<Assign> assigns_;
  std::vector<Default> defaults_;
  std::vector<FreeKey> free_keys_;
  std::vector<std::vector<std::string>> exactly_one_of_;
  std::vector<std::pair<std::vector<std::string>, Check>> checks_;
};

}  // namespace f111
