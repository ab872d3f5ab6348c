// Database load (issue 16): one table file and the whole database, from
// the binary form beside the JSON (what load_table_set does when it is
// there and current) and from the JSON alone. And the three per-evaluation
// calls of the prepared database along a slowly moving flight condition,
// as the model makes them every derivative (hints warm, no clamping).
// Run: build/bin/database_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "f111/common/data_path.h"
#include "f111/database/aircraft_database.h"
#include "f111/database/table_binary.h"
#include "f111/database/table_io.h"

namespace {

std::filesystem::path database_dir() { return f111::default_data_dir() / "database"; }

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::filesystem::path kAero = database_dir() / "aero_windtunnel.json";

void BM_LoadAeroFile(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::load_table_set(kAero));
  }
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(kAero)));
}
BENCHMARK(BM_LoadAeroFile)->Unit(benchmark::kMillisecond);

// The JSON path alone, text already in memory (nlohmann + strict validation).
void BM_ParseAeroJson(benchmark::State& state) {
  const std::string text = read_file(kAero);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::parse_table_set_text(text, kAero.string()));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ParseAeroJson)->Unit(benchmark::kMillisecond);

// The binary path alone, bytes already in memory (checksum + decode + validation).
void BM_DecodeAeroBinary(benchmark::State& state) {
  const std::string text = read_file(kAero);
  const std::string bytes = read_file(f111::binary_table_path(kAero));
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::decode_binary_table_set(bytes, text, kAero.string()));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_DecodeAeroBinary)->Unit(benchmark::kMillisecond);

void BM_ChecksumAeroJson(benchmark::State& state) {
  const std::string text = read_file(kAero);
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::table_text_checksum(text));
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_ChecksumAeroJson)->Unit(benchmark::kMillisecond);

// What `f111sim trim` loads: one aerodynamic variant, propulsion, mass.
void BM_LoadDatabase(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::AircraftDatabase::load(database_dir(), "windtunnel"));
  }
}
BENCHMARK(BM_LoadDatabase)->Unit(benchmark::kMillisecond);

const f111::SweptDatabase& swept_database() {
  static const f111::SweptDatabase swept =
      f111::AircraftDatabase::load(database_dir(), "windtunnel").prepare(16.0);
  return swept;
}

// The i-th condition of a slow manoeuvre: every variable inside its grid.
f111::FlightCondition condition_at(std::int64_t i) {
  const double t = static_cast<double>(i % 4096) / 4096.0;
  f111::FlightCondition c;
  c.altitude_m = 3000.0 + 500.0 * std::sin(6.283 * t);
  c.mach = 0.6 + 0.1 * std::cos(6.283 * t);
  c.alpha_rad = 0.05 + 0.04 * std::sin(12.566 * t);
  c.elevator_rad = -0.05 + 0.03 * std::cos(12.566 * t);
  c.aileron_rad = 0.02 * std::sin(25.13 * t);
  c.rudder_rad = 0.01 * std::cos(25.13 * t);
  c.spoiler_rad = 0.03 * std::sin(25.13 * t);
  c.throttle_lagged = 6.0 + 2.0 * std::sin(6.283 * t);
  return c;
}

// SweptDatabase::evaluate with the cg transfer: the model's aerodynamic call.
void BM_SweptEvaluate(benchmark::State& state) {
  const f111::SweptDatabase& swept = swept_database();
  const f111::MassProperties mass = swept.mass_properties(35000.0);
  f111::LookupScratch scratch;
  f111::AeroCoefficients out;
  std::int64_t i = 0;
  for (auto _ : state) {
    swept.evaluate(condition_at(i++), mass, out, scratch);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SweptEvaluate);

void BM_SweptPropulsion(benchmark::State& state) {
  const f111::SweptDatabase& swept = swept_database();
  f111::LookupScratch scratch;
  std::int64_t i = 0;
  for (auto _ : state) {
    const f111::FlightCondition c = condition_at(i++);
    benchmark::DoNotOptimize(swept.propulsion(c.altitude_m, c.mach, c.throttle_lagged, scratch));
  }
}
BENCHMARK(BM_SweptPropulsion);

// Fuel burning by grams per call, as between time steps.
void BM_SweptMassProperties(benchmark::State& state) {
  const f111::SweptDatabase& swept = swept_database();
  double mass_kg = 38000.0;
  for (auto _ : state) {
    mass_kg = mass_kg > 24000.0 ? mass_kg - 0.01 : 38000.0;
    benchmark::DoNotOptimize(swept.mass_properties(mass_kg));
  }
}
BENCHMARK(BM_SweptMassProperties);

}  // namespace
