// The built-in database (AircraftDatabase::builtin): the tables embedded in
// the library at build time equal the shipped files bit for bit, read from
// the JSON itself (so a stale binary file could not pass), and so do the
// coefficients at sample points and a trim.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <sstream>
#include <string>

#include "f111/aircraft/aircraft.h"
#include "f111/aircraft/state_vector.h"
#include "f111/common/error.h"
#include "f111/common/units.h"
#include "f111/database/aircraft_database.h"
#include "f111/database/table_io.h"
#include "f111/trim/trim.h"

namespace f111 {
namespace {

using Catch::Matchers::Contains;

const std::filesystem::path kDatabase =
    std::filesystem::path(F111_TEST_SOURCE_DIR) / "data" / "database";

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TableSet from_json(const std::string& file) {
  return parse_table_set_text(read_text(kDatabase / file), file);
}

// A struct of doubles (AeroCoefficients, PropulsionOutput, ...).
template <typename T>
bool same_struct_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// Bit for bit, not ==: -0 and +0 compare equal but are different tables.
void require_bit_identical(const TableSet& a, const TableSet& b) {
  REQUIRE(a == b);
  REQUIRE(a.size() == b.size());
  for (const auto& [name, table] : a.tables()) {
    INFO(name);
    const Table& other = b.at(name);
    CHECK(same_bits(table.data(), other.data()));
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      CHECK(same_bits(table.axes()[d].breakpoints, other.axes()[d].breakpoints));
    }
  }
  CHECK(a.metadata_json() == b.metadata_json());
  CHECK(a.variant() == b.variant());
  CHECK(a.provenance() == b.provenance());
}

struct Lcg {
  std::uint64_t state = 2718281828;
  double uniform(double low, double high) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return low + (high - low) * static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

FlightCondition random_condition(Lcg& rng) {
  FlightCondition c;
  c.altitude_m = ft_to_m(rng.uniform(0.0, 65000.0));
  c.mach = rng.uniform(0.2, 1.2);
  c.alpha_rad = deg_to_rad(rng.uniform(-10.0, 25.0));
  c.elevator_rad = deg_to_rad(rng.uniform(-25.0, 15.0));
  c.aileron_rad = deg_to_rad(rng.uniform(-20.0, 20.0));
  c.rudder_rad = deg_to_rad(rng.uniform(-30.0, 30.0));
  c.spoiler_rad = deg_to_rad(rng.uniform(-45.0, 45.0));
  c.throttle_lagged = rng.uniform(1.0, 15.0);
  return c;
}

TEST_CASE("the built-in databases equal the shipped JSON files table for table, bit for bit",
          "[database][builtin]") {
  const TableSet propulsion = from_json("propulsion.json");
  const TableSet mass = from_json("mass_properties.json");
  for (const char* variant : {"windtunnel", "flighttest"}) {
    INFO(variant);
    const AircraftDatabase builtin = AircraftDatabase::builtin(variant);
    require_bit_identical(builtin.aerodynamics(),
                          from_json("aero_" + std::string(variant) + ".json"));
    require_bit_identical(builtin.propulsion(), propulsion);
    require_bit_identical(builtin.mass_properties(), mass);
    CHECK(builtin.variant() == variant);
    CHECK(builtin.is_builtin());
    CHECK(builtin.source() == "built-in");
    CHECK(builtin.empty_mass_kg() == AircraftDatabase::load(kDatabase, variant).empty_mass_kg());
  }
}

TEST_CASE("builtin(x) evaluates bit for bit as load(data/database, x)", "[database][builtin]") {
  for (const char* variant : {"windtunnel", "flighttest"}) {
    INFO(variant);
    const AircraftDatabase builtin = AircraftDatabase::builtin(variant);
    const AircraftDatabase loaded = AircraftDatabase::load(kDatabase, variant);
    CHECK_FALSE(loaded.is_builtin());
    CHECK(loaded.source() == kDatabase.string());
    Lcg rng;
    for (const double sweep_deg : {16.0, 26.0, 44.5, 54.0, 72.5}) {
      const SweptDatabase a = builtin.prepare(sweep_deg);
      const SweptDatabase b = loaded.prepare(sweep_deg);
      LookupScratch scratch_a;
      LookupScratch scratch_b;
      for (int k = 0; k < 200; ++k) {
        const FlightCondition c = random_condition(rng);
        const MassProperties mass = b.mass_properties(rng.uniform(20000.0, 45000.0));
        AeroCoefficients out_a;
        AeroCoefficients out_b;
        a.evaluate(c, mass, out_a, scratch_a);
        b.evaluate(c, mass, out_b, scratch_b);
        REQUIRE(same_struct_bits(out_a, out_b));
        REQUIRE(same_struct_bits(a.propulsion(c.altitude_m, c.mach, c.throttle_lagged, scratch_a),
                                 b.propulsion(c.altitude_m, c.mach, c.throttle_lagged, scratch_b)));
        REQUIRE(same_struct_bits(a.mass_properties(mass.mass_kg), mass));
      }
    }
  }
}

TEST_CASE("a trim on the built-in database is the trim on the files", "[database][builtin]") {
  for (const char* variant : {"windtunnel", "flighttest"}) {
    INFO(variant);
    const AircraftModel on_builtin(
        std::make_shared<const AircraftDatabase>(AircraftDatabase::builtin(variant)),
        AircraftConfig{});
    const AircraftModel on_files(
        std::make_shared<const AircraftDatabase>(AircraftDatabase::load(kDatabase, variant)),
        AircraftConfig{});
    TrimCondition condition;  // Appendix E: 30 000 kg, 400 ft
    condition.mach = 0.7;
    const TrimSummary a = trim(on_builtin, condition);
    const TrimSummary b = trim(on_files, condition);
    REQUIRE(a.converged());
    CHECK(a.iterations == b.iterations);
    const AircraftStateVector state_a = pack(a.state);
    const AircraftStateVector state_b = pack(b.state);
    CHECK(std::memcmp(state_a.data(), state_b.data(), sizeof(double) * state_a.size()) == 0);
    CHECK(same_struct_bits(a.inputs, b.inputs));
    CHECK(a.FullReport() == b.FullReport());
  }
}

TEST_CASE("an unknown built-in database is an InputError naming it and the allowed names",
          "[database][builtin]") {
  try {
    (void)AircraftDatabase::builtin("wind tunnel");
    FAIL("no exception");
  } catch (const InputError& error) {
    CHECK_THAT(error.what(), Contains("wind tunnel") && Contains("windtunnel, flighttest") &&
                                 Contains("AircraftDatabase::builtin"));
  }
}

}  // namespace
}  // namespace f111
