#pragma once

// Streams a flight's samples into an output folder: all.csv and the
// report's subset files (§6.2). Each sample is formatted once; the subset
// rows reuse the formatted fields of their columns. Rows are buffered and
// written every flush_every_rows rows or flush_interval, whichever comes
// first, and on flush() and destruction, so that a run that fails part-way
// (an exception unwinding the observer, a failure the loop reports) leaves
// every file with all rows up to the failure and no partial row.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "f111/common/output_file.h"  // OutputError: a file could not be written
#include "f111/io/sample.h"

namespace f111 {

struct RecorderOptions {
  std::size_t flush_every_rows = 256;
  std::chrono::milliseconds flush_interval{500};

  bool IsValid() const { return flush_every_rows > 0 && flush_interval.count() >= 0; }
};

class FlightRecorder {
 public:
  // Creates the folder if needed; throws InputError naming it when it
  // cannot be created or a file cannot be opened.
  explicit FlightRecorder(const std::filesystem::path& out_dir, RecorderOptions options = {});
  FlightRecorder(const FlightRecorder&) = delete;
  FlightRecorder& operator=(const FlightRecorder&) = delete;
  FlightRecorder(FlightRecorder&& other) noexcept;
  FlightRecorder& operator=(FlightRecorder&& other) noexcept;
  // Flushes what is buffered; an error there cannot be thrown, so call
  // flush() first where it must be reported.
  ~FlightRecorder();

  // Throws OutputError if a due flush fails.
  void write(const Sample& sample);
  // Writes every buffered row; throws OutputError naming the file if the
  // write fails (the file is cut back to its last whole row).
  void flush();
  int rows_written() const { return rows_; }
  const std::filesystem::path& out_dir() const { return out_dir_; }

 private:
  // Bytes not yet written, grown by whole rows written in place (no
  // per-character appends, no zero fill beyond growth).
  class Pending {
   public:
    // At least room bytes writable at the returned end of the buffer.
    char* end_with_room(std::size_t room) {
      if (bytes_.size() - size_ < room) {
        grow(room);
      }
      return bytes_.data() + size_;
    }
    void set_end(const char* end) { size_ = static_cast<std::size_t>(end - bytes_.data()); }
    void append(std::string_view text);
    std::string_view text() const { return {bytes_.data(), size_}; }
    bool empty() const { return size_ == 0; }
    void clear() { size_ = 0; }

   private:
    void grow(std::size_t room);
    std::vector<char> bytes_;
    std::size_t size_ = 0;
  };
  struct File {
    std::filesystem::path path;
    int descriptor = -1;
    std::vector<std::size_t> columns;  // indices into all_columns()
    Pending pending;                   // whole rows not yet written
    long long written_bytes = 0;       // bytes in the file, all whole rows
  };
  void append_subset_row(File& file, const char* row);
  void flush_file(File& file);
  void close_all() noexcept;

  std::filesystem::path out_dir_;
  RecorderOptions options_;
  std::vector<File> files_;                // all.csv, then the subsets
  std::vector<double> values_;             // this sample's column values
  std::vector<std::uint32_t> field_ends_;  // each field's end in its all.csv row
  std::chrono::steady_clock::time_point last_flush_;
  std::size_t rows_pending_ = 0;
  int rows_ = 0;
};

// "nan" for NaN, otherwise the shortest text that reads back to ~1e-10.
std::string format_value(double value);

// The same, appended to out (no allocation beyond out's growth).
void append_value(std::string& out, double value);

}  // namespace f111
