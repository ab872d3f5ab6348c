#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/track/track.h"
#include "track_rows.h"

namespace f111 {
namespace {

using track_detail::Quantity;
using track_detail::RowTable;

// Two samples closer than this are the same instant (a manoeuvre boundary
// written twice); far below the 1 ms step of the fastest simulation rate.
constexpr double kSameTimeTolerance_s = 1e-6;

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

std::optional<std::size_t> index_of(const std::vector<std::string>& header, std::string_view name) {
  for (std::size_t index = 0; index < header.size(); ++index) {
    if (header[index] == name) {
      return index;
    }
  }
  return std::nullopt;
}

// Where one track column comes from in all.csv: the reference column (if
// asked for and present) with the response as fallback where it is nan.
struct ColumnSource {
  std::optional<std::size_t> reference;
  std::size_t response = 0;
};

ColumnSource locate(const std::vector<std::string>& header, const std::string& file,
                    Quantity quantity, TrackSource source) {
  // The all.csv columns of the quantity: the aircraft response and, where
  // the manoeuvre generates one, its reference.
  const track_detail::QuantityInfo& info = track_detail::quantity_info(quantity);
  const std::optional<std::size_t> response = index_of(header, info.name);
  if (!response) {
    throw InputError(InputErrorDetail{
        fmt::format("{}:1", file), "header", std::string(info.name),
        "an all.csv written by f111sim run (io/sample.h all_columns())", "column missing"});
  }
  ColumnSource located{std::nullopt, *response};
  if (source == TrackSource::kReferences && !info.run_reference_name.empty()) {
    located.reference = index_of(header, info.run_reference_name);
  }
  return located;
}

std::string field_name(const std::vector<std::string>& header, const ColumnSource& column) {
  if (!column.reference) {
    return header[column.response];
  }
  return fmt::format("{} (else {})", header[*column.reference], header[column.response]);
}

double parse_cell(const std::string& text, const std::string& where, const std::string& field) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw InputError(InputErrorDetail{where, field, text, "a number or nan", "not a number"});
  }
  return value;
}

double cell_value(const std::vector<std::string>& cells, const ColumnSource& column,
                  const std::string& where, const std::string& field) {
  if (column.reference) {
    const double reference = parse_cell(cells[*column.reference], where, field);
    if (!std::isnan(reference)) {
      return reference;
    }
  }
  return parse_cell(cells[column.response], where, field);
}

// Appends a row, or replaces the previous one when it has the same time.
void add_run_row(RowTable& table, const std::array<double, 4>& row, int line) {
  if (!table.rows.empty() && std::abs(row[0] - table.rows.back()[0]) <= kSameTimeTolerance_s) {
    table.rows.back() = row;
    table.lines.back() = line;
    return;
  }
  table.rows.push_back(row);
  table.lines.push_back(line);
}

}  // namespace

Track track_from_run(const std::filesystem::path& all_csv, TrackKind kind, TrackSource source) {
  RowTable table;
  table.file = all_csv.string();
  std::ifstream stream(all_csv);
  std::string line;
  if (!stream || !std::getline(stream, line)) {
    throw InputError(InputErrorDetail{table.file, "file", table.file,
                                      "the all.csv of an f111sim run", "cannot open or empty"});
  }
  const std::vector<std::string> header = split_commas(line);
  const auto quantities = track_detail::kind_quantities(kind);
  std::array<ColumnSource, 4> columns;
  for (std::size_t column = 0; column < 4; ++column) {
    columns[column] = locate(header, table.file, quantities[column], source);
    table.fields[column] = field_name(header, columns[column]);
  }
  for (int line_number = 2; std::getline(stream, line); ++line_number) {
    if (line.empty()) {
      continue;
    }
    const std::vector<std::string> cells = split_commas(line);
    const std::string where = fmt::format("{}:{}", table.file, line_number);
    if (cells.size() != header.size()) {
      throw InputError(InputErrorDetail{where, "columns", std::to_string(cells.size()),
                                        fmt::format("{}, as the header", header.size()),
                                        "wrong number of columns"});
    }
    std::array<double, 4> row{};
    for (std::size_t column = 0; column < 4; ++column) {
      row[column] = cell_value(cells, columns[column], where, table.fields[column]);
    }
    add_run_row(table, row, line_number);
  }
  const double start_s = table.rows.empty() ? 0.0 : table.rows.front()[0];
  for (auto& row : table.rows) {
    row[0] -= start_s;
  }
  return track_detail::checked_track(table, kind, track_detail::track_rules(kind));
}

}  // namespace f111
