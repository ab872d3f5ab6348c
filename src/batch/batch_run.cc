#include "f111/batch/batch_run.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <sstream>
#include <utility>

#include "f111/batch/figures.h"
#include "f111/batch/report.h"
#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/database/aircraft_database.h"
#include "f111/io/flight_recorder.h"
#include "f111/io/run_folder.h"
#include "f111/io/summary_json.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/sim/flight.h"

namespace f111 {
namespace {

using json = nlohmann::json;
using DatabaseKey = std::pair<std::string, std::string>;  // data folder, variant
using Databases = std::map<DatabaseKey, std::shared_ptr<const AircraftDatabase>>;

// The scenario as make_flight_plan reads it, or the reason it cannot be.
struct PreparedCase {
  std::optional<Scenario> scenario;
  std::string reason;
  DatabaseKey database;
};

// Empty: no data folder named or found, the built-in database is flown.
std::filesystem::path data_folder(const Scenario& scenario, const BatchOptions& options) {
  if (!options.data_dir.empty()) return options.data_dir;
  if (!scenario.aircraft.data_dir.empty()) return scenario.aircraft.data_dir;
  return find_data_dir().value_or(std::filesystem::path{});
}

PreparedCase prepare(const BatchCase& c, const Matrix& matrix, const BatchOptions& options) {
  PreparedCase prepared;
  try {
    prepared.scenario = parse_scenario(c.scenario, matrix.base_source);
    prepared.database = {data_folder(*prepared.scenario, options).string(),
                         prepared.scenario->aircraft.database};
  } catch (const std::exception& error) {
    prepared.reason = fmt::format("invalid scenario: {}", error.what());
  }
  return prepared;
}

// Loaded once each, before the threads start; a folder that cannot be read
// fails only the cases that use it.
Databases load_databases(const std::vector<PreparedCase>& prepared,
                         std::map<DatabaseKey, std::string>& load_errors) {
  Databases databases;
  for (const PreparedCase& p : prepared) {
    if (!p.scenario || databases.count(p.database) || load_errors.count(p.database)) continue;
    try {
      const auto& [folder, variant] = p.database;
      databases[p.database] = std::make_shared<const AircraftDatabase>(
          folder.empty()
              ? AircraftDatabase::builtin(variant)
              : AircraftDatabase::load(std::filesystem::path(folder) / "database", variant));
    } catch (const std::exception& error) {
      load_errors[p.database] = fmt::format("database not loaded: {}", error.what());
    }
  }
  return databases;
}

// Writes the case's files and follows its event figures.
class RecordingObserver : public FlightObserver {
 public:
  RecordingObserver(const std::filesystem::path& out_dir, const Matrix& matrix,
                    const std::function<bool()>& stop)
      : recorder_(out_dir), figures_(matrix.figures), stop_(stop) {}
  bool stop_requested() override { return stop_ && stop_(); }
  void on_sample(const Sample& sample) override {
    recorder_.write(sample);
    figures_.add(sample);
  }
  const CaseFigures& figures() const { return figures_; }
  // Writes the buffered rows; a write error (full disk) fails the case.
  void flush() { recorder_.flush(); }

 private:
  FlightRecorder recorder_;
  CaseFigures figures_;
  const std::function<bool()>& stop_;
};

void write_json(const std::filesystem::path& file, const json& document) {
  write_file_atomically(file, document.dump(2) + '\n');
}

std::string failure_reason(const FlightSummary& summary) {
  const FlightFailure& failure = *summary.failure;
  if (failure.manoeuvre == 0) return failure.reason;  // the trim
  return fmt::format("at {:.3f} s in manoeuvre {}: {}", failure.time_s, failure.manoeuvre,
                     failure.reason);
}

void fly_case(const Matrix& matrix, const Scenario& scenario,
              std::shared_ptr<const AircraftDatabase> database,
              const std::filesystem::path& case_dir, const std::function<bool()>& stop,
              ModelCache& models, CaseResult& result) {
  FlightPlan plan = make_flight_plan(scenario, std::move(database));
  plan.model = models.get(plan.database, plan.aircraft);
  RecordingObserver observer(case_dir, matrix, stop);
  const FlightSummary summary = fly(plan, observer);
  observer.flush();
  write_json(case_dir / "summary.json", to_json(summary, scenario.raw));
  result.figures = observer.figures().values(summary);
  result.ok = summary.ok();
  if (!result.ok) result.reason = failure_reason(summary);
}

// Never throws: whatever goes wrong is the case's failure reason.
CaseResult run_one(const Matrix& matrix, const BatchCase& c, const PreparedCase& prepared,
                   const Databases& databases, const std::map<DatabaseKey, std::string>& errors,
                   const BatchOptions& options, ModelCache& models) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult result{c.ordinal,
                    c.id,
                    c.labels,
                    false,
                    prepared.reason,
                    std::vector<std::optional<double>>(matrix.figures.size()),
                    0.0};
  if (options.stop_requested && options.stop_requested()) {
    result.reason = "not run: interrupted";
    return result;
  }
  try {
    const std::filesystem::path case_dir = options.out_dir / c.id;
    std::filesystem::create_directories(case_dir);
    // The case's mark while it flies, before its other files: a reader
    // (export acmi, --merge) refuses the folder until the end replaces it.
    write_json(case_dir / "summary.json", {{"status", kRunningStatus}, {"case_id", c.id}});
    write_json(case_dir / "scenario.json", c.scenario);
    if (prepared.scenario) {
      if (auto error = errors.find(prepared.database); error != errors.end()) {
        result.reason = error->second;
      } else {
        fly_case(matrix, *prepared.scenario, databases.at(prepared.database), case_dir,
                 options.stop_requested, models, result);
      }
    }
  } catch (const std::exception& error) {
    result.ok = false;
    result.reason = error.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string figure_text(const std::optional<double>& value) {
  return value ? format_value(*value) : std::string();
}

}  // namespace

ModelCache::ModelCache(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

std::shared_ptr<const AircraftModel> ModelCache::get(
    const std::shared_ptr<const AircraftDatabase>& database, const AircraftConfig& config) {
  // A linear search is right for a handful of models: each test is a
  // pointer and a few doubles.
  const auto found = std::find_if(models_.begin(), models_.end(), [&](const auto& model) {
    return model->built_for(*database, config);
  });
  if (found != models_.end()) {
    std::rotate(models_.begin(), found, found + 1);
    return models_.front();
  }
  if (models_.size() == capacity_) models_.pop_back();  // the least recently used
  models_.insert(models_.begin(), std::make_shared<const AircraftModel>(database, config));
  return models_.front();
}

std::vector<CaseResult> run_batch(const Matrix& matrix, const std::vector<BatchCase>& cases,
                                  const BatchOptions& options, const BatchProgress& progress) {
  std::vector<PreparedCase> prepared;
  for (const BatchCase& c : cases) prepared.push_back(prepare(c, matrix, options));
  std::map<DatabaseKey, std::string> load_errors;
  const Databases databases = load_databases(prepared, load_errors);

  std::vector<CaseResult> results(cases.size());
  const int jobs = options.jobs > 0 ? options.jobs : omp_get_max_threads();
  const int total = static_cast<int>(cases.size());
  int done = 0;
  // Each flight owns its plan, scratch and observer; the databases are
  // shared const, the models const within a thread (docs/batch.md, "Thread
  // safety").
#pragma omp parallel num_threads(jobs)
  {
    ModelCache models;
#pragma omp for schedule(dynamic)
    for (int i = 0; i < total; ++i) {
      const auto k = static_cast<std::size_t>(i);
      results[k] = run_one(matrix, cases[k], prepared[k], databases, load_errors, options, models);
#pragma omp critical(f111_batch_progress)
      {
        ++done;
        if (progress) progress(done, total, results[k]);
      }
    }
  }
  return results;
}

std::vector<std::string> batch_output_files(const Matrix& matrix,
                                            const std::vector<BatchCase>& cases,
                                            const std::string& index, const std::string& summary,
                                            bool report) {
  std::vector<std::string> outputs = {summary, index};
  const std::vector<std::string> run_files = run_output_files();
  for (const BatchCase& c : cases) {
    outputs.push_back(c.id + "/");
    outputs.push_back(c.id + "/scenario.json");
    for (const std::string& file : run_files) outputs.push_back(c.id + "/" + file);
  }
  if (report) {
    for (const MatrixTable& table : matrix.tables) {
      outputs.push_back(table.name + ".csv");
      outputs.push_back(table.name + ".md");
    }
  }
  return outputs;
}

std::string index_file_name(Shard shard) {
  if (shard.count == 1) return "index.csv";
  return fmt::format("index.shard-{}-of-{}.csv", shard.index, shard.count);
}

void check_written(const std::ostream& out, const std::filesystem::path& file,
                   const std::string& what) {
  if (out) return;
  throw OutputError(fmt::format("batch: the {} {} cannot be written", what, file.string()));
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    quoted += c;
    if (c == '"') quoted += '"';
  }
  return quoted + '"';
}

std::vector<std::string> index_columns(const Matrix& matrix) {
  std::vector<std::string> columns = {"case_id"};
  for (const MatrixAxis& axis : matrix.axes) columns.push_back(axis.name);
  columns.insert(columns.end(), {"status", "reason"});
  for (const MatrixFigure& figure : matrix.figures) columns.push_back(figure.name);
  return columns;
}

std::string matrix_hash(const std::vector<BatchCase>& all_cases) {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  const auto add = [&hash](std::string_view text) {
    for (const unsigned char c : text) {
      hash ^= c;
      hash *= 1099511628211ULL;  // FNV-1a 64 prime
    }
    hash ^= 0xFFU;  // a separator no UTF-8 text holds, so "ab","c" != "a","bc"
    hash *= 1099511628211ULL;
  };
  for (const BatchCase& c : all_cases) {
    add(c.id);
    for (const std::string& label : c.labels) add(label);
    add(c.scenario.dump());
  }
  return fmt::format("{:016x}", hash);
}

void write_index_csv(std::ostream& out, const Matrix& matrix,
                     const std::vector<CaseResult>& results, const std::string& matrix_hash) {
  const char* separator = "";
  for (const std::string& column : index_columns(matrix)) {
    out << separator << csv_field(column);
    separator = ",";
  }
  if (!matrix_hash.empty()) out << ",matrix_hash";
  out << '\n';
  for (const CaseResult& result : results) {
    out << csv_field(result.id);
    for (const std::string& label : result.labels) out << ',' << csv_field(label);
    out << ',' << (result.ok ? "ok" : "failed") << ',' << csv_field(result.reason);
    for (const std::optional<double>& value : result.figures) out << ',' << figure_text(value);
    if (!matrix_hash.empty()) out << ',' << matrix_hash;
    out << '\n';
  }
}

void write_index_file(const std::filesystem::path& file, const Matrix& matrix,
                      const std::vector<CaseResult>& results, const std::string& matrix_hash) {
  std::filesystem::create_directories(file.parent_path());
  std::ostringstream out;
  write_index_csv(out, matrix, results, matrix_hash);
  write_file_atomically(file, out.str());
}

std::vector<CaseResult> merge_shard_indexes(const Matrix& matrix,
                                            const std::filesystem::path& out_dir, int shard_count) {
  const auto merge_error = [](std::string field, std::string value, std::string allowed,
                              std::string problem) {
    return InputError({.source = "batch --merge",
                       .field = std::move(field),
                       .value = std::move(value),
                       .allowed = std::move(allowed),
                       .problem = std::move(problem)});
  };
  if (shard_count < 2 || shard_count > kMaxShards) {
    throw merge_error("--merge", std::to_string(shard_count),
                      fmt::format("2 to {} shards", kMaxShards),
                      "one shard is the whole run: its index is index.csv already");
  }
  const std::vector<BatchCase> all_cases = expand_cases(matrix);
  const std::string hash = matrix_hash(all_cases);
  std::map<std::string, std::size_t> position;  // case id -> index in all_cases
  for (std::size_t i = 0; i < all_cases.size(); ++i) position[all_cases[i].id] = i;
  std::vector<std::optional<CaseResult>> merged(all_cases.size());
  for (int k = 1; k <= shard_count; ++k) {
    const std::filesystem::path file = out_dir / index_file_name({k, shard_count});
    if (!std::filesystem::is_regular_file(file)) {
      throw merge_error(
          "shard index", file.string(),
          fmt::format("the index of every shard 1..{} in {}", shard_count, out_dir.string()),
          "missing (has that shard run?)");
    }
    const std::vector<std::vector<std::string>> records = parse_csv(read_whole_file(file));
    std::vector<std::string> header = index_columns(matrix);
    header.emplace_back("matrix_hash");
    if (records.empty() || records.front() != header) {
      throw merge_error("shard index", file.string(),
                        fmt::format("the columns {}", fmt::join(header, ",")),
                        "not a shard index of this matrix (run the shard again)");
    }
    for (std::size_t r = 1; r < records.size(); ++r) {
      const std::vector<std::string>& fields = records[r];
      const std::string where = fmt::format("{}:{}", file.string(), r + 1);
      if (fields.size() != header.size()) {
        throw merge_error("shard index", where, fmt::format("{} fields", header.size()),
                          fmt::format("{} fields", fields.size()));
      }
      if (fields.back() != hash) {
        throw merge_error("matrix_hash", where + ": " + fields.back(), "this matrix's " + hash,
                          "the row was written for another matrix (changed since the shard ran? "
                          "run the shard again)");
      }
      const auto found = position.find(fields.front());
      const bool of_this_shard =
          found != position.end() &&
          static_cast<int>(found->second % static_cast<std::size_t>(shard_count)) == k - 1;
      if (!of_this_shard) {
        throw merge_error("case_id", where + ": " + fields.front(),
                          fmt::format("a case of shard {}/{} of this matrix", k, shard_count),
                          "a foreign row");
      }
      if (merged[found->second]) {
        throw merge_error("case_id", where + ": " + fields.front(), "each case once",
                          "listed twice");
      }
      std::vector<std::string> fields_without_hash(fields.begin(), fields.end() - 1);
      merged[found->second] = read_index_record(fields_without_hash, matrix);
    }
  }
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < all_cases.size(); ++i) {
    if (!merged[i]) {
      throw merge_error("case", all_cases[i].id, "every case of the matrix in some shard's index",
                        fmt::format("no shard of {} lists it", shard_count));
    }
    CaseResult& result = *merged[i];
    if (result.ok) {
      const std::filesystem::path summary = out_dir / result.id / "summary.json";
      if (case_summary_status(summary) != "ok") {
        throw merge_error(
            "case", result.id,
            "a folder with the committed summary.json (ok) its "
            "shard wrote",
            fmt::format("the index says ok, but {} is {}", summary.string(),
                        std::filesystem::exists(summary) ? "not an ok summary" : "missing"));
      }
    }
    results.push_back(std::move(result));
  }
  write_index_file(out_dir / "index.csv", matrix, results);
  return results;
}

std::string case_summary_status(const std::filesystem::path& summary) {
  std::ifstream in(summary);
  if (!in) return "";
  const json document = json::parse(in, nullptr, false);
  if (!document.is_object() || !document.contains("status") || !document["status"].is_string()) {
    return "";
  }
  return document["status"].get<std::string>();
}

}  // namespace f111
