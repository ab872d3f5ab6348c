#pragma once

#include <CLI/CLI.hpp>

// Each f111sim subcommand registers its options and a handler. Handlers
// return the process exit status: 0 success, 2 bad usage or input, 1 a
// failure during a computation.
namespace f111::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// Registers the subcommand on `parent`; the handler stores its exit status
// in `*exit_status` when the subcommand runs.
void add_atmosphere_command(CLI::App& parent, int* exit_status);
void add_trim_command(CLI::App& parent, int* exit_status);
void add_linearize_command(CLI::App& parent, int* exit_status);
void add_run_commands(CLI::App& parent, int* exit_status, const std::string& command_line);
void add_validate_command(CLI::App& parent, int* exit_status);
void add_track_command(CLI::App& parent, int* exit_status);
void add_batch_command(CLI::App& parent, int* exit_status, const std::string& command_line);
void add_export_command(CLI::App& parent, int* exit_status);
void add_tune_command(CLI::App& parent, int* exit_status);

}  // namespace f111::app
