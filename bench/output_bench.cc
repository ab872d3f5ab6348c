// Sample output (issue 16): one sample formatted into the recorder's
// buffers (all.csv and the five §6.2 subsets, each field formatted once),
// written to files as the recorder flushes them, and one value formatted.
// Run: build/bin/output_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "f111/io/flight_recorder.h"

namespace {

// A sample with realistic magnitudes and digits (no round numbers).
f111::Sample sample(int k) {
  f111::Sample s;
  s.time_s = k / 60.0;
  s.manoeuvre = 1;
  f111::AirframeState& a = s.state.airframe;
  a.tas_mps = 237.41 + 0.013 * k;
  a.alpha_rad = 0.0612 + 1e-5 * k;
  a.beta_rad = -1.3e-4;
  a.gammaw_rad = 0.0123;
  a.theta_rad = 0.0735;
  a.phi_rad = 1.047;
  a.psi_rad = 0.51 + 1e-3 * k;
  a.psiw_rad = 0.52 + 1e-3 * k;
  a.p_radps = 0.0021;
  a.q_radps = 0.087;
  a.r_radps = 0.151;
  a.xe_m = 1234.567 + 3.9 * k;
  a.ye_m = -85.25 + 0.7 * k;
  a.altitude_m = 121.92 + 0.01 * k;
  a.mass_kg = 29998.73;
  s.outputs.mach = 0.7012;
  s.outputs.dynamic_pressure_Pa = 34567.8;
  s.outputs.airframe.normal_accel_g = 2.9987;
  s.inputs.throttle_lever = 11.37;
  s.inputs.stick_lon = -0.0123;
  s.references.normal_accel_g = 3.0;
  s.references.phi_rad = std::nan("");
  return s;
}

std::filesystem::path out_dir() {
  return std::filesystem::temp_directory_path() / "f111sim_output_bench";
}

// Formatting into the buffers only (flushing never due).
void BM_FormatSample(benchmark::State& state) {
  f111::FlightRecorder recorder(out_dir(), {1u << 30, std::chrono::hours(24)});
  const f111::Sample s = sample(7);
  int rows = 0;
  for (auto _ : state) {
    recorder.write(s);
    if (++rows == 4096) {  // keep the buffers cache-sized
      state.PauseTiming();
      recorder.flush();
      rows = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatSample)->Unit(benchmark::kMicrosecond);

// Formatting and writing, with the recorder's default flushing.
void BM_WriteSample(benchmark::State& state) {
  f111::FlightRecorder recorder(out_dir());
  int k = 0;
  for (auto _ : state) {
    recorder.write(sample(k++ % 1000));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WriteSample)->Unit(benchmark::kMicrosecond);

void BM_FormatValue(benchmark::State& state) {
  std::string out;
  double v = 237.4123456789;
  for (auto _ : state) {
    out.clear();
    f111::append_value(out, v);
    v += 0.0137;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FormatValue);

}  // namespace
