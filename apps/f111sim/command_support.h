#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "commands.h"
#include "f111/common/error.h"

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

// Registers subcommand `name` on `parent` with default-constructed Options.
// When the subcommand runs, `handler(options)` returns its exit status,
// stored in `*exit_status`; a CLI::ParseError or InputError it throws is
// bad usage, as for any option (main.cc).
template <typename Options, typename Handler>
Command<Options> add_command(CLI::App& parent, int* exit_status, std::string name,
                             std::string description, Handler handler) {
  auto options = std::make_shared<Options>();
  CLI::App* app = parent.add_subcommand(std::move(name), std::move(description));
  app->callback([options, exit_status, handler] { *exit_status = handler(*options); });
  return {app, options.get()};
}

inline constexpr const char* kShippedDataDirHelp =
    "Folder holding database/ (default: the shipped data)";

// --data-dir: where database/ is; the string stays empty unless given.
CLI::Option* add_data_dir_option(CLI::App& app, std::string& data_dir,
                                 const std::string& help = kShippedDataDirHelp);

// A bad value of a command-line option, for the message naming option,
// value and what is allowed (source "command line").
InputError option_error(std::string option, std::string value, std::string allowed,
                        std::string problem = "bad option value");

}  // namespace f111::app
