// f111sim: command-line front end to the f111sim library.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "command_support.h"
#include "commands.h"
#include "f111/build_config.h"
#include "f111/common/error.h"

namespace {

bool is_subcommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == name) {
      return true;
    }
  }
  return false;
}

// Parses the command line and runs the subcommand; every exception it can
// throw becomes the exit status of the contract (0, 2 bad input, 1 failure).
int parse_and_run(CLI::App& app, int argc, char** argv, const int& exit_status) {
  using namespace f111::app;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and usage hint to stderr
    return kExitBadInput;
  } catch (const f111::InputError& e) {
    std::cerr << "f111sim: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "f111sim: " << e.what() << '\n';
    return kExitFailure;
  } catch (...) {
    std::cerr << "f111sim: unexpected error (not a std::exception)\n";
    return kExitFailure;
  }
  return exit_status;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace f111::app;
  CLI::App app{
      "f111sim: F-111C flight dynamics and manoeuvre controller (after DSTO-RR-0129).\n"
      "Exit status: 0 success, 2 bad usage or input, 1 failure during a run.\n"
      "Documentation: " +
      doc_reference("") + " (scenarios.md, embedding.md, ...) and man f111sim."};
  app.set_version_flag("--version", std::string("f111sim ") + f111::build_config::kVersion);
  app.require_subcommand(1);

  int exit_status = kExitOk;
  const std::string command_line = join_command_line(argc, argv);
  add_atmosphere_command(app, &exit_status);
  add_trim_command(app, &exit_status);
  add_linearize_command(app, &exit_status);
  add_run_commands(app, &exit_status, command_line);
  add_validate_command(app, &exit_status);
  add_track_command(app, &exit_status);
  add_batch_command(app, &exit_status, command_line);
  add_export_command(app, &exit_status);
  add_tune_command(app, &exit_status);

  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(app, argv[1])) {
    std::cerr << "f111sim: unknown command '" << argv[1]
              << "'; commands: atmosphere, trim, linearize, run, validate, track, batch, export, "
                 "tune (see "
                 "f111sim --help)\n";
    return kExitBadInput;
  }
  return checked_stdout(parse_and_run(app, argc, argv, exit_status));
}
