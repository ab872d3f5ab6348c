#include "f111/io/flight_recorder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "f111/common/error.h"
#include "general_format.h"

namespace f111 {
namespace {

std::size_t column_index(std::string_view name) {
  const std::span<const Column> columns = all_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) {
      return i;
    }
  }
  throw std::logic_error("subset column not in all.csv: " + std::string(name));
}

int open_output(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (descriptor < 0) {
    throw InputError({.source = file.string(),
                      .field = "--out",
                      .value = file.parent_path().string(),
                      .allowed = "a writable folder",
                      .problem = "cannot create the output file"});
  }
  return descriptor;
}

std::string header_row(const std::vector<std::size_t>& columns) {
  std::string row;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    row += i == 0 ? "" : ",";
    row += all_columns()[columns[i]].name;
  }
  return row + '\n';
}

// Writes all of bytes; returns 0 or the errno of the failure.
int write_all(int descriptor, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(descriptor, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return n < 0 ? errno : ENOSPC;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

void append_value(std::string& out, double value) {
  // The same text as fmt's "{:.10g}" (printf's %.10g; checked over millions
  // of values in tests/io), "nan" for every NaN.
  std::array<char, io_detail::kGeneral10Room> text;
  out.append(text.data(), io_detail::write_general10(text.data(), value));
}

std::string format_value(double value) {
  std::string text;
  append_value(text, value);
  return text;
}

void FlightRecorder::Pending::grow(std::size_t room) {
  bytes_.resize(std::max(2 * bytes_.size(), size_ + room));
}

void FlightRecorder::Pending::append(std::string_view text) {
  char* const end = end_with_room(text.size());
  std::memcpy(end, text.data(), text.size());
  set_end(end + text.size());
}

FlightRecorder::FlightRecorder(const std::filesystem::path& out_dir, RecorderOptions options)
    : out_dir_(out_dir), options_(options), last_flush_(std::chrono::steady_clock::now()) {
  if (!options_.IsValid()) {
    throw std::invalid_argument("FlightRecorder: flush_every_rows must be positive");
  }
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error || !std::filesystem::is_directory(out_dir)) {
    throw InputError({.source = "run",
                      .field = "--out",
                      .value = out_dir.string(),
                      .allowed = "a folder that exists or can be created",
                      .problem = error ? error.message() : "not a folder"});
  }
  File all{out_dir / "all.csv", -1, {}, {}, 0};
  for (std::size_t i = 0; i < all_columns().size(); ++i) {
    all.columns.push_back(i);
  }
  files_.push_back(std::move(all));
  for (const SubsetFile& subset : subset_files()) {
    File file{out_dir / std::string(subset.file_name), -1, {}, {}, 0};
    for (std::string_view name : subset.columns) {
      file.columns.push_back(column_index(name));
    }
    files_.push_back(std::move(file));
  }
  try {
    for (File& file : files_) {
      file.descriptor = open_output(file.path);
      file.pending.append(header_row(file.columns));
    }
    flush();
  } catch (...) {
    close_all();
    throw;
  }
  const std::size_t columns = all_columns().size();
  values_.resize(columns);
  field_ends_.resize(columns);
}

FlightRecorder::FlightRecorder(FlightRecorder&& other) noexcept
    : out_dir_(std::move(other.out_dir_)),
      options_(other.options_),
      files_(std::move(other.files_)),
      values_(std::move(other.values_)),
      field_ends_(std::move(other.field_ends_)),
      last_flush_(other.last_flush_),
      rows_pending_(other.rows_pending_),
      rows_(other.rows_) {
  other.files_.clear();
}

FlightRecorder& FlightRecorder::operator=(FlightRecorder&& other) noexcept {
  if (this != &other) {
    close_all();
    out_dir_ = std::move(other.out_dir_);
    options_ = other.options_;
    files_ = std::move(other.files_);
    other.files_.clear();
    values_ = std::move(other.values_);
    field_ends_ = std::move(other.field_ends_);
    last_flush_ = other.last_flush_;
    rows_pending_ = other.rows_pending_;
    rows_ = other.rows_;
  }
  return *this;
}

FlightRecorder::~FlightRecorder() { close_all(); }

void FlightRecorder::close_all() noexcept {
  for (File& file : files_) {
    if (file.descriptor >= 0) {
      try {
        flush_file(file);
      } catch (const std::exception&) {
        // Already cut back to whole rows; a destructor cannot report it.
      }
      ::close(file.descriptor);
      file.descriptor = -1;
    }
  }
}

// A subset's row from the fields of the all.csv row: each copied as one
// 32-byte block (a field is at most 17 bytes; the room asked for here and
// for the all.csv row cover the block's tail), the end advanced by the
// field's size.
void FlightRecorder::append_subset_row(File& file, const char* row) {
  constexpr std::size_t kBlock = 32;
  static_assert(kBlock < io_detail::kGeneral10Room);
  char* const first = file.pending.end_with_room((file.columns.size() + 1) * kBlock);
  char* end = first;
  for (const std::size_t column : file.columns) {
    const std::uint32_t begin = column == 0 ? 0 : field_ends_[column - 1] + 1;
    std::memcpy(end, row + begin, kBlock);
    end += field_ends_[column] - begin;
    *end++ = ',';
  }
  end[-1] = '\n';
  file.pending.set_end(end);
}

// Each field formatted once, straight into all.csv's buffer; the subsets
// copy theirs from there.
void FlightRecorder::write(const Sample& sample) {
  column_values(sample, values_);
  Pending& all = files_.front().pending;
  char* const row = all.end_with_room((values_.size() + 1) * io_detail::kGeneral10Room);
  all.set_end(io_detail::write_csv_row(row, values_, field_ends_));
  for (std::size_t f = 1; f < files_.size(); ++f) {
    append_subset_row(files_[f], row);
  }
  ++rows_;
  ++rows_pending_;
  if (rows_pending_ >= options_.flush_every_rows ||
      std::chrono::steady_clock::now() - last_flush_ >= options_.flush_interval) {
    flush();
  }
}

void FlightRecorder::flush() {
  for (File& file : files_) {
    flush_file(file);
  }
  rows_pending_ = 0;
  last_flush_ = std::chrono::steady_clock::now();
}

void FlightRecorder::flush_file(File& file) {
  if (file.pending.empty() || file.descriptor < 0) {
    return;
  }
  const int error = write_all(file.descriptor, file.pending.text());
  if (error != 0) {
    // No partial row: cut the file back to the rows written whole before.
    (void)::ftruncate(file.descriptor, file.written_bytes);
    (void)::lseek(file.descriptor, file.written_bytes, SEEK_SET);
    file.pending.clear();
    throw OutputError(fmt::format("cannot write {}: {}", file.path.string(), std::strerror(error)));
  }
  file.written_bytes += static_cast<long long>(file.pending.text().size());
  file.pending.clear();
}

}  // namespace f111
