// A one-file consumer built with `pkg-config --cflags --libs f111sim` by
// install_examples.sh: trims at the Appendix E condition with the core and
// writes the result with the full library's JSON form.
#include <iostream>
#include <memory>

#include "f111/aircraft/aircraft.h"
#include "f111/database/aircraft_database.h"
#include "f111/io/summary_json.h"
#include "f111/trim/trim.h"

int main() {
  auto database = std::make_shared<const f111::AircraftDatabase>(f111::AircraftDatabase::load(
      std::filesystem::path(F111SIM_DATA_DIR) / "database", "windtunnel"));
  const f111::AircraftModel model(database, f111::AircraftConfig{});
  f111::TrimCondition condition;
  condition.mach = 0.7;
  const f111::TrimSummary summary = f111::trim(model, condition);
  const nlohmann::json j = f111::to_json(summary);
  std::cout << j.dump() << '\n';
  return summary.converged() && j.contains("alpha_deg") ? 0 : 1;
}
