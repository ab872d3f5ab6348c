#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string_view>
#include <system_error>

#include "f111/batch/report.h"

extern char** environ;

namespace f111 {
namespace {

// How run_plots says what to install when Python lacks matplotlib.
constexpr std::string_view kMatplotlibHint =
    "install matplotlib for it (Debian: apt install python3-matplotlib) or set F111_PYTHON to a "
    "Python 3 that has it, or pass --no-plots";
constexpr std::string_view kDebianPython = "/usr/bin/python3";

bool is_executable(const std::filesystem::path& file) {
  return std::filesystem::is_regular_file(file) && access(file.c_str(), X_OK) == 0;
}

std::filesystem::path executable_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

std::optional<std::filesystem::path> on_path(std::string_view name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view folders = path;
  while (!folders.empty()) {
    const std::size_t colon = folders.find(':');
    const std::filesystem::path candidate = std::filesystem::path(folders.substr(0, colon)) / name;
    if (is_executable(candidate)) return candidate;
    if (colon == std::string_view::npos) break;
    folders.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

// Runs argv, waits, and returns its exit status (-1 when it could not
// start or was killed); with `quiet` its output goes to /dev/null.
int run_process(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::optional<std::filesystem::path> find_script(const std::string& script) {
  for (const std::filesystem::path& candidate : plot_script_candidates(script)) {
    if (std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return std::nullopt;
}

std::string candidates_text(const std::string& script) {
  std::string text;
  for (const std::filesystem::path& candidate : plot_script_candidates(script)) {
    text += (text.empty() ? "" : ", ") + candidate.string();
  }
  return text;
}

}  // namespace

std::vector<std::filesystem::path> plot_script_candidates(const std::string& script) {
  std::vector<std::filesystem::path> candidates;
  if (const std::filesystem::path dir = executable_dir(); !dir.empty()) {
    candidates.push_back(dir / script);
  }
  return candidates;
}

std::optional<std::filesystem::path> find_python() {
  if (const char* chosen = std::getenv("F111_PYTHON"); chosen != nullptr && *chosen) {
    return std::filesystem::path(chosen);
  }
  if (is_executable(kDebianPython)) return std::filesystem::path(kDebianPython);
  return on_path("python3");
}

std::vector<std::string> run_plots(const Matrix& matrix, const std::filesystem::path& out_dir) {
  return run_plot_scripts(matrix.plots, out_dir);
}

std::vector<std::string> run_plot_scripts(const std::vector<MatrixPlot>& plots,
                                          const std::filesystem::path& out_dir) {
  if (plots.empty()) return {};
  const std::optional<std::filesystem::path> python = find_python();
  if (!python || !is_executable(*python)) {
    return {fmt::format("Python 3 not found ({}): {}",
                        python ? "F111_PYTHON=" + python->string() + " is not an executable"
                               : "no F111_PYTHON, no /usr/bin/python3, no python3 on PATH",
                        kMatplotlibHint)};
  }
  if (run_process({python->string(), "-c", "import matplotlib"}, true) != 0) {
    return {fmt::format("matplotlib missing: {} cannot import matplotlib; {}", python->string(),
                        kMatplotlibHint)};
  }
  std::vector<std::string> problems;
  for (const MatrixPlot& plot : plots) {
    const std::optional<std::filesystem::path> script = find_script(plot.script);
    if (!script) {
      problems.push_back(fmt::format("plot script {} not found (looked at {})", plot.script,
                                     candidates_text(plot.script)));
      continue;
    }
    std::vector<std::string> args = {python->string(), script->string(), out_dir.string()};
    args.insert(args.end(), plot.args.begin(), plot.args.end());
    if (const int status = run_process(args, false); status != 0) {
      problems.push_back(
          fmt::format("{} {} exited with status {}", python->string(), script->string(), status));
    }
  }
  return problems;
}

}  // namespace f111
