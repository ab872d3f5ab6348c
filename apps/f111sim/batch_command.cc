#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "command_support.h"
#include "f111/batch/batch_run.h"
#include "f111/batch/matrix.h"
#include "f111/batch/report.h"
#include "f111/common/error.h"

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

// The matrix's tables, then its plots (docs/batch.md): a missing Python or
// matplotlib fails the command after the runs and tables are written.
int write_report(const Matrix& matrix, const std::filesystem::path& out_dir, bool plots) {
  for (const std::filesystem::path& table : write_tables(matrix, out_dir)) {
    fmt::print("Table: {}\n", table.string());
  }
  if (!plots || matrix.plots.empty()) return kExitOk;
  const std::vector<std::string> problems = run_plots(matrix, out_dir);
  for (const std::string& problem : problems) {
    fmt::print(stderr, "f111sim batch: plots not made: {}\n", problem);
  }
  if (problems.empty()) {
    fmt::print("Plots: {} script(s) run in {}\n", matrix.plots.size(), out_dir.string());
    return kExitOk;
  }
  fmt::print(stderr, "f111sim batch: the runs, the index and the tables in {} are complete\n",
             out_dir.string());
  return kExitFailure;
}

int run_batch_command(const BatchCommandOptions& options) {
  // With --keep-going the generated scenarios are not checked up front: an
  // invalid one fails its case only.
  const Matrix matrix = load_matrix(options.matrix, !options.keep_going);
  const std::filesystem::path out_dir = options.out_dir;
  check_output_dir("--out", out_dir);
  if (options.merge > 0) {
    const std::vector<CaseResult> merged = merge_shard_indexes(matrix, out_dir, options.merge);
    const auto failed = std::count_if(merged.begin(), merged.end(),
                                      [](const CaseResult& result) { return !result.ok; });
    fmt::print("Merged {} shard indexes into {}: {} cases, {} failed\n", options.merge,
               (out_dir / "index.csv").string(), merged.size(), failed);
    const int report = write_report(matrix, out_dir, !options.no_plots);
    // The same contract as an unsharded run: 1 if any case failed.
    return failed == 0 && report == kExitOk ? kExitOk : kExitFailure;
  }
  const Shard shard = parse_shard(options.shard);
  const std::vector<BatchCase> cases = select_shard(expand_cases(matrix), shard);
  watch_stop_signals();
  BatchOptions batch{out_dir, options.jobs, options.data_dir, [] { return stop_signal() != 0; }};
  const auto start = std::chrono::steady_clock::now();
  const std::vector<CaseResult> results = run_batch(matrix, cases, batch, Progress());
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::filesystem::path index = out_dir / index_file_name(shard);
  write_index_file(index, matrix, results);
  const auto failed = std::count_if(results.begin(), results.end(),
                                    [](const CaseResult& result) { return !result.ok; });
  fmt::print("{} cases (shard {}/{}): {} ok, {} failed; {:.2f} s wall time with {} threads\n",
             results.size(), shard.index, shard.count, static_cast<long>(results.size()) - failed,
             failed, wall_s, options.jobs > 0 ? fmt::format("{}", options.jobs) : "all");
  fmt::print("Index: {}\n", index.string());
  // A shard writes no report: --merge does, from the whole index; nor does
  // an interrupted batch (its index lists the cases not run).
  const int report = shard.count == 1 && stop_signal() == 0
                         ? write_report(matrix, out_dir, !options.no_plots)
                         : kExitOk;
  return failed == 0 && report == kExitOk ? kExitOk : kExitFailure;
}

}  // namespace

void add_batch_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<BatchCommandOptions>(
      parent, exit_status, "batch",
      "Run a scenario matrix (docs/batch.md): every case an independent flight, in parallel,\n"
      "into --out/<case id>/, and an index CSV of the cases, their status and figures.\n"
      "Exit status 2 for a bad matrix (every problem listed), 1 if any case failed.",
      run_batch_command);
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
      ->check(CLI::Range(1, 100000));
  add_data_dir_option(*cmd, options->data_dir,
                      "Folder holding database/ (default: each scenario's, else the shipped data)");
  cmd->add_flag("--keep-going", options->keep_going,
                "Do not check the generated scenarios first: an invalid one fails its case only");
  cmd->add_flag("--no-plots", options->no_plots,
                "Do not run the matrix's plotting scripts (the tables are still written)");
}

}  // namespace f111::app
