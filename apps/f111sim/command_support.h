#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "commands.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/io/run_folder.h"

// What every f111sim subcommand does the same way: owning its options,
// turning its handler's result into the exit status, and the options and
// errors several commands share.
namespace f111::app {

// A subcommand while its options are being declared: the CLI11 app to add
// them to and the options they fill (both owned by `parent`).
template <typename Options>
struct Command {
  CLI::App* app;
  Options* options;
};

// SIGINT, SIGTERM and SIGHUP, for the commands that fly (run, batch): the
// first sets a flag that their FlightObserver::stop_requested returns, so
// the flight ends as interrupted with its outputs flushed and summary.json
// written; a second one ends the process at once. SIGPIPE is ignored: a
// closed standard output is a failed write (EPIPE) that Console handles,
// not the end of the flight (docs/robustness.md).
void watch_stop_signals();
// The signal received since watch_stop_signals (0 if none).
int stop_signal();

// Registers subcommand `name` on `parent` with default-constructed Options.
// When the subcommand runs, `handler(options)` returns its exit status,
// stored in `*exit_status`; a CLI::ParseError or InputError it throws is
// bad usage, as for any option (main.cc).
template <typename Options, typename Handler>
Command<Options> add_command(CLI::App& parent, int* exit_status, std::string name,
                             std::string description, Handler handler) {
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(std::move(name), std::move(description));
  app->callback([options, exit_status, handler] {
    *exit_status = handler(*options);
    // A run that SIGINT or SIGTERM stopped exits as the shell expects.
    if (const int signal = stop_signal(); signal != 0) *exit_status = 128 + signal;
  });
  return {app, options.get()};
}

inline constexpr const char* kShippedDataDirHelp =
    "Folder holding database/ (default: the shipped data, else the built-in database)";

// With no --data-dir: `variant` from the shipped data folder if one is found,
// else the built-in database, with a note on stderr saying so (and where the
// data was looked for); with one: its files.
AircraftDatabase load_database_for(const std::string& command, const std::string& data_dir,
                                   const std::string& variant);

// The note above, for a database loaded elsewhere (a scenario's plan).
void note_database_source(const std::string& command, const AircraftDatabase& database);

// --data-dir: where database/ is; the string stays empty unless given.
CLI::Option* add_data_dir_option(CLI::App& app, std::string& data_dir,
                                 const std::string& help = kShippedDataDirHelp);

// A bad value of a command-line option, for the message naming option,
// value and what is allowed (source "command line").
InputError option_error(std::string option, std::string value, std::string allowed,
                        std::string problem = "bad option value");

// A CLI11 check that a number is finite and within [min, max] (CLI::Range
// lets NaN through, since every comparison with it is false).
CLI::Validator finite_range(double min, double max);

// Where the documentation file `name` ("scenarios.md", "scenario.schema.json")
// is for whoever runs this executable, for help texts and messages: the
// installed share/doc/f111sim beside it (found relative to the executable,
// so a moved prefix keeps it), the checkout's docs/ for a binary in the
// build tree, else the installed layout in words and `man f111sim`.
std::string doc_reference(const std::string& name);

// Creates an --out folder: an existing non-directory or a folder that
// cannot be created (read-only file system) is bad usage (exit 2), found
// before anything runs, not a filesystem exception later.
void check_output_dir(const std::string& option, const std::filesystem::path& dir);

// The standard output of a command that flies: each text written and
// flushed at once. When the reader has gone (EPIPE: `f111sim run ... |
// head -1`) the command goes on without its console, says so once on
// stderr, and writes nothing more there; the exit status is the flight's.
// Any other write error (a full disk) is also the end of the console, but
// is left for checked_stdout to report as a failure.
class Console {
 public:
  explicit Console(std::string command) : command_(std::move(command)) {}
  void print(std::string_view text);
  // Why the console was lost ("" while it is not).
  const std::string& lost() const { return lost_; }

 private:
  std::string command_;
  std::string lost_;
};

// take_folder (f111/io/run_folder.h) for a command, saying on stderr how
// many files of earlier runs it removed.
FolderLease take_output_folder(const std::filesystem::path& dir, const std::string& command,
                               const std::string& manifest, const std::vector<std::string>& outputs,
                               LockMode mode, bool clear_other_manifests = true);

// A writer's summary after an exception ended it between its running mark
// and its final summary (a case folder that cannot be created, an index
// that cannot be written): status failed, failure.kind "error" and the
// message. Best effort: the disk may take nothing more.
void commit_error_summary(const std::filesystem::path& summary, const std::string& command,
                          const std::string& reason);

// work(), the part of a writer between its running mark and its committed
// summary, with an escaping exception committed as commit_error_summary
// and rethrown (the exit status stays the contract's).
template <typename Work>
auto committing_errors(const std::filesystem::path& summary, const std::string& command, Work work)
    -> decltype(work()) {
  try {
    return work();
  } catch (const std::exception& error) {
    commit_error_summary(summary, command, error.what());
    throw;
  }
}

// The command line as given, for summary.json's "command".
std::string join_command_line(int argc, char** argv);

// Flushes the standard output and checks every write to it succeeded (a
// full disk or /dev/full): otherwise prints why to stderr and returns 1
// in place of a success.
int checked_stdout(int exit_status);

}  // namespace f111::app
