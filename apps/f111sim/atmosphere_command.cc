#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "command_support.h"
#include "f111/atmosphere/atmosphere.h"

namespace f111::app {
namespace {

struct AtmosphereOptions {
  double altitude_ft = 0.0;
  std::optional<double> mach;
  std::optional<double> tas_mps;
  bool json = false;
};

nlohmann::json number_or_null(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

int run_atmosphere(const AtmosphereOptions& options) {
  const AtmosphereSample air = standard_atmosphere(options.altitude_ft);
  std::optional<double> mach = options.mach;
  std::optional<double> tas_mps = options.tas_mps;
  if (mach) {
    tas_mps = true_airspeed_mps(air, *mach);
  } else if (tas_mps) {
    mach = mach_number(air, *tas_mps);
  }
  std::optional<double> qbar_Pa;
  if (mach) {
    qbar_Pa = dynamic_pressure_Pa(air, *mach);
  }
  if (options.json) {
    const nlohmann::json out = {
        {"pressure_Pa", air.pressure_Pa},     {"temperature_K", air.temperature_K},
        {"density_kgpm3", air.density_kgpm3}, {"sound_speed_mps", air.sound_speed_mps},
        {"mach", number_or_null(mach)},       {"tas_mps", number_or_null(tas_mps)},
        {"qbar_Pa", number_or_null(qbar_Pa)},
    };
    std::cout << out.dump(2) << '\n';
    return kExitOk;
  }
  fmt::print("Standard atmosphere (DSTO-RR-0129 Appendix B) at {:g} ft\n", options.altitude_ft);
  fmt::print("  pressure      {:12.1f} Pa\n", air.pressure_Pa);
  fmt::print("  temperature   {:12.3f} K\n", air.temperature_K);
  fmt::print("  density       {:12.5f} kg/m^3\n", air.density_kgpm3);
  fmt::print("  speed of sound{:12.3f} m/s\n", air.sound_speed_mps);
  if (mach) {
    fmt::print("  Mach          {:12.4f}\n", *mach);
    fmt::print("  true airspeed {:12.3f} m/s\n", *tas_mps);
    fmt::print("  dynamic press.{:12.1f} Pa\n", *qbar_Pa);
  }
  return kExitOk;
}

}  // namespace

void add_atmosphere_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<AtmosphereOptions>(
      parent, exit_status, "atmosphere",
      "Standard atmosphere of the report (Appendix B) at an altitude; with a Mach number or\n"
      "true airspeed also the other one and the dynamic pressure.",
      run_atmosphere);
  cmd->add_option("--altitude-ft", options->altitude_ft, "Altitude in feet (0 to 65000)")
      ->required();
  auto* mach =
      cmd->add_option("--mach", options->mach, "Mach number")->check(finite_range(0.0, 5.0));
  auto* tas = cmd->add_option("--tas-mps", options->tas_mps, "True airspeed in m/s")
                  ->check(finite_range(0.0, 2000.0));
  mach->excludes(tas);
  cmd->add_flag("--json", options->json,
                "Print one JSON object with keys pressure_Pa, temperature_K, density_kgpm3,\n"
                "sound_speed_mps, mach, tas_mps, qbar_Pa (mach, tas_mps and qbar_Pa are null\n"
                "without --mach or --tas-mps)");
}

}  // namespace f111::app
