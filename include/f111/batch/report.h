#pragma once

// The report step of a batch (docs/batch.md, "Tables" and "Plots"), run
// after the cases (or after --merge) from the index alone: the matrix's
// tables of figures as OUT/<name>.csv and OUT/<name>.md, then its plotting
// scripts as subprocesses.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "f111/batch/batch_run.h"
#include "f111/batch/matrix.h"

namespace f111 {

// The records of a CSV text (RFC 4180: quoted fields may hold commas,
// quotes and line breaks).
std::vector<std::vector<std::string>> parse_csv(std::string_view text);

// One record of an index (its fields, as many as index_columns(matrix)).
CaseResult read_index_record(const std::vector<std::string>& fields, const Matrix& matrix);

// An index written by write_index_file (or merged) read back: ids, labels,
// status, reason and figures (an empty field is no value). Throws
// InputError when the file is missing or its columns are not the matrix's.
std::vector<CaseResult> read_index_file(const std::filesystem::path& file, const Matrix& matrix);

// A table's cell text: the figure of the one case at (row label, column
// label), "" when the matrix has no such case, "failed" for a failed case,
// "not reached" when the case has no value (its event did not happen).
// Numbers have `digits` decimals, or format_value's 10 significant digits
// when digits is empty.
std::string table_cell(const Matrix& matrix, const MatrixTable& table,
                       const std::vector<CaseResult>& results, std::size_t row_label,
                       std::size_t column_label, const MatrixTable::Cell& cell,
                       std::optional<int> digits);

// CSV: the rows axis, then per cell figure and column label a column
// "<figure>:<label>", numbers in full. Markdown: the title, headings
// "<heading> <label>", numbers with the table's digits.
std::string table_csv(const Matrix& matrix, const MatrixTable& table,
                      const std::vector<CaseResult>& results);
std::string table_markdown(const Matrix& matrix, const MatrixTable& table,
                           const std::vector<CaseResult>& results);

// Reads out_dir/index.csv and writes every table; returns the files written.
std::vector<std::filesystem::path> write_tables(const Matrix& matrix,
                                                const std::filesystem::path& out_dir);

// Where a plot script is looked for: beside the running executable (an
// installed f111sim's bin/; the build tree's bin/ links the scripts there).
std::vector<std::filesystem::path> plot_script_candidates(const std::string& script);

// The Python that runs the scripts: $F111_PYTHON if set, else Debian's
// /usr/bin/python3 (which has matplotlib), else python3 on PATH.
std::optional<std::filesystem::path> find_python();

// Runs every plot of the matrix as `python SCRIPT OUT_DIR ARGS...` after
// checking that Python, matplotlib and the script are there. Returns what
// went wrong, one message each, naming what is missing; empty when every
// plot was made.
std::vector<std::string> run_plots(const Matrix& matrix, const std::filesystem::path& out_dir);

// The same for any list of scripts (f111sim tune runs f111sim-plot-gains so).
std::vector<std::string> run_plot_scripts(const std::vector<MatrixPlot>& plots,
                                          const std::filesystem::path& out_dir);

}  // namespace f111
