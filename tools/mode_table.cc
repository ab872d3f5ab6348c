// Trims and linearises the full model over a grid of sweep, Mach, altitude
// and mass and prints the rigid-body modes as the markdown table of
// docs/fcs.md ("Modes of the full model").
//   mode_table [DATA_DIR]               print the table
//   mode_table --check FILE [DATA_DIR]  exit 1 unless FILE holds the table
//                                       verbatim and every short-period,
//                                       Dutch-roll and roll mode is stable
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "f111/aircraft/linearize.h"
#include "f111/common/data_path.h"
#include "f111/trim/trim.h"

namespace {

struct Survey {
  std::string table;
  int unstable = 0;
  int trimmed = 0;
};

std::string describe(const f111::Mode& mode, bool oscillatory) {
  if (!mode.found) {
    return "—";
  }
  if (oscillatory) {
    return fmt::format("{:.2f} / {:.2f}", mode.natural_frequency_radps, mode.damping_ratio);
  }
  return fmt::format("{:.3f}", mode.eigenvalue.real());
}

bool stable(const f111::Mode& mode) { return mode.found && mode.eigenvalue.real() < 0.0; }

Survey survey(const std::filesystem::path& data_dir) {
  Survey s;
  s.table =
      "| sweep (deg) | Mach | altitude (ft) | mass (kg) | short period ωn (rad/s) / ζ | Dutch roll "
      "ωn / ζ | roll λ (1/s) | spiral λ | phugoid ωn / ζ | with FCS: least stable λ |\n"
      "|---:|---:|---:|---:|---|---|---|---|---|---|\n";
  auto database = std::make_shared<const f111::AircraftDatabase>(
      f111::AircraftDatabase::load(data_dir / "database", "flighttest"));
  for (double sweep : {16.0, 26.0, 45.0, 72.5}) {
    f111::AircraftConfig config;
    config.sweep_deg = sweep;
    const f111::AircraftModel model(database, config);
    for (double mach : {0.4, 0.6, 0.8, 0.9}) {
      for (double altitude_ft : {1000.0, 25000.0}) {
        for (double mass_kg : {22600.0, 40800.0}) {
          f111::TrimCondition condition;
          condition.mass_kg = mass_kg;
          condition.mach = mach;
          condition.altitude_ft = altitude_ft;
          const f111::TrimSummary trim = f111::trim(model, condition);
          const std::string head =
              fmt::format("| {:g} | {:.1f} | {:.0f} | {:.0f} |", sweep, mach, altitude_ft, mass_kg);
          if (!trim.converged()) {
            s.table +=
                head + fmt::format(" not trimmed: {} | | | | | |\n", f111::to_string(trim.status));
            continue;
          }
          ++s.trimmed;
          const f111::LinearModel full = f111::linearize(model, trim.state, trim.inputs);
          const f111::AircraftModes modes = f111::identify_modes(f111::bare_airframe(full));
          const std::complex<double> closed_loop = f111::least_stable_eigenvalue(full);
          if (!stable(modes.short_period) || !stable(modes.dutch_roll) || !stable(modes.roll)) {
            ++s.unstable;
          }
          s.table +=
              head + fmt::format(" {} | {} | {} | {} | {} | {:.4f}{:+.4f}i |\n",
                                 describe(modes.short_period, true),
                                 describe(modes.dutch_roll, true), describe(modes.roll, false),
                                 describe(modes.spiral, false), describe(modes.phugoid, true),
                                 closed_loop.real(), closed_loop.imag());
        }
      }
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = argc >= 3 && std::string(argv[1]) == "--check";
  const int data_arg = check ? 3 : 1;
  const std::filesystem::path data_dir =
      argc > data_arg ? std::filesystem::path(argv[data_arg]) : f111::default_data_dir();
  const Survey s = survey(data_dir);
  std::cout << s.table;
  std::cout << fmt::format(
      "{} conditions trimmed, {} with an unstable short-period, Dutch-roll "
      "or roll mode\n",
      s.trimmed, s.unstable);
  if (!check) {
    return 0;
  }
  std::ifstream in(argv[2]);
  std::stringstream contents;
  contents << in.rdbuf();
  if (contents.str().find(s.table) == std::string::npos) {
    std::cerr << argv[2]
              << ": the mode table is missing or out of date; regenerate with mode_table\n";
    return 1;
  }
  return s.unstable == 0 && s.trimmed > 0 ? 0 : 1;
}
