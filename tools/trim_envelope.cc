// Trims the aircraft over the envelope grid of docs/trim.md and prints the
// tables: trim α, elevator, throttle and thrust, or why a point cannot be
// trimmed.
//   trim_envelope [DATA_DIR]               print the tables
//   trim_envelope --check FILE [DATA_DIR]  exit 1 unless FILE holds them verbatim
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "f111/common/data_path.h"
#include "f111/trim/trim.h"

namespace {

constexpr double kSweeps_deg[] = {16.0, 26.0, 35.0, 45.0, 55.0, 72.5};
constexpr double kMachs[] = {0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
// 10 ft is the report's lowest trim altitude (its trim prompt, Appendix E).
constexpr double kAltitudes_ft[] = {10.0, 10000.0, 20000.0, 30000.0, 40000.0, 50000.0};
constexpr double kMasses_kg[] = {22600.0, 30000.0, 40800.0};

std::string cell(const f111::TrimSummary& trim) {
  if (!trim.converged()) {
    return fmt::format("✗ {}", f111::to_string(trim.status));
  }
  return fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.1f}",
                     trim.state.airframe.alpha_rad * 57.29577951308232,
                     trim.outputs.surfaces.elevator_rad * 57.29577951308232,
                     trim.inputs.throttle_lever, trim.outputs.propulsion.thrust_N / 1000.0);
}

std::string envelope(const std::filesystem::path& data_dir, int* failures) {
  auto database = std::make_shared<const f111::AircraftDatabase>(
      f111::AircraftDatabase::load(data_dir / "database", "windtunnel"));
  std::string out;
  *failures = 0;
  for (double sweep : kSweeps_deg) {
    f111::AircraftConfig config;
    config.sweep_deg = sweep;
    const f111::AircraftModel model(database, config);
    out += fmt::format("\n### Sweep {:g}°\n\n", sweep);
    out +=
        "| Mach | altitude (ft) | 22 600 kg | 30 000 kg | 40 800 kg |\n|---:|---:|---|---|---|\n";
    for (double mach : kMachs) {
      for (double altitude_ft : kAltitudes_ft) {
        out += fmt::format("| {:.1f} | {:g} |", mach, altitude_ft);
        for (double mass_kg : kMasses_kg) {
          f111::TrimCondition condition;
          condition.mass_kg = mass_kg;
          condition.mach = mach;
          condition.altitude_ft = altitude_ft;
          const f111::TrimSummary trim = f111::trim(model, condition);
          *failures += trim.converged() ? 0 : 1;
          out += fmt::format(" {} |", cell(trim));
        }
        out += "\n";
      }
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = argc >= 3 && std::string(argv[1]) == "--check";
  const int data_arg = check ? 3 : 1;
  const std::filesystem::path data_dir =
      argc > data_arg ? std::filesystem::path(argv[data_arg]) : f111::default_data_dir();
  int failures = 0;
  const std::string tables = envelope(data_dir, &failures);
  if (!check) {
    std::cout << tables;
    std::cerr << failures << " grid points cannot be trimmed\n";
    return 0;
  }
  std::ifstream in(argv[2]);
  std::stringstream contents;
  contents << in.rdbuf();
  if (contents.str().find(tables) == std::string::npos) {
    std::cerr << argv[2] << ": the envelope tables are missing or out of date; regenerate them "
              << "with trim_envelope\n";
    return 1;
  }
  return 0;
}
