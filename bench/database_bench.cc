// Database load (issue 16): one table file and the whole database, from
// the binary form beside the JSON (what load_table_set does when it is
// there and current) and from the JSON alone. Run: build/bin/database_bench
#include <benchmark/benchmark.h>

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

}  // namespace
