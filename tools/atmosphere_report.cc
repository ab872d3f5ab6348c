// Prints the table of docs/atmosphere.md: how far the report's Appendix B
// fits depart from the 1976 US Standard Atmosphere, 0 to 50 000 ft.
//   atmosphere_report            print the table
//   atmosphere_report --check F  exit 1 unless file F contains the table verbatim
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "f111/atmosphere/atmosphere.h"
#include "f111/atmosphere/us1976.h"
#include "f111/common/units.h"

namespace {

double percent(double fit, double reference) { return 100.0 * (fit / reference - 1.0); }

std::string departure_table() {
  std::string table =
      "| altitude (ft) | P fit (Pa) | P 1976 (Pa) | ΔP (%) | T fit (K) | T 1976 (K) | ΔT (%) | "
      "ρ fit (kg/m³) | ρ 1976 (kg/m³) | Δρ (%) |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int h_ft = 0; h_ft <= 50000; h_ft += 2500) {
    const f111::AtmosphereSample fit = f111::standard_atmosphere(h_ft);
    const f111::AtmosphereSample ref = f111::us1976_atmosphere_m(f111::ft_to_m(h_ft));
    table += fmt::format(
        "| {} | {:.1f} | {:.1f} | {:+.3f} | {:.2f} | {:.2f} | {:+.3f} | {:.5f} | {:.5f} | {:+.3f} "
        "|\n",
        h_ft, fit.pressure_Pa, ref.pressure_Pa, percent(fit.pressure_Pa, ref.pressure_Pa),
        fit.temperature_K, ref.temperature_K, percent(fit.temperature_K, ref.temperature_K),
        fit.density_kgpm3, ref.density_kgpm3, percent(fit.density_kgpm3, ref.density_kgpm3));
  }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string table = departure_table();
  if (argc == 3 && std::string(argv[1]) == "--check") {
    std::ifstream in(argv[2]);
    std::stringstream contents;
    contents << in.rdbuf();
    if (contents.str().find(table) == std::string::npos) {
      std::cerr << argv[2] << ": the departure table is missing or out of date; regenerate it with "
                << "atmosphere_report and paste it in:\n"
                << table;
      return 1;
    }
    return 0;
  }
  std::cout << table;
  return 0;
}
