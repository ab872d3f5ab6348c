#pragma once

// Writing a whole output file so that a reader never sees half of it: the
// text goes to a temporary file beside the target, is flushed and closed
// with every step checked, and only then renamed over the target. A full
// disk, a read-only folder or a target that is a directory is an
// OutputError naming the file and the system's reason; the target is then
// left as it was (docs/robustness.md).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace f111 {

// An output file could not be written (exit status 1: a failure during a
// run, not bad input).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_file_atomically(const std::filesystem::path& file, std::string_view text);

}  // namespace f111
