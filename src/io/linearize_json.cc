#include "f111/io/linearize_json.h"

#include <cmath>
#include <utility>
#include <vector>

#include "f111/io/summary_json.h"

namespace f111 {
namespace {

nlohmann::json named(const std::vector<std::string>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& n : names) {
    out.push_back({{"name", n}, {"unit", linear_unit_of(n)}});
  }
  return out;
}

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      row.push_back(m(r, c));
    }
    out.push_back(row);
  }
  return out;
}

// JSON has no infinity: a neutral root's time to half is null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json modes_json(const std::vector<ModeSummary>& modes) {
  nlohmann::json out = nlohmann::json::array();
  for (const ModeSummary& m : modes) {
    if (!m.found) {
      out.push_back({{"name", m.name}, {"found", false}});
      continue;
    }
    out.push_back({{"name", m.name},
                   {"found", true},
                   {"real", m.eigenvalue.real()},
                   {"imag", m.eigenvalue.imag()},
                   {"wn_radps", m.natural_frequency_radps},
                   {"zeta", m.damping_ratio},
                   {"period_s", m.period_s},
                   {"time_to_half_or_double_s", finite_or_null(m.time_to_half_or_double_s)}});
  }
  return out;
}

nlohmann::json qualities_json(const FlyingQualities& q) {
  nlohmann::json checks = nlohmann::json::array();
  for (const FlyingQualityCheck& c : q.checks) {
    checks.push_back({{"criterion", c.criterion},
                      {"value", finite_or_null(c.value)},
                      {"unit", c.unit},
                      {"level", c.level},
                      {"level1_limits", c.level1_limits},
                      {"source", c.source}});
  }
  return {{"specification", "MIL-F-8785C"},    {"class", "IV"},
          {"category", to_string(q.category)}, {"n_alpha_g_per_rad", q.n_alpha_g_per_rad},
          {"cap_per_g_s2", q.cap_per_g_s2},    {"checks", checks}};
}

}  // namespace

std::string linear_unit_of(const std::string& name) {
  const std::pair<const char*, const char*> suffixes[] = {
      {"_radps", "rad/s"}, {"_rad", "rad"}, {"_mps", "m/s"}, {"_m", "m"}, {"_g", "g"}};
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      return unit;
    }
  }
  if (name == "throttle_lever" || name == "throttle_lagged" || name == "x51") {
    return "throttle lever units (1 to 15)";
  }
  if (name.rfind("stick", 0) == 0 || name == "pedal") {
    return "stick fraction (-1 to 1)";
  }
  return "FCS state, report scaling (docs/state_map.md)";
}

nlohmann::json to_json(const TrimLinearization& linearization, const TrimSummary& trim) {
  const LinearModel& m = linearization.model;
  return {{"states_set", to_string(linearization.states)},
          {"states", named(m.state_names)},
          {"inputs", named(m.input_names)},
          {"outputs", named(m.output_names)},
          {"A", rows(m.a)},
          {"B", rows(m.b)},
          {"C", rows(m.c)},
          {"D", rows(m.d)},
          {"modes", modes_json(linearization.modes)},
          {"flying_qualities", qualities_json(linearization.flying_qualities)},
          {"trim", to_json(trim)}};
}

}  // namespace f111
