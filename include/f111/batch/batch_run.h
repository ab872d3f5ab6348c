#pragma once

// Running a matrix's cases (docs/batch.md): each case an independent flight
// (trim, manoeuvres) in its own output folder, in parallel over the local
// cores with OpenMP; a failed case is recorded with its reason and does not
// stop the others. The index CSV lists every case run, its labels, status,
// reason and the matrix's end-of-manoeuvre figures.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "f111/aircraft/aircraft.h"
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

// One thread's models, one per database and aircraft configuration met,
// at most `capacity` of them (the least recently used is dropped): building
// a model slices the tables at the case's sweep (~5 % of a case,
// docs/performance.md), so neighbouring cases that share a configuration
// share it, while a sweep of many distinct configurations (drag indices,
// sweeps) holds at most capacity x ~0.9 MB per thread, not ~0.9 MB a case.
class ModelCache {
 public:
  static constexpr std::size_t kDefaultCapacity = 8;
  explicit ModelCache(std::size_t capacity = kDefaultCapacity);
  std::shared_ptr<const AircraftModel> get(const std::shared_ptr<const AircraftDatabase>& database,
                                           const AircraftConfig& config);
  std::size_t size() const { return models_.size(); }
  std::size_t capacity() const { return capacity_; }

 private:
  std::size_t capacity_;
  std::vector<std::shared_ptr<const AircraftModel>> models_;  // most recently used first
};

// Called once per finished case (serialised), with the count done so far.
using BatchProgress = std::function<void(int done, int total, const CaseResult& result)>;

// Runs the cases into options.out_dir/<case id>/ (scenario.json, all.csv and
// the subset files, summary.json) and returns their results in the order
// of `cases`. Each distinct database (data folder, variant) is loaded once
// and shared const between the threads.
std::vector<CaseResult> run_batch(const Matrix& matrix, const std::vector<BatchCase>& cases,
                                  const BatchOptions& options, const BatchProgress& progress = {});

// What a batch (or one shard of it) writes into its folder, for its
// manifest (f111/io/run_folder.h): the summary and index files named, each
// case's folder and files, and with `report` the matrix's tables.
std::vector<std::string> batch_output_files(const Matrix& matrix,
                                            const std::vector<BatchCase>& cases,
                                            const std::string& index, const std::string& summary,
                                            bool report);

// index.csv for a whole run, index.shard-K-of-N.csv for a shard, so that
// shards writing into one shared folder do not overwrite each other.
std::string index_file_name(Shard shard);

// The index's columns: case_id, one per axis (labels), status (ok |
// failed), reason, one per figure (empty when its manoeuvre was not reached
// or its event did not happen).
std::vector<std::string> index_columns(const Matrix& matrix);

// A content hash of the matrix as flown: every case's id, labels and
// generated scenario (so a changed base, axis or rule changes it), as 16
// hexadecimal digits (64-bit FNV-1a).
std::string matrix_hash(const std::vector<BatchCase>& all_cases);

// The index: a header of index_columns, then one row per result. A shard's
// index (matrix_hash given) has one more column, matrix_hash, holding it in
// every row, so that --merge can tell each row came from this matrix.
void write_index_csv(std::ostream& out, const Matrix& matrix,
                     const std::vector<CaseResult>& results, const std::string& matrix_hash = "");
void write_index_file(const std::filesystem::path& file, const Matrix& matrix,
                      const std::vector<CaseResult>& results, const std::string& matrix_hash = "");

// Joins out_dir's index.shard-K-of-N.csv (K = 1..shard_count, 2 or more)
// into out_dir/index.csv in case order and returns the merged cases.
// Throws InputError naming the missing shard file, a shard's row of
// another matrix (matrix_hash not this matrix's) or of another shard, a
// case listed twice, a case no shard lists, and an "ok" case whose folder
// holds no committed summary.json of status ok.
std::vector<CaseResult> merge_shard_indexes(const Matrix& matrix,
                                            const std::filesystem::path& out_dir, int shard_count);

// The status of a case folder's summary.json ("" when it is missing or not
// a summary): "running" until the case has ended.
std::string case_summary_status(const std::filesystem::path& summary);

// A CSV field, quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& text);

// Throws OutputError (exit 1) naming the file when `out` failed.
void check_written(const std::ostream& out, const std::filesystem::path& file,
                   const std::string& what);

}  // namespace f111
