#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "bindings.h"
#include "f111/batch/batch_run.h"
#include "f111/batch/matrix.h"
#include "f111/io/run_folder.h"
#include "f111/scenario/scenario.h"

namespace f111::python {
namespace {

Matrix read_matrix_argument(const DocumentArgument& argument) {
  if (argument.is_file) {
    if (!std::filesystem::is_regular_file(argument.file)) {
      throw_argument_error("batch", "matrix", argument.file.string(),
                           "a readable matrix file (JSON, docs/batch.md) or a dict");
    }
    return load_matrix(argument.file);
  }
  std::vector<ScenarioProblem> problems = validate_matrix(argument.document, kDictSource);
  if (!problems.empty()) throw ScenarioError(kDictSource, std::move(problems));
  return parse_matrix(argument.document, kDictSource);
}

struct BatchOutcome {
  Matrix matrix;
  std::vector<CaseResult> results;
};

BatchOutcome run_matrix(const DocumentArgument& argument, const BatchOptions& options) {
  Matrix matrix = read_matrix_argument(argument);
  const std::vector<BatchCase> cases = expand_cases(matrix);
  // A writer of the folder as `f111sim batch` is (docs/robustness.md).
  prepare_out_folder("batch", options.out_dir);
  const FolderLease lease =
      take_folder(options.out_dir, "f111sim.batch", kManifestFile,
                  batch_output_files(matrix, cases, index_file_name({}), "summary.json", false),
                  LockMode::kExclusive);
  std::vector<CaseResult> results = run_batch(matrix, cases, options);
  write_index_file(options.out_dir / index_file_name({}), matrix, results);
  return {std::move(matrix), std::move(results)};
}

// The index by column, named as index.csv's header: str lists for the id,
// the labels, status and reason; float arrays (NaN where empty) for the
// figures.
py::dict index_columns_of(const BatchOutcome& outcome) {
  const std::vector<std::string> names = index_columns(outcome.matrix);
  const std::size_t axes = outcome.matrix.axes.size();
  std::vector<py::list> text(axes + 3);
  std::vector<std::vector<double>> figures(outcome.matrix.figures.size());
  for (const CaseResult& result : outcome.results) {
    text[0].append(result.id);
    for (std::size_t a = 0; a < axes; ++a) text[a + 1].append(result.labels[a]);
    text[axes + 1].append(result.ok ? "ok" : "failed");
    text[axes + 2].append(result.reason);
    for (std::size_t f = 0; f < figures.size(); ++f) {
      figures[f].push_back(result.figures[f].value_or(std::numeric_limits<double>::quiet_NaN()));
    }
  }
  py::dict columns;
  for (std::size_t i = 0; i < text.size(); ++i) columns[py::str(names[i])] = text[i];
  for (std::size_t f = 0; f < figures.size(); ++f) {
    columns[py::str(names[text.size() + f])] = owning_array(std::move(figures[f]));
  }
  return columns;
}

py::dict batch(py::handle matrix, py::handle out, int jobs, py::handle data_dir) {
  // The CLI's --jobs cap: more threads than that only exhausts the memory.
  constexpr int kMaxJobs = 1024;
  if (jobs < 0 || jobs > kMaxJobs)
    throw_argument_error("batch", "jobs", std::to_string(jobs), "0 (every core) to 1024 threads");
  const DocumentArgument argument = read_document_argument(matrix);
  // No stop hook: the OpenMP threads cannot take the GIL to poll for signals.
  const BatchOptions options{optional_path(out), jobs, optional_path(data_dir), {}};
  BatchOutcome outcome;
  {
    py::gil_scoped_release release;
    outcome = run_matrix(argument, options);
  }
  py::dict result;
  result["columns"] = index_columns_of(outcome);
  py::list wall;
  for (const CaseResult& r : outcome.results) wall.append(r.wall_time_s);
  result["wall_time_s"] = wall;
  return result;
}

}  // namespace

void bind_batch(py::module_& module) {
  module.def("_batch", batch, py::arg("matrix"), py::kw_only(), py::arg("out"), py::arg("jobs"),
             py::arg("data_dir"));
}

}  // namespace f111::python
