#include "command_support.h"

namespace f111::app {

CLI::Option* add_data_dir_option(CLI::App& app, std::string& data_dir, const std::string& help) {
  return app.add_option("--data-dir", data_dir, help);
}

InputError option_error(std::string option, std::string value, std::string allowed,
                        std::string problem) {
  return InputError(InputErrorDetail{"command line", std::move(option), std::move(value),
                                     std::move(allowed), std::move(problem)});
}

}  // namespace f111::app
