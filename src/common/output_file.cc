#include "f111/common/output_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace f111 {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
  throw OutputError(fmt::format("cannot write {}: {}", file.string(), why));
}

// Writes every byte with checked stdio calls: an ofstream reports a failed
// flush on close only through a state nobody reads. (No fsync: the point
// is a full or read-only disk reported, not durability across a crash.)
// Messages name `file`, the target, not the temporary.
void write_all(const std::filesystem::path& temporary, const std::filesystem::path& file,
               std::string_view text) {
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (out == nullptr) fail(file, std::strerror(errno));
  const std::size_t written = std::fwrite(text.data(), 1, text.size(), out);
  const int write_errno = errno;
  const bool flushed = std::fflush(out) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(out) == 0;
  if (written != text.size()) fail(file, std::strerror(write_errno));
  if (!flushed || !closed) fail(file, std::strerror(flush_errno != 0 ? flush_errno : errno));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file, std::string_view text) {
  std::filesystem::path temporary = file;
  temporary += fmt::format(".tmp{}", static_cast<long>(getpid()));
  try {
    errno = 0;
    write_all(temporary, file, text);
  } catch (const OutputError&) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail(file, error.message());
  }
}

}  // namespace f111
