#include "f111/io/run_table.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "f111/common/error.h"

namespace f111 {
namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  while (true) {
    const std::size_t comma = line.find(',');
    fields.push_back(line.substr(0, comma));
    if (comma == std::string_view::npos) {
      return fields;
    }
    line.remove_prefix(comma + 1);
  }
}

double parse_cell(std::string_view text, const std::string& where, const std::string& column) {
  if (text == "nan") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || std::isinf(value)) {
    throw InputError(
        {where, column, std::string(text), "a finite number or nan", "not a finite number"});
  }
  return value;
}

}  // namespace

RunTable RunTable::read(const std::filesystem::path& all_csv) {
  RunTable table;
  table.file_ = all_csv;
  std::ifstream stream(all_csv);
  std::string line;
  if (!stream || !std::getline(stream, line)) {
    throw InputError({all_csv.string(), "file", all_csv.string(), "the all.csv of an f111sim run",
                      "cannot open or empty"});
  }
  // A CR LF file (edited on Windows) reads as the LF one.
  const auto strip_cr = [](std::string& text) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
  };
  strip_cr(line);
  for (const std::string_view name : split_commas(line)) {
    table.names_.emplace_back(name);
  }
  table.columns_.resize(table.names_.size());
  for (int line_number = 2; std::getline(stream, line); ++line_number) {
    strip_cr(line);
    if (line.empty()) {
      continue;
    }
    const std::vector<std::string_view> cells = split_commas(line);
    const std::string where = fmt::format("{}:{}", all_csv.string(), line_number);
    if (cells.size() != table.names_.size()) {
      throw InputError({where, "columns", std::to_string(cells.size()),
                        fmt::format("{}, as the header", table.names_.size()),
                        "wrong number of columns"});
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      table.columns_[i].push_back(parse_cell(cells[i], where, table.names_[i]));
    }
    ++table.rows_;
  }
  return table;
}

bool RunTable::has_column(std::string_view name) const {
  for (const std::string& candidate : names_) {
    if (candidate == name) {
      return true;
    }
  }
  return false;
}

const std::vector<double>& RunTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) {
      return columns_[i];
    }
  }
  throw InputError({fmt::format("{}:1", file_.string()), "header", std::string(name),
                    "an all.csv written by f111sim run (io/sample.h all_columns())",
                    "column missing"});
}

}  // namespace f111
