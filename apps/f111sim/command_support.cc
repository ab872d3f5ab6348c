#include "command_support.h"

#include <fmt/format.h>
#include <stdio_ext.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "f111/common/data_path.h"
#include "f111/common/output_file.h"
#include "f111sim_doc_paths.h"

namespace f111::app {
namespace {

// The one global of the app: a signal handler can only reach a
// lock-free flag (async-signal-safe), never an object.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (g_stop_signal != 0) {
    // The second signal: give up waiting for the flight to end.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_stop_signal = signal;
}

std::filesystem::path existing_or_empty(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::exists(path, error) ? path.lexically_normal() : std::filesystem::path{};
}

}  // namespace

std::string doc_reference(const std::string& name) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::canonical("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        existing_or_empty(executable.parent_path() / doc_paths::kRelativeToBinDir / name);
    // The build tree is laid out as an install (share/doc/f111sim links to
    // the checkout's docs/, cmake/docs.cmake), so one look-up serves both
    // and no tree path is compiled in.
    if (!installed.empty()) {
      return installed.string();
    }
  }
  return "share/doc/f111sim/" + name + " of the f111sim installation; man f111sim";
}

void watch_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    sigaction(signal, &action, nullptr);
  }
  std::signal(SIGPIPE, SIG_IGN);
}

void Console::print(std::string_view text) {
  if (!lost_.empty()) return;
  errno = 0;
  const bool written =
      std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0;
  if (written) return;
  const int error = errno;
  lost_ = error != 0 ? std::strerror(error) : "write error";
  if (error == EPIPE) {
    // Not a failure of the run: drop what stdio still holds so that the
    // final flush does not fail again.
    __fpurge(stdout);
    std::clearerr(stdout);
    std::fprintf(stderr, "f111sim %s: the standard output was closed (%s); going on without it\n",
                 command_.c_str(), lost_.c_str());
  }
}

FolderLease take_output_folder(const std::filesystem::path& dir, const std::string& command,
                               const std::string& manifest, const std::vector<std::string>& outputs,
                               LockMode mode, bool clear_other_manifests) {
  FolderLease lease =
      take_folder(dir, "f111sim " + command, manifest, outputs, mode, clear_other_manifests);
  if (lease.removed > 0) {
    fmt::print(stderr,
               "f111sim {}: removed {} file(s) and folder(s) an earlier f111sim run wrote in {}\n",
               command, lease.removed, dir.string());
  }
  return lease;
}

void commit_error_summary(const std::filesystem::path& summary, const std::string& command,
                          const std::string& reason) {
  const nlohmann::json document = {{"status", "failed"},
                                   {"command", command},
                                   {"failure", {{"kind", "error"}, {"reason", reason}}}};
  try {
    write_file_atomically(summary, document.dump(2) + '\n');
  } catch (const std::exception&) {
    // The summary stays "running": a reader still refuses the folder.
  }
}

std::string join_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) line += ' ';
    const std::string_view arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_of(" \t\n'\"\\$`") == std::string_view::npos;
    line += plain ? std::string(arg) : "'" + std::string(arg) + "'";
  }
  return line;
}

int stop_signal() { return g_stop_signal; }

AircraftDatabase load_database_for(const std::string& command, const std::string& data_dir,
                                   const std::string& variant) {
  if (!data_dir.empty()) {
    return AircraftDatabase::load(std::filesystem::path(data_dir) / "database", variant);
  }
  AircraftDatabase database = load_default_database(variant);
  note_database_source(command, database);
  return database;
}

void note_database_source(const std::string& command, const AircraftDatabase& database) {
  if (!database.is_builtin()) return;
  std::string tried;
  for (const std::filesystem::path& candidate : data_dir_candidates()) {
    tried += (tried.empty() ? "" : ", ") + candidate.string();
  }
  fmt::print(stderr,
             "f111sim {}: no data folder found (tried {}); using the built-in database \"{}\" "
             "(set F111_DATA_DIR or --data-dir to use files)\n",
             command, tried.empty() ? "(none)" : tried, database.variant());
}

CLI::Option* add_data_dir_option(CLI::App& app, std::string& data_dir, const std::string& help) {
  return app.add_option("--data-dir", data_dir, help);
}

InputError option_error(std::string option, std::string value, std::string allowed,
                        std::string problem) {
  return InputError(InputErrorDetail{"command line", std::move(option), std::move(value),
                                     std::move(allowed), std::move(problem)});
}

CLI::Validator finite_range(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !(value >= min && value <= max)) {
          return fmt::format("value {} is not a finite number in [{:g} - {:g}]", text, min, max);
        }
        return {};
      },
      fmt::format("FINITE in [{:g} - {:g}]", min, max));
}

void check_output_dir(const std::string& option, const std::filesystem::path& dir) {
  std::error_code error;
  // A symlink to nothing: create_directories would say only "File exists".
  if (std::filesystem::is_symlink(std::filesystem::symlink_status(dir, error)) &&
      !std::filesystem::exists(dir, error)) {
    throw option_error(option, dir.string(), "a folder (created if missing)",
                       fmt::format("a dangling symbolic link (to {}, which does not exist)",
                                   std::filesystem::read_symlink(dir, error).string()));
  }
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw option_error(option, dir.string(), "a folder (created if missing)",
                       "exists and is not a folder");
  }
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw option_error(option, dir.string(), "a folder that exists or can be created",
                       error.message());
  }
}

int checked_stdout(int exit_status) {
  errno = 0;
  std::cout.flush();
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout;
  if (!failed) return exit_status;
  const int error = errno;
  std::fprintf(stderr, "f111sim: cannot write the standard output: %s\n",
               error != 0 ? std::strerror(error) : "write error");
  return exit_status == kExitOk ? kExitFailure : exit_status;
}

}  // namespace f111::app
