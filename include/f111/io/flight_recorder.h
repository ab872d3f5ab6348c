#pragma once

// Streams a flight's samples into an output folder: all.csv and the
// report's subset files (§6.2). Every row is flushed as it is written, so
// that a run that fails part-way leaves valid files up to the failure.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "f111/io/sample.h"

namespace f111 {

class FlightRecorder {
 public:
  // Creates the folder if needed; throws InputError naming it when it
  // cannot be created or a file cannot be opened.
  explicit FlightRecorder(const std::filesystem::path& out_dir);

  void write(const Sample& sample);
  int rows_written() const { return rows_; }
  const std::filesystem::path& out_dir() const { return out_dir_; }

 private:
  struct File {
    std::ofstream stream;
    std::vector<const Column*> columns;
  };
  std::filesystem::path out_dir_;
  std::vector<File> files_;
  int rows_ = 0;
};

// "nan" for NaN, otherwise the shortest text that reads back to ~1e-10.
std::string format_value(double value);

}  // namespace f111
