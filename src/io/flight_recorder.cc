#include "f111/io/flight_recorder.h"

#include <fmt/format.h>

#include <cmath>
#include <system_error>

#include "f111/common/error.h"

namespace f111 {
namespace {

const Column* find_column(std::string_view name) {
  for (const Column& column : all_columns()) {
    if (column.name == name) {
      return &column;
    }
  }
  return nullptr;
}

std::ofstream open_output(const std::filesystem::path& file) {
  std::ofstream stream(file);
  if (!stream) {
    throw InputError({.source = file.string(),
                      .field = "--out",
                      .value = file.parent_path().string(),
                      .allowed = "a writable folder",
                      .problem = "cannot create the output file"});
  }
  return stream;
}

void write_header(std::ofstream& stream, const std::vector<const Column*>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    stream << (i == 0 ? "" : ",") << columns[i]->name;
  }
  stream << '\n';
  stream.flush();
}

}  // namespace

std::string format_value(double value) {
  if (std::isnan(value)) {
    return "nan";
  }
  return fmt::format("{:.10g}", value);
}

FlightRecorder::FlightRecorder(const std::filesystem::path& out_dir) : out_dir_(out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw InputError({.source = "run",
                      .field = "--out",
                      .value = out_dir.string(),
                      .allowed = "a folder that exists or can be created",
                      .problem = error ? error.message() : "not a folder"});
  }
  File all{open_output(out_dir / "all.csv"), {}};
  for (const Column& column : all_columns()) {
    all.columns.push_back(&column);
  }
  files_.push_back(std::move(all));
  for (const SubsetFile& subset : subset_files()) {
    File file{open_output(out_dir / std::string(subset.file_name)), {}};
    for (std::string_view name : subset.columns) {
      file.columns.push_back(find_column(name));
    }
    files_.push_back(std::move(file));
  }
  for (File& file : files_) {
    write_header(file.stream, file.columns);
  }
}

void FlightRecorder::write(const Sample& sample) {
  for (File& file : files_) {
    std::string row;
    for (std::size_t i = 0; i < file.columns.size(); ++i) {
      if (i > 0) {
        row += ',';
      }
      row += format_value(file.columns[i]->value(sample));
    }
    row += '\n';
    file.stream << row;
    file.stream.flush();
  }
  ++rows_;
}

}  // namespace f111
