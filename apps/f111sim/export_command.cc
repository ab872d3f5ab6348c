#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acmi_export.h"
#include "command_support.h"
#include "f111/common/input_file.h"
#include "f111/common/output_file.h"
#include "f111/io/acmi.h"
#include "f111/io/run_folder.h"
#include "f111/io/run_table.h"
#include "f111/scenario/scenario.h"

namespace f111::app {
namespace {

// summary.json is small; a larger file is not one f111sim wrote.
constexpr std::size_t kMaxSummaryBytes = std::size_t{64} << 20;

struct ExportOptions {
  std::string run_dir;
  std::string out;
};

nlohmann::json read_summary(const std::filesystem::path& file) {
  const std::string text =
      read_input_file(file, "the summary.json of an f111sim run", kMaxSummaryBytes);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError({file.string(), "file", fmt::format("(not JSON at byte {})", error.byte),
                      "the summary.json of an f111sim run", "not valid JSON"});
  } catch (const nlohmann::json::exception&) {
    throw InputError({file.string(), "file", "(not JSON)", "the summary.json of an f111sim run",
                      "not valid JSON"});
  }
  // Only a committed summary describes the CSV files beside it: "running"
  // is a run at work, or one killed before its end (rerun it).
  const nlohmann::json* status =
      summary.is_object() && summary.contains("status") ? &summary["status"] : nullptr;
  if (status == nullptr || !status->is_string()) {
    throw InputError({file.string(), "status", "(none)", "ok, failed or interrupted",
                      "not the summary.json of an f111sim run"});
  }
  const std::string value = status->get<std::string>();
  if (value == kRunningStatus) {
    throw InputError({file.string(), "status", value, "ok, failed or interrupted",
                      "the run folder is not committed: its run is still writing it, or was "
                      "killed (SIGKILL) before its end; rerun it"});
  }
  if (value != "ok" && value != "failed" && value != "interrupted") {
    throw InputError({file.string(), "status", value, "ok, failed or interrupted",
                      "not the summary.json of an f111sim run"});
  }
  return summary;
}

// The files of a run folder an ACMI file must not replace.
void check_not_aliasing(const std::filesystem::path& out, const std::filesystem::path& run_dir) {
  std::vector<std::string> own = run_output_files();
  own.insert(own.end(), {"scenario.json", kFolderLockFile, kManifestFile});
  for (const std::string& file : own) {
    if (same_file(out, run_dir / file)) {
      throw option_error("--out", out.string(), "a file that is not one of the run's own",
                         fmt::format("it is the run's {}", (run_dir / file).string()));
    }
  }
}

// The samples an ACMI file places: finite times strictly increasing, a
// finite position, and at least one row (an all.csv cut to its header, or
// holding another flight's rows, is not a flight).
void check_track(const RunTable& table) {
  const std::string where = table.file().string();
  if (table.rows() == 0) {
    throw InputError({where, "rows", "0", "at least one sample", "the run wrote no samples"});
  }
  const std::vector<double>& t = table.column("t_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
      throw InputError({fmt::format("{}:{}", where, i + 2), "t_s", fmt::format("{}", t[i]),
                        "finite times, each later than the one before",
                        "not the time history of one flight"});
    }
  }
  for (const char* name : {"xe_m", "ye_m", "h_ft", "phi_deg", "theta_deg", "psi_deg"}) {
    const std::vector<double>& column = table.column(name);
    for (std::size_t i = 0; i < column.size(); ++i) {
      if (!std::isfinite(column[i])) {
        throw InputError({fmt::format("{}:{}", where, i + 2), name, fmt::format("{}", column[i]),
                          "a finite number", "the aircraft cannot be placed"});
      }
    }
  }
}

AcmiOptions acmi_options(const nlohmann::json& summary, const std::filesystem::path& file) {
  const nlohmann::json scenario = summary.is_object() && summary.contains("scenario")
                                      ? summary.at("scenario")
                                      : nlohmann::json::object();
  const ScenarioPlacement placement = read_scenario_placement(scenario, file);
  AcmiOptions options{placement.origin, placement.reference_time, {}, {}};
  if (scenario.is_object() && scenario.contains("title") && scenario["title"].is_string()) {
    options.title = scenario["title"].get<std::string>();
  }
  if (scenario.is_object() && scenario.contains("manoeuvres") &&
      scenario["manoeuvres"].is_array()) {
    for (const nlohmann::json& manoeuvre : scenario["manoeuvres"]) {
      const bool typed =
          manoeuvre.is_object() && manoeuvre.contains("type") && manoeuvre["type"].is_string();
      options.manoeuvre_types.push_back(typed ? manoeuvre["type"].get<std::string>() : "");
    }
  }
  return options;
}

int export_acmi(const ExportOptions& options) {
  const std::filesystem::path out = options.out.empty()
                                        ? std::filesystem::path(options.run_dir) / "flight.acmi"
                                        : std::filesystem::path(options.out);
  const std::filesystem::path folder = out.parent_path();
  if (std::filesystem::is_directory(out) ||
      (!folder.empty() && !std::filesystem::is_directory(folder))) {
    throw option_error("--out", out.string(), "a file path in an existing folder",
                       "not a writable file location");
  }
  const std::filesystem::path run_dir = options.run_dir;
  check_not_aliasing(out, run_dir);
  const bool into_folder = same_file(folder.empty() ? "." : folder, run_dir);
  std::optional<FolderLock> lock;
  if (into_folder) {
    // A writer of the folder like run: its manifest lists the file, so the
    // next run there removes it with its own.
    lock.emplace(run_dir / kFolderLockFile, LockMode::kExclusive, "f111sim export acmi");
    std::vector<std::string> entries = read_manifest(run_dir / kManifestFile);
    const std::string name = out.filename().string();
    if (std::find(entries.begin(), entries.end(), name) == entries.end()) {
      entries.push_back(name);
      write_manifest(run_dir / kManifestFile, entries);
    }
  } else if (const long holder = folder_lock_holder(run_dir / kFolderLockFile); holder != 0) {
    throw option_error("run_dir", run_dir.string(), "a run folder no f111sim process is writing",
                       holder > 0 ? fmt::format("in use by another f111sim (pid {})", holder)
                                  : "in use by another f111sim");
  }
  export_run_acmi(run_dir, out);
  fmt::print("Wrote {}\n", out.string());
  return kExitOk;
}

// summary.json and all.csv are one run's: the last sample is at the end of
// the flight the summary describes (its failure, else its last manoeuvre's
// end), to within a sample interval. Another run's summary beside them
// would label the flight with its title and manoeuvres.
void check_same_run(const nlohmann::json& summary, const RunTable& table,
                    const std::filesystem::path& summary_file) {
  double end_s = std::nan("");
  if (summary.contains("failure") && summary["failure"].is_object() &&
      summary["failure"].value("time_s", nlohmann::json()).is_number()) {
    end_s = summary["failure"]["time_s"].get<double>();
  } else if (summary.contains("manoeuvres") && summary["manoeuvres"].is_array() &&
             !summary["manoeuvres"].empty() && summary["manoeuvres"].back().is_object() &&
             summary["manoeuvres"].back().value("end_time_s", nlohmann::json()).is_number()) {
    end_s = summary["manoeuvres"].back()["end_time_s"].get<double>();
  }
  const std::vector<double>& t = table.column("t_s");
  if (!std::isfinite(end_s) || t.empty()) return;
  const double interval_s = t.size() > 1 ? t[t.size() - 1] - t[t.size() - 2] : 0.0;
  const double slack_s = 1e-6;
  if (t.back() > end_s + slack_s || t.back() < end_s - interval_s - slack_s) {
    throw InputError(
        {table.file().string(), "t_s", fmt::format("{} (the last sample)", t.back()),
         fmt::format("the end of the flight {} describes, {} s", summary_file.string(), end_s),
         "all.csv and summary.json are not from one run"});
  }
}

}  // namespace

void export_run_acmi(const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  const std::filesystem::path summary_file = run_dir / "summary.json";
  const nlohmann::json summary = read_summary(summary_file);
  const AcmiOptions options = acmi_options(summary, summary_file);
  const RunTable table = RunTable::read(run_dir / "all.csv");
  check_track(table);
  check_same_run(summary, table, summary_file);
  write_file_atomically(out, acmi_text(acmi_frames(table), options));
}

void add_export_command(CLI::App& parent, int* exit_status) {
  CLI::App* group = parent.add_subcommand(
      "export", "Convert a run folder for viewers: `f111sim export acmi RUN_DIR` (Tacview)");
  group->require_subcommand(1);
  const auto [cmd, options] = add_command<ExportOptions>(
      *group, exit_status, "acmi",
      "Write a Tacview ACMI 2.2 file of a run folder (all.csv, summary.json): the aircraft, the\n"
      "manoeuvre's reference position, a bookmark at each manoeuvre start.\nSee " +
          doc_reference("visualisation.md") + ".",
      export_acmi);
  cmd->add_option("run_dir", options->run_dir, "Run folder (f111sim run --out)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", options->out, "ACMI file (default RUN_DIR/flight.acmi)");
}

}  // namespace f111::app
