#include "f111/scenario/gain_schedule_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/input_file.h"
#include "f111/database/table_io.h"
#include "f111/io/table_json.h"

namespace f111 {

namespace {

using nlohmann::json;

constexpr std::string_view kTable6Form = "table6";
constexpr std::string_view kGridForm = "grid";

// The unit of each scheduled gain, in scheduled_gain_names() order: what a
// grid file's tables must state (docs/gain_schedules.md).
constexpr std::array<std::string_view, kScheduledGainCount> kGainUnits = {
    "stick/deg",     "stick/(deg s)", "stick/(deg/s)", "stick/m",       "stick/(m/s)",
    "stick/deg",     "stick/deg",     "stick/(deg s)", "stick/(deg/s)", "stick/deg",
    "stick/(deg s)", "stick/(deg/s)", "lever/(m/s)",   "lever/m",       "lever/(m/s^2)"};

struct StructureKey {
  std::string_view key;
  bool GainScheduleStructure::*member;
};
constexpr std::array<StructureKey, 7> kStructureKeys = {
    {{"turn_stick_feedforward", &GainScheduleStructure::turn_stick_feedforward},
     {"climb_feedforward", &GainScheduleStructure::climb_feedforward},
     {"climb_angle_reference", &GainScheduleStructure::climb_angle_reference},
     {"climb_thrust_feedforward", &GainScheduleStructure::climb_thrust_feedforward},
     {"speed_change_thrust_feedforward", &GainScheduleStructure::speed_change_thrust_feedforward},
     {"turn_thrust_feedforward", &GainScheduleStructure::turn_thrust_feedforward},
     {"bank_integrate_near_reference_only",
      &GainScheduleStructure::bank_integrate_near_reference_only}}};

struct NumberKey {
  std::string_view key;
  double GainScheduleStructure::*member;
  double max;
  std::string_view allowed;
};
constexpr std::array<NumberKey, 3> kNumberKeys = {
    {{"turn_feedforward_lead_s", &GainScheduleStructure::turn_feedforward_lead_s,
      kMaxTurnFeedforwardLead_s, "a time in seconds, 0 to 5"},
     {"turn_normal_accel_margin_g", &GainScheduleStructure::turn_normal_accel_margin_g,
      kMaxTurnNormalAccelMargin_g, "a load factor margin in g, 0 to 2"},
     {"normal_accel_limit_feedback", &GainScheduleStructure::normal_accel_limit_feedback,
      kMaxNormalAccelLimitFeedback, "a gain in g per g, 0 to 5"}}};

bool is_number_key(std::string_view key) {
  return std::any_of(kNumberKeys.begin(), kNumberKeys.end(),
                     [&](const NumberKey& k) { return k.key == key; });
}

[[noreturn]] void fail(const std::string& source, std::string field, std::string value,
                       std::string allowed, std::string problem = {}) {
  throw InputError(
      {source, std::move(field), std::move(value), std::move(allowed), std::move(problem)});
}

const json& require_key(const json& object, std::string_view key, const std::string& source,
                        const std::string& prefix) {
  const auto it = object.find(key);
  if (it == object.end()) {
    fail(source, prefix + std::string(key), "(missing)", "required in a gain schedule file");
  }
  return *it;
}

std::string allowed_keys(std::string_view extra) {
  std::string out = "gain_schedule, form, plant, structure, tuning";
  return extra.empty() ? out : out + ", " + std::string(extra);
}

GainScheduleStructure read_structure(const json& metadata, const std::string& source) {
  GainScheduleStructure s;
  const auto it = metadata.find("structure");
  if (it == metadata.end()) {
    return s;
  }
  if (!it->is_object()) {
    fail(source, "metadata.structure", it->dump(), "an object of true/false switches");
  }
  for (const auto& [key, value] : it->items()) {
    if (is_number_key(key)) continue;
    const auto* known = std::find_if(kStructureKeys.begin(), kStructureKeys.end(),
                                     [&](const StructureKey& k) { return k.key == key; });
    if (known == kStructureKeys.end()) {
      fail(source, "metadata.structure." + key, value.dump(),
           "turn_stick_feedforward, turn_feedforward_lead_s, turn_normal_accel_margin_g, "
           "normal_accel_limit_feedback, "
           "climb_feedforward, climb_angle_reference, climb_thrust_feedforward, "
           "speed_change_thrust_feedforward, turn_thrust_feedforward, "
           "bank_integrate_near_reference_only");
    }
    if (!value.is_boolean()) {
      fail(source, "metadata.structure." + key, value.dump(), "true or false");
    }
    s.*(known->member) = value.get<bool>();
  }
  for (const NumberKey& key : kNumberKeys) {
    const auto value = it->find(key.key);
    if (value == it->end()) continue;
    if (!value->is_number() || !(value->get<double>() >= 0.0) ||
        !(value->get<double>() <= key.max)) {
      fail(source, "metadata.structure." + std::string(key.key), value->dump(),
           std::string(key.allowed));
    }
    s.*(key.member) = value->get<double>();
  }
  return s;
}

void check_metadata(const json& metadata, const std::string& source) {
  const json& version = require_key(metadata, "gain_schedule", source, "metadata.");
  if (!version.is_number_integer() || version.get<long long>() != kGainScheduleFileVersion) {
    fail(source, "metadata.gain_schedule", version.dump(),
         fmt::format("{} (this layout's version)", kGainScheduleFileVersion),
         "not a gain schedule file of a version this program reads");
  }
  for (const auto& [key, value] : metadata.items()) {
    if (key != "gain_schedule" && key != "form" && key != "plant" && key != "structure" &&
        key != "tuning") {
      fail(source, "metadata." + key, value.dump(), allowed_keys(""));
    }
  }
}

std::vector<Table> read_grid_gains(const TableSet& set, const std::string& source) {
  std::vector<Table> gains;
  for (const std::string& name : set.names()) {
    if (!scheduled_gain_index(name)) {
      fail(source, "tables." + name, "(a table)",
           "one table per scheduled gain, named as "
           "alpha_proportional_per_deg ... velocity_derivative_per_mps2 (docs/gain_schedules.md)");
    }
  }
  for (std::size_t i = 0; i < kScheduledGainCount; ++i) {
    const std::string name(scheduled_gain_names()[i]);
    if (!set.contains(name)) {
      fail(source, "tables." + name, "(missing)", "every one of the 15 scheduled gains");
    }
    const Table& table = set.at(name);
    if (table.units() != kGainUnits[i]) {
      fail(source, "tables." + name + ".units", table.units(), std::string(kGainUnits[i]));
    }
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      if (!is_schedule_axis(table.axes()[d].kind)) {
        fail(source, fmt::format("tables.{}.axes[{}].name", name, d),
             std::string(axis_name(table.axes()[d].kind)),
             "sweep_deg, mach, altitude_ft or mass_kg (the conditions a schedule reads)");
      }
    }
    gains.push_back(table);
  }
  return gains;
}

GainSchedule schedule_from_tables(const TableSet& set, const std::string& source) {
  const json metadata = table_metadata(set);
  check_metadata(metadata, source);
  GainSchedule schedule;
  schedule.identity.name = set.variant();
  schedule.description = set.description();
  if (schedule.identity.name.empty()) {
    fail(source, "variant", "\"\"", "the schedule's name, e.g. \"tuned\"");
  }
  if (const auto it = metadata.find("plant"); it != metadata.end()) {
    if (!it->is_string()) {
      fail(source, "metadata.plant", it->dump(), "a database name, e.g. \"windtunnel\"");
    }
    schedule.plant = it->get<std::string>();
  }
  const json& form = require_key(metadata, "form", source, "metadata.");
  if (form == kTable6Form) {
    schedule.form = GainScheduleForm::kTable6;
    if (set.size() != 0) {
      fail(source, "tables", fmt::format("{} tables", set.size()), "none in a table6 schedule",
           "Table 6 is evaluated in code, as printed");
    }
  } else if (form == kGridForm) {
    schedule.form = GainScheduleForm::kGrid;
    schedule.gains = read_grid_gains(set, source);
  } else {
    fail(source, "metadata.form", form.dump(), "\"table6\" or \"grid\"");
  }
  schedule.structure = read_structure(metadata, source);
  return schedule;
}

bool is_file(const std::filesystem::path& file) {
  std::error_code error;
  return std::filesystem::is_regular_file(file, error);
}

}  // namespace

GainSchedule parse_gain_schedule(std::string_view text, const std::string& source) {
  GainSchedule schedule = schedule_from_tables(parse_table_set_text(text, source), source);
  schedule.identity.source = source;
  schedule.identity.hash = fnv1a64_hash(text);
  return schedule;
}

GainSchedule load_gain_schedule(const std::filesystem::path& file) {
  const std::string text =
      read_input_file(file, "a gain schedule file (f111sim-tables/1)", kMaxGainScheduleFileBytes);
  return parse_gain_schedule(text, file.string());
}

json gain_schedule_structure_json(const GainScheduleStructure& structure) {
  json out = json::object();
  for (const StructureKey& key : kStructureKeys) {
    out[std::string(key.key)] = structure.*(key.member);
  }
  for (const NumberKey& key : kNumberKeys) {
    out[std::string(key.key)] = structure.*(key.member);
  }
  return out;
}

TableSet gain_schedule_tables(const GainSchedule& schedule, const json& tuning) {
  TableSet set;
  set.set_variant(schedule.identity.name);
  set.set_description(schedule.description);
  set.set_provenance(schedule.form == GainScheduleForm::kTable6
                         ? "DSTO-RR-0129 Table 6 (docs/controllers.md)"
                         : "f111sim tune (docs/gain_schedules.md)");
  json metadata = {{"gain_schedule", kGainScheduleFileVersion},
                   {"form", schedule.form == GainScheduleForm::kTable6 ? kTable6Form : kGridForm},
                   {"structure", gain_schedule_structure_json(schedule.structure)}};
  if (!schedule.plant.empty()) {
    metadata["plant"] = schedule.plant;
  }
  if (!tuning.empty()) {
    metadata["tuning"] = tuning;
  }
  set_table_metadata(set, metadata);
  for (std::size_t i = 0; i < schedule.gains.size(); ++i) {
    const Table& g = schedule.gains[i];
    set.add(Table(std::string(scheduled_gain_names()[i]), std::string(kGainUnits.at(i)), g.axes(),
                  std::vector<double>(g.data().begin(), g.data().end()), g.description()));
  }
  return set;
}

std::string format_gain_schedule(const GainSchedule& schedule, const json& tuning) {
  return format_table_set(gain_schedule_tables(schedule, tuning));
}

std::filesystem::path tuned_gain_schedule_file(const std::filesystem::path& data_dir,
                                               const std::string& database) {
  return data_dir / "gains" / ("tuned_" + database + ".json");
}

std::shared_ptr<const GainSchedule> resolve_gain_schedule(const std::string& choice,
                                                          const std::filesystem::path& data_dir,
                                                          const std::string& database,
                                                          const std::filesystem::path& relative_to,
                                                          const GainScheduleField& field) {
  const std::filesystem::path tuned =
      data_dir.empty() ? std::filesystem::path{} : tuned_gain_schedule_file(data_dir, database);
  std::string name = choice;
  if (name.empty()) {
    name = !tuned.empty() && is_file(tuned) ? kTunedGainSchedule : kReportGainSchedule;
  }
  if (name == kReportGainSchedule) {
    const std::filesystem::path file =
        data_dir.empty() ? std::filesystem::path{} : data_dir / "gains" / "report.json";
    return std::make_shared<const GainSchedule>(
        !file.empty() && is_file(file) ? load_gain_schedule(file) : report_gain_schedule());
  }
  if (name == kTunedGainSchedule) {
    if (tuned.empty() || !is_file(tuned)) {
      fail(field.source, field.field, "\"tuned\"", "\"report\", or a gain schedule file",
           fmt::format("no tuned schedule for the {} database{}; make one with `f111sim tune` "
                       "(docs/gain_schedules.md)",
                       database, tuned.empty() ? "" : " in " + tuned.string()));
    }
    return std::make_shared<const GainSchedule>(load_gain_schedule(tuned));
  }
  std::filesystem::path file(name);
  if (file.is_relative() && !relative_to.empty()) {
    file = (relative_to / file).lexically_normal();
  }
  if (!is_file(file)) {
    fail(field.source, field.field, "\"" + name + "\"",
         "\"report\", \"tuned\", or the path of a gain schedule file",
         fmt::format("{} is not a file", file.string()));
  }
  return std::make_shared<const GainSchedule>(load_gain_schedule(file));
}

}  // namespace f111
