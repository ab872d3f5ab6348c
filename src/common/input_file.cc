#include "f111/common/input_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "f111/common/error.h"

namespace f111 {
std::pair<int, int> line_and_column(std::string_view text, std::size_t offset) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

namespace {

InputError file_error(const std::filesystem::path& file, const std::string& allowed,
                      std::string problem) {
  return InputError(
      InputErrorDetail{file.string(), "(file)", file.string(), allowed, std::move(problem)});
}

// What `file` is when it is not a regular file, for the message.
std::string not_regular_reason(const std::filesystem::path& file) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (error == std::errc::too_many_symbolic_link_levels) {
    return "a symbolic link loop (too many levels of symbolic links)";
  }
  switch (status.type()) {
    case std::filesystem::file_type::not_found:
      return std::filesystem::is_symlink(std::filesystem::symlink_status(file, error))
                 ? "a symbolic link to nothing"
                 : "no such file";
    case std::filesystem::file_type::directory:
      return "a directory, not a file";
    case std::filesystem::file_type::fifo:
      return "a FIFO (named pipe), not a regular file";
    case std::filesystem::file_type::block:
    case std::filesystem::file_type::character:
      return "a device, not a regular file";
    case std::filesystem::file_type::socket:
      return "a socket, not a regular file";
    default:
      return error ? "cannot be examined: " + error.message() : "not a regular file";
  }
}

TextProblem problem_at(std::string_view text, std::size_t offset, std::string message,
                       std::string allowed, std::string pointer = {}) {
  const auto [line, column] = line_and_column(text, offset);
  return {std::move(message), std::move(allowed), std::move(pointer), line, column};
}

std::string pointer_token(std::string_view key) {
  std::string token;
  for (char c : key) {
    if (c == '~') {
      token += "~0";
    } else if (c == '/') {
      token += "~1";
    } else {
      token += c;
    }
  }
  return token;
}

// Follows the containers of a JSON text (not its syntax) to name where a
// byte is as a JSON pointer.
class JsonScan {
 public:
  JsonScan(std::string_view text, int max_depth) : text_(text), max_depth_(max_depth) {}

  std::optional<TextProblem> run() {
    while (at_ < text_.size()) {
      std::optional<TextProblem> problem = step();
      if (problem) return problem;
    }
    return std::nullopt;
  }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;
    bool expect_key = true;
    std::string key;
  };

  // One token or byte from at_; strings and numbers advance past their end.
  std::optional<TextProblem> step() {
    const char c = text_[at_];
    if (c == '"') {
      scan_string();
      return std::nullopt;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return scan_number();
    if (c == '\0') return nul_problem();
    if (c == '{' || c == '[') {
      if (std::optional<TextProblem> problem = open(c == '[')) return problem;
    } else if ((c == '}' || c == ']') && !frames_.empty()) {
      frames_.pop_back();
    } else if (c == ',') {
      next_member();
    }
    ++at_;
    return std::nullopt;
  }

  std::string pointer() const {
    std::string text;
    for (const Frame& frame : frames_) {
      text += '/';
      text += frame.is_array ? std::to_string(frame.index) : pointer_token(frame.key);
    }
    return text;
  }

  std::optional<TextProblem> open(bool is_array) {
    if (static_cast<int>(frames_.size()) >= max_depth_) {
      return problem_at(text_, at_,
                        fmt::format("JSON nested more than {} arrays/objects deep", max_depth_),
                        fmt::format("at most {} levels of nesting", max_depth_), pointer());
    }
    frames_.push_back(Frame{is_array, 0, true, {}});
    return std::nullopt;
  }

  void next_member() {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (frame.is_array) {
      ++frame.index;
    } else {
      frame.expect_key = true;
    }
  }

  // A string from its opening quote; an object's key when one is expected.
  void scan_string() {
    std::string content;
    ++at_;
    while (at_ < text_.size() && text_[at_] != '"' && text_[at_] != '\0') {
      if (text_[at_] == '\\' && at_ + 1 < text_.size()) {
        ++at_;
      }
      content += text_[at_];
      ++at_;
    }
    if (at_ < text_.size() && text_[at_] == '"') ++at_;
    if (!frames_.empty() && !frames_.back().is_array && frames_.back().expect_key) {
      frames_.back().key = std::move(content);
      frames_.back().expect_key = false;
    }
  }

  std::optional<TextProblem> scan_number() {
    const std::size_t start = at_;
    while (at_ < text_.size() && text_[at_] != '\0' &&
           std::strchr("0123456789+-.eE", text_[at_]) != nullptr) {
      ++at_;
    }
    const std::string token(text_.substr(start, at_ - start));
    const double value = std::strtod(token.c_str(), nullptr);
    if (std::isinf(value)) {
      return problem_at(
          text_, start,
          fmt::format("number {} does not fit a double (magnitude above 1.8e308)", token),
          "a finite number", pointer());
    }
    return std::nullopt;
  }

  TextProblem nul_problem() const {
    return problem_at(text_, at_, "NUL byte (\\0) in the text", "text without NUL bytes",
                      pointer());
  }

  std::string_view text_;
  int max_depth_;
  std::size_t at_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

void require_input_file(const std::filesystem::path& file, const std::string& allowed,
                        std::uintmax_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw file_error(file, allowed, not_regular_reason(file));
  }
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > max_bytes) {
    throw file_error(file, fmt::format("{} of at most {} bytes", allowed, max_bytes),
                     fmt::format("the file is too large ({} bytes)", size));
  }
}

std::string read_input_file(const std::filesystem::path& file, const std::string& allowed,
                            std::uintmax_t max_bytes) {
  require_input_file(file, allowed, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw file_error(file, allowed, fmt::format("cannot be opened: {}", std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad() || text.str().size() > max_bytes) {
    throw file_error(file, allowed, "cannot be read");
  }
  return std::move(text).str();
}

std::optional<TextProblem> find_nul_byte(std::string_view text) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return std::nullopt;
  return problem_at(text, at, "NUL byte (\\0) in the text", "text without NUL bytes");
}

std::optional<TextProblem> check_json_text(std::string_view text, int max_depth) {
  return JsonScan(text, max_depth).run();
}

}  // namespace f111
