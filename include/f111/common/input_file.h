#pragma once

// Reading an input file (scenario, matrix, database table set, track) the
// same way everywhere: one regular file of bounded size, its text checked
// before a parser sees it, so that a hostile or damaged file gets a clear
// InputError (exit 2) naming the file instead of a crash, a hang or a
// library's message (docs/robustness.md).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace f111 {

// Caps on what an input file may be; they bound memory and time on any
// input. The shipped database files are about 3 MB and a scenario a few kB.
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 16u << 20;
inline constexpr std::uintmax_t kMaxDataFileBytes = 512u << 20;
// JSON nesting: a scenario is about 5 deep, a 6-D table 8; 64 leaves room
// and keeps a parser's recursion and memory bounded.
inline constexpr int kMaxJsonDepth = 64;

// 1-based line and column of the byte at `offset` of `text`.
std::pair<int, int> line_and_column(std::string_view text, std::size_t offset);

// Requires `file` to be a regular file (following symlinks) of at most
// `max_bytes`. Throws InputError naming the file and saying what it is
// instead (missing, a directory, a FIFO or device, a symlink loop, too
// large); `allowed` describes the file wanted, e.g. "a JSON scenario file".
void require_input_file(const std::filesystem::path& file, const std::string& allowed,
                        std::uintmax_t max_bytes);

// The whole text of such a file (require_input_file, then read; unreadable
// is an InputError too).
std::string read_input_file(const std::filesystem::path& file, const std::string& allowed,
                            std::uintmax_t max_bytes);

// Where a text fails the checks below: 1-based line and column of the
// offending byte, and the RFC 6901 pointer of the value it is in (JSON only).
struct TextProblem {
  std::string message;
  std::string allowed;
  std::string pointer;
  int line = 0;
  int column = 0;
};

// A NUL byte anywhere in a text file (which would silently end a C-string
// reader or cut a message).
std::optional<TextProblem> find_nul_byte(std::string_view text);

// Checks a JSON text before parsing: no NUL byte, nesting at most
// `max_depth` arrays and objects, and every number finite as a double
// (1e999 would overflow). Syntax is left to the parser: this scan only
// follows strings and brackets.
std::optional<TextProblem> check_json_text(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace f111
