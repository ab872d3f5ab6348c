#include "f111/batch/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/io/flight_recorder.h"

namespace f111 {
namespace {

constexpr std::string_view kNoCase = "";
constexpr std::string_view kFailed = "failed";
constexpr std::string_view kNotReached = "not reached";
// Columns of index.csv before the figures: case_id, the axes, status, reason.
constexpr std::size_t kIndexColumnsBesideAxes = 3;

InputError index_error(const std::filesystem::path& file, const std::string& value,
                       const std::string& problem) {
  return InputError({.source = "batch report",
                     .field = "index",
                     .value = file.string() + (value.empty() ? "" : ": " + value),
                     .allowed = "the index.csv f111sim batch writes for this matrix",
                     .problem = problem});
}

std::optional<double> figure_value(const std::string& text) {
  if (text.empty()) return std::nullopt;
  return text == "nan" ? std::nan("") : std::stod(text);
}

}  // namespace

CaseResult read_index_record(const std::vector<std::string>& fields, const Matrix& matrix) {
  CaseResult result;
  result.id = fields[0];
  result.ordinal = std::atoi(result.id.c_str());
  const std::size_t axes = matrix.axes.size();
  result.labels.assign(fields.begin() + 1, fields.begin() + static_cast<long>(axes) + 1);
  result.ok = fields[axes + 1] == "ok";
  result.reason = fields[axes + 2];
  for (std::size_t f = axes + kIndexColumnsBesideAxes; f < fields.size(); ++f) {
    result.figures.push_back(figure_value(fields[f]));
  }
  return result;
}

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const CaseResult* case_at(const MatrixTable& table, const std::vector<CaseResult>& results,
                          const std::string& row, const std::string& column) {
  for (const CaseResult& result : results) {
    if (result.labels[table.rows_axis] == row && result.labels[table.columns_axis] == column &&
        rule_matches(table.where, result.labels)) {
      return &result;
    }
  }
  return nullptr;
}

std::string number_text(double value, std::optional<int> digits) {
  return digits ? fmt::format("{:.{}f}", value, *digits) : format_value(value);
}

// Calls visit(column label index, cell) in the order the columns are
// written: per cell figure, every column label.
template <typename Visit>
void for_each_column(const Matrix& matrix, const MatrixTable& table, Visit visit) {
  for (const MatrixTable::Cell& cell : table.cells) {
    for (std::size_t c = 0; c < matrix.axes[table.columns_axis].labels.size(); ++c) {
      visit(c, cell);
    }
  }
}

std::string markdown_cell(const std::string& text) {
  std::string escaped;
  for (char ch : text) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return escaped;
}

}  // namespace

std::vector<std::vector<std::string>> parse_csv(std::string_view text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false;
  bool any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      record.push_back(std::move(field));
      field.clear();
      records.push_back(std::move(record));
      record.clear();
      any = false;
    } else {
      field += c;
    }
  }
  if (any) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<CaseResult> read_index_file(const std::filesystem::path& file, const Matrix& matrix) {
  if (!std::filesystem::is_regular_file(file)) {
    throw index_error(file, "", "missing (run the cases, or --merge the shards, first)");
  }
  const std::vector<std::vector<std::string>> records = parse_csv(read_text(file));
  const std::vector<std::string> header = index_columns(matrix);
  if (records.empty() || records.front() != header) {
    throw index_error(file, "", fmt::format("its columns are not {}", fmt::join(header, ",")));
  }
  std::vector<CaseResult> results;
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != header.size()) {
      throw index_error(file, fmt::format("line {}", r + 1),
                        fmt::format("{} fields, not {}", records[r].size(), header.size()));
    }
    results.push_back(read_index_record(records[r], matrix));
  }
  return results;
}

std::string table_cell(const Matrix& matrix, const MatrixTable& table,
                       const std::vector<CaseResult>& results, std::size_t row_label,
                       std::size_t column_label, const MatrixTable::Cell& cell,
                       std::optional<int> digits) {
  const CaseResult* result = case_at(table, results, matrix.axes[table.rows_axis].labels[row_label],
                                     matrix.axes[table.columns_axis].labels[column_label]);
  if (result == nullptr) return std::string(kNoCase);
  if (!result->ok) return std::string(kFailed);
  const std::optional<double>& value = result->figures.at(cell.figure);
  return value ? number_text(*value, digits) : std::string(kNotReached);
}

std::string table_csv(const Matrix& matrix, const MatrixTable& table,
                      const std::vector<CaseResult>& results) {
  const MatrixAxis& rows = matrix.axes[table.rows_axis];
  const MatrixAxis& columns = matrix.axes[table.columns_axis];
  std::string text = csv_field(rows.name);
  for_each_column(matrix, table, [&](std::size_t c, const MatrixTable::Cell& cell) {
    text += ',' + csv_field(matrix.figures[cell.figure].name + ':' + columns.labels[c]);
  });
  text += '\n';
  for (std::size_t r = 0; r < rows.labels.size(); ++r) {
    text += csv_field(rows.labels[r]);
    for_each_column(matrix, table, [&](std::size_t c, const MatrixTable::Cell& cell) {
      text += ',' + csv_field(table_cell(matrix, table, results, r, c, cell, std::nullopt));
    });
    text += '\n';
  }
  return text;
}

std::string table_markdown(const Matrix& matrix, const MatrixTable& table,
                           const std::vector<CaseResult>& results) {
  const MatrixAxis& rows = matrix.axes[table.rows_axis];
  const MatrixAxis& columns = matrix.axes[table.columns_axis];
  std::string text = table.title.empty() ? "" : table.title + "\n\n";
  std::string header = "| " + markdown_cell(rows.name) + " |";
  std::string rule = "|---|";
  for_each_column(matrix, table, [&](std::size_t c, const MatrixTable::Cell& cell) {
    header += ' ' + markdown_cell(cell.heading + ' ' + columns.labels[c]) + " |";
    rule += "---|";
  });
  text += header + '\n' + rule + '\n';
  for (std::size_t r = 0; r < rows.labels.size(); ++r) {
    text += "| " + markdown_cell(rows.labels[r]) + " |";
    for_each_column(matrix, table, [&](std::size_t c, const MatrixTable::Cell& cell) {
      const std::string value = table_cell(matrix, table, results, r, c, cell, table.digits);
      text += ' ' + (value.empty() ? std::string("—") : markdown_cell(value)) + " |";
    });
    text += '\n';
  }
  return text;
}

std::vector<std::filesystem::path> write_tables(const Matrix& matrix,
                                                const std::filesystem::path& out_dir) {
  std::vector<std::filesystem::path> written;
  if (matrix.tables.empty()) return written;
  const std::vector<CaseResult> results = read_index_file(out_dir / "index.csv", matrix);
  for (const MatrixTable& table : matrix.tables) {
    for (const auto& [extension, text] :
         {std::pair{".csv", table_csv(matrix, table, results)},
          std::pair{".md", table_markdown(matrix, table, results)}}) {
      const std::filesystem::path file = out_dir / (table.name + extension);
      write_file_atomically(file, text);
      written.push_back(file);
    }
  }
  return written;
}

}  // namespace f111
