#pragma once

// Running a matrix's cases (docs/batch.md): each case an independent flight
// (trim, manoeuvres) in its own output folder, in parallel over the local
// cores with OpenMP; a failed case is recorded with its reason and does not
// stop the others. The index CSV lists every case run, its labels, status,
// reason and the matrix's end-of-manoeuvre figures.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "f111/batch/matrix.h"

namespace f111 {

struct CaseResult {
  int ordinal = 0;
  std::string id;
  std::vector<std::string> labels;
  bool ok = false;
  std::string reason;                          // why it failed; empty when ok
  std::vector<std::optional<double>> figures;  // per matrix figure; empty when not reached
  double wall_time_s = 0.0;
};

struct BatchOptions {
  std::filesystem::path out_dir = "out";
  int jobs = 0;                    // threads; 0 = OpenMP's default (the local cores)
  std::filesystem::path data_dir;  // holds database/; empty = each scenario's, else shipped
  // Polled by every flight each step and before each case: true ends the
  // flights in progress as interrupted (their summary.json says so) and
  // starts no more; the index lists every case, those not run as failed
  // with reason "not run: interrupted" (e.g. a signal handler's flag).
  std::function<bool()> stop_requested;
};

// Called once per finished case (serialised), with the count done so far.
using BatchProgress = std::function<void(int done, int total, const CaseResult& result)>;

// Runs the cases into options.out_dir/<case id>/ (scenario.json, all.csv and
// the subset files, summary.json) and returns their results in the order
// of `cases`. Each distinct database (data folder, variant) is loaded once
// and shared const between the threads.
std::vector<CaseResult> run_batch(const Matrix& matrix, const std::vector<BatchCase>& cases,
                                  const BatchOptions& options, const BatchProgress& progress = {});

// index.csv for a whole run, index.shard-K-of-N.csv for a shard, so that
// shards writing into one shared folder do not overwrite each other.
std::string index_file_name(Shard shard);

// The index's columns: case_id, one per axis (labels), status (ok |
// failed), reason, one per figure (empty when its manoeuvre was not reached
// or its event did not happen).
std::vector<std::string> index_columns(const Matrix& matrix);

// The index: a header of index_columns, then one row per result.
void write_index_csv(std::ostream& out, const Matrix& matrix,
                     const std::vector<CaseResult>& results);
void write_index_file(const std::filesystem::path& file, const Matrix& matrix,
                      const std::vector<CaseResult>& results);

// Joins out_dir's index.shard-K-of-N.csv (K = 1..shard_count) into
// out_dir/index.csv in case order and returns the merged cases. Throws
// InputError naming the missing shard file or the first case no shard
// lists.
std::vector<CaseResult> merge_shard_indexes(const Matrix& matrix,
                                            const std::filesystem::path& out_dir, int shard_count);

// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& text);

// Throws OutputError (exit 1) naming the file when `out` failed.
void check_written(const std::ostream& out, const std::filesystem::path& file,
                   const std::string& what);

}  // namespace f111
