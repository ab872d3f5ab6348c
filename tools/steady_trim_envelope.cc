// Trims the steady motions of docs/trim.md ("Envelope of the steady
// motions") over a grid of sweep, Mach and altitude at 30 000 kg and prints
// the table: a 2 g and a 4 g level turn, a 2 g pull-up, a 10° climb and a
// 5° sideslip, or why each cannot be trimmed.
//   steady_trim_envelope [DATA_DIR]               print the table
//   steady_trim_envelope --check FILE [DATA_DIR]  exit 1 unless FILE holds it
//                                                 verbatim and every trimmed
//                                                 point is at rest
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "f111/common/data_path.h"
#include "f111/common/units.h"
#include "f111/trim/trim.h"

namespace {

constexpr double kSweeps_deg[] = {16.0, 26.0, 45.0, 72.5};
constexpr double kMachs[] = {0.5, 0.7, 0.9};
constexpr double kAltitudes_ft[] = {10.0, 10000.0, 25000.0};
constexpr double kMass_kg = 30000.0;

enum class Motion { kTurn2g, kTurn4g, kPullup2g, kClimb10, kSideslip5 };
constexpr Motion kMotions[] = {Motion::kTurn2g, Motion::kTurn4g, Motion::kPullup2g,
                               Motion::kClimb10, Motion::kSideslip5};

f111::TrimCondition condition_for(Motion motion, double mach, double altitude_ft) {
  f111::TrimCondition c;
  c.mass_kg = kMass_kg;
  c.mach = mach;
  c.altitude_ft = altitude_ft;
  switch (motion) {
    case Motion::kTurn2g:
      c.turn_load_factor = 2.0;
      break;
    case Motion::kTurn4g:
      c.turn_load_factor = 4.0;
      break;
    case Motion::kPullup2g:
      c.pullup_load_factor = 2.0;
      break;
    case Motion::kClimb10:
      c.gamma_rad = f111::deg_to_rad(10.0);
      break;
    case Motion::kSideslip5:
      c.sideslip_rad = f111::deg_to_rad(5.0);
      break;
  }
  return c;
}

std::string cell(Motion motion, const f111::TrimSummary& t) {
  if (!t.converged()) {
    return fmt::format("✗ {}", f111::to_string(t.status));
  }
  const f111::AirframeState& a = t.state.airframe;
  using f111::rad_to_deg;
  switch (motion) {
    case Motion::kTurn2g:
    case Motion::kTurn4g:
      return fmt::format("{:.2f} / {:.2f} / {:.3f} / {:.2f}", rad_to_deg(a.phi_rad),
                         rad_to_deg(a.alpha_rad), t.inputs.stick_lon, t.inputs.throttle_lever);
    case Motion::kPullup2g:
    case Motion::kClimb10:
      return fmt::format("{:.2f} / {:.3f} / {:.2f}", rad_to_deg(a.alpha_rad), t.inputs.stick_lon,
                         t.inputs.throttle_lever);
    case Motion::kSideslip5:
      return fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.3f}", rad_to_deg(a.phi_rad),
                         rad_to_deg(t.outputs.surfaces.aileron_rad),
                         rad_to_deg(t.outputs.surfaces.rudder_rad), t.inputs.pedal);
  }
  return "";
}

struct Survey {
  std::string table;
  int trimmed = 0;
  int not_at_rest = 0;
};

Survey survey(const std::filesystem::path& data_dir) {
  auto database = std::make_shared<const f111::AircraftDatabase>(
      f111::AircraftDatabase::load(data_dir / "database", "windtunnel"));
  Survey s;
  s.table =
      "| sweep (deg) | Mach | altitude (ft) | 2 g turn: φ / α / stick / lever | 4 g turn: φ / α / "
      "stick / lever | 2 g pull-up: α / stick / lever | 10° climb: α / stick / lever | 5° "
      "sideslip: φ / δa / δr / pedal |\n|---:|---:|---:|---|---|---|---|---|\n";
  for (double sweep : kSweeps_deg) {
    f111::AircraftConfig config;
    config.sweep_deg = sweep;
    const f111::AircraftModel model(database, config);
    for (double mach : kMachs) {
      for (double altitude_ft : kAltitudes_ft) {
        s.table += fmt::format("| {:g} | {:.1f} | {:g} |", sweep, mach, altitude_ft);
        for (Motion motion : kMotions) {
          const f111::TrimSummary t = f111::trim(model, condition_for(motion, mach, altitude_ft));
          if (t.converged()) {
            ++s.trimmed;
            s.not_at_rest += t.max_residual() < 1e-8 ? 0 : 1;
          }
          s.table += fmt::format(" {} |", cell(motion, t));
        }
        s.table += "\n";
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
  std::cout << fmt::format("{} steady motions trimmed, {} not at rest\n", s.trimmed, s.not_at_rest);
  if (!check) {
    return 0;
  }
  std::ifstream in(argv[2]);
  std::stringstream contents;
  contents << in.rdbuf();
  if (contents.str().find(s.table) == std::string::npos) {
    std::cerr << argv[2] << ": the steady-motion envelope table is missing or out of date; "
              << "regenerate it with steady_trim_envelope\n";
    return 1;
  }
  return s.trimmed > 0 && s.not_at_rest == 0 ? 0 : 1;
}
