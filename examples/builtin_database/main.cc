// Trims the F-111C at the Appendix E condition (30 000 kg, Λ = 26°,
// M 0.7, 400 ft) on the database compiled into the library, so it needs no
// data folder, no F111_DATA_DIR and no path from the package. Links
// f111sim::core only.
//   builtin_database [windtunnel|flighttest]
// Exit 0 when the trim converges to a tiny residual; 2 for an unknown name
// (the InputError names the allowed ones); 1 otherwise.
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/trim/trim.h"
#include "f111/version.h"

namespace {

int run(const std::string& name) {
  auto database =
      std::make_shared<const f111::AircraftDatabase>(f111::AircraftDatabase::builtin(name));
  const f111::AircraftModel model(database, f111::AircraftConfig{});
  f111::TrimCondition condition;  // 30 000 kg, 400 ft
  condition.mach = 0.7;
  const f111::TrimSummary summary = f111::trim(model, condition);
  std::cout << "f111sim " << f111::kVersion << ", database " << database->variant()
            << " from: " << database->source() << '\n'
            << summary.BriefReport() << '\n';
  if (!database->is_builtin()) {
    std::cerr << "expected the built-in database\n";
    return 1;
  }
  if (!summary.converged()) {
    std::cerr << "trim failed: " << summary.message << '\n';
    return 1;
  }
  return summary.max_residual() < 1e-8 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc > 1 ? argv[1] : "windtunnel");
  } catch (const f111::InputError& error) {
    std::cerr << "input error: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << '\n';
    return 1;
  }
}
