#pragma once

// Gain schedule files (issue 26; docs/gain_schedules.md): a GainSchedule
// stored as an "f111sim-tables/1" file (docs/tables.md), read by the
// database's strict table reader and written by its deterministic writer.
// The file's metadata says what the tables are:
//
//   "metadata": {"gain_schedule": 1, "form": "grid" | "table6",
//                "plant": "windtunnel", "structure": {...}, "tuning": {...}}
//
// A table6 file has no tables (Table 6 is evaluated in code, bit for bit
// as the report prints it); a grid file has one table per gain, named as
// scheduled_gain_names(), over sweep_deg, mach, altitude_ft and mass_kg.
//
// Choosing one: "report", "tuned" or a file path. "report" is the data
// folder's gains/report.json when it has one, else Table 6 built in;
// "tuned" is gains/tuned_<database>.json of the data folder, made by
// `f111sim tune` for that database.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "f111/control/gain_schedule.h"
#include "f111/database/table.h"

namespace f111 {

// The version of the metadata layout above.
inline constexpr int kGainScheduleFileVersion = 1;
// Schedule files are small (a grid of 15 gains); larger is refused.
inline constexpr std::uintmax_t kMaxGainScheduleFileBytes = 16U << 20U;

// The schedule in a file's text; `source` names it in errors. Throws
// InputError naming the file, the field, the value and what is allowed.
GainSchedule parse_gain_schedule(std::string_view text, const std::string& source);

// Reads a file (its name, path and FNV-1a hash become the identity).
GainSchedule load_gain_schedule(const std::filesystem::path& file);

// metadata.structure of a schedule file: every structural option by its
// key (the reader's keys), a switch as true/false, a number as itself.
nlohmann::json gain_schedule_structure_json(const GainScheduleStructure& structure);

// The file's content for a schedule, with `tuning` (the tuner's record:
// command, conditions, metrics) in its metadata.
TableSet gain_schedule_tables(const GainSchedule& schedule,
                              const nlohmann::json& tuning = nlohmann::json::object());

// The exact text written for a schedule (format_table_set).
std::string format_gain_schedule(const GainSchedule& schedule,
                                 const nlohmann::json& tuning = nlohmann::json::object());

// What a scenario's "controller_gains" or `--gains` names.
inline constexpr std::string_view kReportGainSchedule = "report";
inline constexpr std::string_view kTunedGainSchedule = "tuned";

// gains/tuned_<database>.json of a data folder.
std::filesystem::path tuned_gain_schedule_file(const std::filesystem::path& data_dir,
                                               const std::string& database);

// Where a choice was made, for its errors: e.g. {"s.json",
// "/controller_gains"} or {"command line", "--gains"}.
struct GainScheduleField {
  std::string source;
  std::string field;
};

// The schedule a choice names: "report", "tuned" (for `database`, from
// `data_dir`), or a file path (relative paths against `relative_to`).
// Empty: the default, "tuned" where the data folder has one for the
// database, else "report" (docs/gain_schedules.md says why). With no data
// folder (empty), "report" is Table 6 built in and "tuned" an error.
// Throws InputError naming `field`.
std::shared_ptr<const GainSchedule> resolve_gain_schedule(const std::string& choice,
                                                          const std::filesystem::path& data_dir,
                                                          const std::string& database,
                                                          const std::filesystem::path& relative_to,
                                                          const GainScheduleField& field);

}  // namespace f111
