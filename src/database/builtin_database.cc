// AircraftDatabase::builtin: the shipped tables embedded in the library at
// build time (cmake/builtin_database.cmake), decoded as the binary files
// beside the JSON are (table_binary.h). Everything that refers to the blobs
// is in this file, so that a static program that never asks for the
// built-in database does not link their 4.4 MB.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "f111/common/data_path.h"
#include "f111/common/error.h"
#include "f111/database/aircraft_database.h"
#include "f111/database/table_binary.h"

// The blobs' bounds, defined by the generated builtin_database_blobs.cc;
// hidden, so that the compiler addresses them PC-relative and a shared core
// exports none of them.
#define F111_BUILTIN_BLOB(name)                                                              \
  extern "C" __attribute__((visibility("hidden"))) const char f111_builtin_##name##_begin[]; \
  extern "C" __attribute__((visibility("hidden"))) const char f111_builtin_##name##_end[];
F111_BUILTIN_BLOB(aero_windtunnel)
F111_BUILTIN_BLOB(aero_flighttest)
F111_BUILTIN_BLOB(propulsion)
F111_BUILTIN_BLOB(mass_properties)
#undef F111_BUILTIN_BLOB

namespace f111 {
namespace {

std::string_view blob(const char* begin, const char* end) {
  return {begin, static_cast<std::size_t>(end - begin)};
}

// Named after the file it was made from, so that an error reads like one of
// a loaded database.
TableSet decode(std::string_view bytes, std::string_view file) {
  return decode_embedded_table_set(bytes,
                                   std::string(kBuiltinDatabaseSource) + " " + std::string(file));
}

}  // namespace

AircraftDatabase AircraftDatabase::builtin(std::string_view name) {
  if (std::find(kAeroVariants.begin(), kAeroVariants.end(), name) == kAeroVariants.end()) {
    throw InputError(InputErrorDetail{"AircraftDatabase::builtin", "name", std::string(name),
                                      "windtunnel, flighttest",
                                      "no built-in database of that name"});
  }
  const std::string_view aero =
      name == "windtunnel"
          ? blob(f111_builtin_aero_windtunnel_begin, f111_builtin_aero_windtunnel_end)
          : blob(f111_builtin_aero_flighttest_begin, f111_builtin_aero_flighttest_end);
  AircraftDatabase database(
      decode(aero, "aero_" + std::string(name) + ".json"),
      decode(blob(f111_builtin_propulsion_begin, f111_builtin_propulsion_end), "propulsion.json"),
      decode(blob(f111_builtin_mass_properties_begin, f111_builtin_mass_properties_end),
             "mass_properties.json"));
  database.source_ = std::string(kBuiltinDatabaseSource);
  return database;
}

AircraftDatabase load_default_database(std::string_view variant) {
  if (const std::optional<std::filesystem::path> data_dir = find_data_dir()) {
    return AircraftDatabase::load(*data_dir / "database", variant);
  }
  return AircraftDatabase::builtin(variant);
}

}  // namespace f111
