#include "model_fixture.h"

#include <catch2/catch.hpp>
#include <map>
#include <mutex>

namespace f111::test {

std::shared_ptr<const AircraftDatabase> shipped_database(const std::string& variant) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const AircraftDatabase>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& entry = cache[variant];
  if (!entry) {
    entry = std::make_shared<const AircraftDatabase>(
        AircraftDatabase::load(std::string(F111_TEST_SOURCE_DIR) + "/data/database", variant));
  }
  return entry;
}

AircraftModel make_model(const std::string& variant, double sweep_deg, double drag_index,
                         bool burn_fuel) {
  AircraftConfig config;
  config.sweep_deg = sweep_deg;
  config.weapons_drag_index = drag_index;
  config.burn_fuel = burn_fuel;
  return AircraftModel(shipped_database(variant), config);
}

TrimSummary trimmed(const AircraftModel& model, double mass_kg, double mach, double altitude_ft) {
  TrimCondition condition;
  condition.mass_kg = mass_kg;
  condition.mach = mach;
  condition.altitude_ft = altitude_ft;
  TrimSummary summary = trim(model, condition);
  INFO(summary.FullReport());
  REQUIRE(summary.converged());
  return summary;
}

}  // namespace f111::test
