#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "command_support.h"
#include "f111/batch/batch_run.h"
#include "f111/batch/matrix.h"
#include "f111/batch/report.h"
#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/io/run_folder.h"

namespace f111::app {
namespace {

struct BatchCommandOptions {
  std::string matrix;
  std::string out_dir = "batch-out";
  int jobs = 0;
  std::string shard = "1/1";
  std::string data_dir;
  int merge = 0;
  bool keep_going = false;
  bool no_plots = false;
  std::string command_line;  // for the batch's summary
};

class Progress {
 public:
  Progress() : terminal_(isatty(fileno(stderr)) != 0) {}
  void operator()(int done, int total, const CaseResult& result) const {
    if (terminal_) {
      fmt::print(stderr, "\r[{}/{}] {} {} ({:.1f} s)\033[K", done, total, result.id,
                 result.ok ? "ok" : "FAILED", result.wall_time_s);
      if (done == total) fmt::print(stderr, "\n");
    }
    if (!result.ok) {
      fmt::print(stderr, "{}f111sim batch: case {} failed: {}\n", terminal_ ? "\r\033[K" : "",
                 result.id, result.reason);
    }
  }

 private:
  bool terminal_;
};

// The files directly in `dir` (for what the plot scripts added).
std::set<std::string> folder_files(const std::filesystem::path& dir) {
  std::set<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file(error)) names.insert(entry.path().filename().string());
  }
  return names;
}

// The matrix's tables, then its plots (docs/batch.md): a missing Python or
// matplotlib fails the command after the runs and tables are written. The
// files the plot scripts add to the folder join `manifest`'s list.
int write_report(const Matrix& matrix, const std::filesystem::path& out_dir, bool plots,
                 Console& console, const std::filesystem::path& manifest) {
  for (const std::filesystem::path& table : write_tables(matrix, out_dir)) {
    console.print(fmt::format("Table: {}\n", table.string()));
  }
  if (!plots || matrix.plots.empty()) return kExitOk;
  const std::set<std::string> before = folder_files(out_dir);
  const std::vector<std::string> problems = run_plots(matrix, out_dir);
  std::vector<std::string> entries = read_manifest(manifest);
  for (const std::string& name : folder_files(out_dir)) {
    if (!before.count(name) && name.rfind(".f111sim", 0) != 0) entries.push_back(name);
  }
  write_manifest(manifest, entries);
  for (const std::string& problem : problems) {
    fmt::print(stderr, "f111sim batch: plots not made: {}\n", problem);
  }
  if (problems.empty()) {
    console.print(
        fmt::format("Plots: {} script(s) run in {}\n", matrix.plots.size(), out_dir.string()));
    return kExitOk;
  }
  fmt::print(stderr, "f111sim batch: the runs, the index and the tables in {} are complete\n",
             out_dir.string());
  return kExitFailure;
}

// The batch's own summary (summary.json, or summary.shard-K-of-N.json for
// a shard): "running" before the first case folder, then its end.
void write_batch_summary(const std::filesystem::path& file, const std::string& status,
                         const std::string& command, const std::string& hash,
                         const std::string& index, std::size_t cases, long failed) {
  nlohmann::json document = {
      {"status", status},    {"command", command}, {"pid", static_cast<long>(getpid())},
      {"matrix_hash", hash}, {"index", index},     {"cases", cases}};
  if (status != kRunningStatus) document["failed_cases"] = failed;
  write_file_atomically(file, document.dump(2) + '\n');
}

std::string batch_status(long failed, int report) {
  if (stop_signal() != 0) return "interrupted";
  return failed == 0 && report == kExitOk ? "ok" : "failed";
}

std::string shard_suffix(Shard shard) {
  return shard.count == 1 ? "" : fmt::format(".shard-{}-of-{}", shard.index, shard.count);
}

// Every shard must have ended (committed its summary; one still running
// or killed says "running") and have run this matrix (its hash).
void check_shards_committed(const std::filesystem::path& out_dir, int shards,
                            const std::string& hash) {
  for (int k = 1; k <= shards; ++k) {
    const std::filesystem::path summary =
        out_dir / fmt::format("summary{}.json", shard_suffix({k, shards}));
    const std::string status = case_summary_status(summary);
    if (status == kRunningStatus) {
      throw InputError({.source = "batch --merge",
                        .field = "shard",
                        .value = summary.string(),
                        .allowed = "every shard ended (its summary ok, failed or interrupted)",
                        .problem = "status running: the shard is still running, or was killed "
                                   "before its end (run it again)"});
    }
    std::ifstream in(summary);
    const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
    if (!status.empty() && document.is_object() && document.value("matrix_hash", "") != hash) {
      throw InputError({.source = "batch --merge",
                        .field = "matrix_hash",
                        .value = summary.string() + ": " + document.value("matrix_hash", ""),
                        .allowed = "this matrix's " + hash,
                        .problem = "the shard ran another matrix (changed since? run it again)"});
    }
  }
}

int run_batch_command(const BatchCommandOptions& options) {
  // With --keep-going the generated scenarios are not checked up front: an
  // invalid one fails its case only.
  const Matrix matrix = load_matrix(options.matrix, !options.keep_going);
  const std::filesystem::path out_dir = options.out_dir;
  if (options.merge == 1) {
    throw option_error("--merge", "1", fmt::format("2 to {} shards", kMaxShards),
                       "one shard is the whole run: its index is index.csv already");
  }
  // Before any folder is made: bad usage creates no output.
  const Shard shard = options.merge > 0 ? Shard{} : parse_shard(options.shard);
  check_output_dir("--out", out_dir);
  const std::vector<BatchCase> all_cases = expand_cases(matrix);
  const std::string hash = matrix_hash(all_cases);
  Console console("batch");
  if (options.merge > 0) {
    // The shards are done: the folder is the merge's alone. Its manifest is
    // its own, so that the shards' files stay.
    const std::string manifest = std::string(kManifestFile) + ".merge";
    std::vector<std::string> outputs = {"summary.json", "index.csv"};
    for (const MatrixTable& table : matrix.tables) {
      outputs.insert(outputs.end(), {table.name + ".csv", table.name + ".md"});
    }
    const FolderLease lease = take_output_folder(out_dir, "batch --merge", manifest, outputs,
                                                 LockMode::kExclusive, false);
    check_shards_committed(out_dir, options.merge, hash);
    write_batch_summary(out_dir / "summary.json", kRunningStatus, options.command_line, hash,
                        "index.csv", all_cases.size(), 0);
    return committing_errors(out_dir / "summary.json", options.command_line, [&] {
      const std::vector<CaseResult> merged = merge_shard_indexes(matrix, out_dir, options.merge);
      const auto failed = std::count_if(merged.begin(), merged.end(),
                                        [](const CaseResult& result) { return !result.ok; });
      console.print(fmt::format("Merged {} shard indexes into {}: {} cases, {} failed\n",
                                options.merge, (out_dir / "index.csv").string(), merged.size(),
                                failed));
      const int report =
          write_report(matrix, out_dir, !options.no_plots, console, out_dir / manifest);
      write_batch_summary(out_dir / "summary.json", batch_status(failed, report),
                          options.command_line, hash, "index.csv", merged.size(), failed);
      // The same contract as an unsharded run: 1 if any case failed.
      return failed == 0 && report == kExitOk ? kExitOk : kExitFailure;
    });
  }
  const std::vector<BatchCase> cases = select_shard(all_cases, shard);
  const std::string index_name = index_file_name(shard);
  const std::string summary_name = fmt::format("summary{}.json", shard_suffix(shard));
  const std::string manifest = std::string(kManifestFile) + shard_suffix(shard);
  // Shards share the folder (a shared lock; each its own exclusive one);
  // a whole run or a merge has it alone.
  const FolderLease lease = take_output_folder(
      out_dir, "batch", manifest,
      batch_output_files(matrix, cases, index_name, summary_name, shard.count == 1),
      shard.count == 1 ? LockMode::kExclusive : LockMode::kShared);
  watch_stop_signals();
  write_batch_summary(out_dir / summary_name, kRunningStatus, options.command_line, hash,
                      index_name, cases.size(), 0);
  return committing_errors(out_dir / summary_name, options.command_line, [&] {
    BatchOptions batch{out_dir, options.jobs, options.data_dir, [] { return stop_signal() != 0; }};
    const auto start = std::chrono::steady_clock::now();
    const std::vector<CaseResult> results = run_batch(matrix, cases, batch, Progress());
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::filesystem::path index = out_dir / index_name;
    write_index_file(index, matrix, results, shard.count == 1 ? "" : hash);
    const auto failed = std::count_if(results.begin(), results.end(),
                                      [](const CaseResult& result) { return !result.ok; });
    console.print(fmt::format(
        "{} cases (shard {}/{}): {} ok, {} failed; {:.2f} s wall time with {} threads\n",
        results.size(), shard.index, shard.count, static_cast<long>(results.size()) - failed,
        failed, wall_s, options.jobs > 0 ? fmt::format("{}", options.jobs) : "all"));
    console.print(fmt::format("Index: {}\n", index.string()));
    // A shard writes no report: --merge does, from the whole index; nor does
    // an interrupted batch (its index lists the cases not run).
    const int report =
        shard.count == 1 && stop_signal() == 0
            ? write_report(matrix, out_dir, !options.no_plots, console, out_dir / manifest)
            : kExitOk;
    write_batch_summary(out_dir / summary_name, batch_status(failed, report), options.command_line,
                        hash, index_name, results.size(), failed);
    return failed == 0 && report == kExitOk ? kExitOk : kExitFailure;
  });
}

}  // namespace

void add_batch_command(CLI::App& parent, int* exit_status, const std::string& command_line) {
  const auto [cmd, options] = add_command<BatchCommandOptions>(
      parent, exit_status, "batch",
      "Run a scenario matrix: every case an independent flight, in parallel, into\n"
      "--out/<case id>/, and an index CSV of the cases, their status and figures.\n"
      "Exit status 2 for a bad matrix (every problem listed), 1 if any case failed.\n"
      "See " +
          doc_reference("batch.md") + ".",
      run_batch_command);
  options->command_line = command_line;
  cmd->add_option("matrix", options->matrix, "Matrix file (JSON)")->required();
  cmd->add_option("--out", options->out_dir,
                  "Output folder (created if missing; default "
                  "batch-out)");
  cmd->add_option("--jobs", options->jobs, "Threads (default: every local core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", options->shard,
                  "Run only slice K of N (K/N, 1-based, round-robin); its index is\n"
                  "index.shard-K-of-N.csv");
  cmd->add_option("--merge", options->merge,
                  "Run nothing: join the N shard indexes in --out into index.csv")
      ->check(CLI::Range(1, kMaxShards));
  add_data_dir_option(*cmd, options->data_dir,
                      "Folder holding database/ (default: each scenario's, else the shipped data)");
  cmd->add_flag("--keep-going", options->keep_going,
                "Do not check the generated scenarios first: an invalid one fails its case only");
  cmd->add_flag("--no-plots", options->no_plots,
                "Do not run the matrix's plotting scripts (the tables are still written)");
}

}  // namespace f111::app
