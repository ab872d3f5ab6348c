// Generates the open F-111C database (docs/database.md) from the models in
// tools/gen_database/:
//   gen_database                     write the files (JSON and the binary form
//                                    beside each, table_binary.h) into <source>/data/database
//   gen_database --output-dir DIR    write them into DIR
//   gen_database --check DIR         exit 1 unless DIR holds exactly what would be written
//   gen_database --summary           print the calibration only
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "f111/common/error.h"
#include "f111/database/table_binary.h"
#include "f111/database/table_io.h"
#include "gen_database/calibration.h"
#include "gen_database/tables.h"

namespace {

using f111::TableSet;

struct GeneratedFile {
  std::string name;
  TableSet tables;
};

std::vector<GeneratedFile> generate(const f111::gen::Calibration& cal) {
  const f111::gen::Grids grids;
  std::vector<GeneratedFile> files;
  files.push_back(
      {"aero_windtunnel.json",
       f111::gen::aero_table_set(cal, cal.windtunnel, cal.windtunnel_static_margin, grids)});
  files.push_back(
      {"aero_flighttest.json",
       f111::gen::aero_table_set(cal, cal.flighttest, cal.flighttest_static_margin, grids)});
  files.push_back({"propulsion.json", f111::gen::propulsion_table_set(cal, grids)});
  files.push_back({"mass_properties.json", f111::gen::mass_table_set(grids)});
  return files;
}

void print_summary(const f111::gen::Calibration& cal) {
  const auto variant = [](const f111::gen::VariantParameters& p, double margin) {
    fmt::print(
        "  {:<10}  K_WB {:.5f}  alpha0 {:+.4f} deg  Cm_ac {:+.5f}  x_ac(26) {:+.4f} m  "
        "CD0 {:.5f}  static margin (App. E point) {:.4f}\n",
        p.name, p.wing_body_factor, p.zero_lift_alpha_deg, p.zero_lift_moment, p.wing_body_centre_m,
        p.minimum_drag_base, margin);
  };
  fmt::print("calibration:\n");
  variant(cal.windtunnel, cal.windtunnel_static_margin);
  variant(cal.flighttest, cal.flighttest_static_margin);
  fmt::print("  dry throttle exponent {:.5f}\n", cal.dry_throttle_exponent);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

int check(const std::vector<GeneratedFile>& files, const std::filesystem::path& directory) {
  int stale = 0;
  for (const GeneratedFile& file : files) {
    const std::filesystem::path path = directory / file.name;
    const std::string text = f111::format_table_set(file.tables);
    const std::filesystem::path binary = f111::binary_table_path(path);
    for (const auto& [written, expected] :
         {std::pair{path, text},
          std::pair{binary, f111::encode_binary_table_set(file.tables, text)}}) {
      if (read_file(written) != expected) {
        std::cerr << written.string() << ": differs from what tools/gen_database.cc generates; "
                  << "regenerate with gen_database\n";
        ++stale;
      }
    }
  }
  return stale == 0 ? 0 : 1;
}

// The binary form beside the JSON (table_binary.h), tied to its exact text.
void write_binary(const TableSet& tables, const std::filesystem::path& json_path) {
  const std::filesystem::path path = f111::binary_table_path(json_path);
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream << f111::encode_binary_table_set(tables, f111::format_table_set(tables));
  stream.close();
  if (!stream) {
    throw std::runtime_error("cannot write " + path.string());
  }
  std::cout << "wrote " << path.string() << "\n";
}

int write(const std::vector<GeneratedFile>& files, const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  for (const GeneratedFile& file : files) {
    const std::filesystem::path path = directory / file.name;
    f111::save_table_set(file.tables, path);
    std::cout << "wrote " << path.string() << "\n";
    write_binary(file.tables, path);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const f111::gen::Calibration cal = f111::gen::calibrate();
    if (args.size() == 1 && args[0] == "--summary") {
      print_summary(cal);
      return 0;
    }
    if (args.size() == 2 && args[0] == "--check") {
      return check(generate(cal), args[1]);
    }
    std::filesystem::path directory = std::filesystem::path(F111_SOURCE_DATA_DIR) / "database";
    if (args.size() == 2 && args[0] == "--output-dir") {
      directory = args[1];
    } else if (!args.empty()) {
      std::cerr << "usage: gen_database [--output-dir DIR | --check DIR | --summary]\n";
      return 2;
    }
    print_summary(cal);
    return write(generate(cal), directory);
  } catch (const f111::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "gen_database: " << error.what() << "\n";
    return 1;
  }
}
