// Trims the F-111C at a flight condition (report §2.4) and prints the trim
// block of Appendix E. Links f111sim::core only.
//   trim_and_print [altitude_ft mach [data_dir]]
// The data folder defaults to the installed one the CMake package reported
// (f111sim_DATA_DIR); the database is loaded from an explicit path.
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"

namespace {

struct Request {
  f111::TrimCondition condition;
  std::filesystem::path data_dir = F111SIM_DATA_DIR;
};

Request parse_arguments(int argc, char** argv) {
  Request request;
  request.condition.mass_kg = 30000.0;  // Appendix E
  request.condition.altitude_ft = argc > 1 ? std::stod(argv[1]) : 400.0;
  request.condition.mach = argc > 2 ? std::stod(argv[2]) : 0.7;
  if (argc > 3) request.data_dir = argv[3];
  return request;
}

int run(const Request& request) {
  auto database = std::make_shared<const f111::AircraftDatabase>(
      f111::AircraftDatabase::load(request.data_dir / "database", "windtunnel"));
  const f111::AircraftModel model(database, f111::AircraftConfig{});
  const f111::TrimSummary summary = f111::trim(model, request.condition);
  std::cout << summary.BriefReport() << '\n';
  if (!summary.converged()) {
    std::cerr << "trim failed: " << summary.message << '\n';
    return 1;
  }
  // Appendix E trims in a handful of Newton iterations to a tiny residual.
  return summary.max_residual() < 1e-8 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse_arguments(argc, argv));
  } catch (const f111::InputError& error) {
    std::cerr << "input error: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 1;
  }
}
