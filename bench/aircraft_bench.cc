// Full-model speed: derivative evaluations per second and 60 Hz RK4 steps
// per second (simulated seconds per wall second = steps per second / 60),
// and the time of one trim. Run: build/bin/aircraft_bench
#include <benchmark/benchmark.h>

#include <memory>

#include "f111/aircraft/aircraft.h"
#include "f111/common/data_path.h"
#include "f111/trim/trim.h"

namespace {

struct Fixture {
  std::shared_ptr<const f111::AircraftDatabase> database;
  std::unique_ptr<f111::AircraftModel> model;
  f111::TrimSummary trim;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture out;
    out.database = std::make_shared<const f111::AircraftDatabase>(
        f111::AircraftDatabase::load(f111::default_data_dir() / "database", "windtunnel"));
    f111::AircraftConfig config;
    config.sweep_deg = 26.0;
    out.model = std::make_unique<f111::AircraftModel>(out.database, config);
    // Mach 0.7 at 5000 ft: high enough that the 20 s of rolls and pulls
    // below never reach the ground (from 400 ft they can).
    f111::TrimCondition condition;
    condition.mass_kg = 30000.0;
    condition.mach = 0.7;
    condition.altitude_ft = 5000.0;
    out.trim = f111::trim(*out.model, condition);
    return out;
  }();
  return f;
}

// A manoeuvring state so that look-ups move between cells.
f111::PilotInputs manoeuvring_inputs(int step) {
  f111::PilotInputs u = fixture().trim.inputs;
  u.stick_lon = -0.1 * ((step / 120) % 2);
  u.stick_lat = 0.3 * (((step / 90) % 3) - 1);
  return u;
}

void BM_Derivative(benchmark::State& state) {
  const Fixture& f = fixture();
  f111::AircraftScratch scratch;
  f111::AircraftDerivative d;
  f111::AircraftState x = f.trim.state;
  for (auto _ : state) {
    f111::evaluate(*f.model, x, f.trim.inputs, scratch, d);
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Derivative);

void BM_Rk4Step60Hz(benchmark::State& state) {
  const Fixture& f = fixture();
  f111::AircraftScratch scratch;
  f111::AircraftState x = f.trim.state;
  int step = 0;
  for (auto _ : state) {
    x = f111::rk4_step(*f.model, x, manoeuvring_inputs(step), 1.0 / 60.0, scratch);
    if (++step == 1200) {  // 20 s of flight, then start again
      x = f.trim.state;
      step = 0;
    }
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / 60.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Rk4Step60Hz);

void BM_Trim(benchmark::State& state) {
  const Fixture& f = fixture();
  f111::TrimCondition condition;
  condition.mass_kg = 30000.0;
  condition.mach = 0.7;
  condition.altitude_ft = 400.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::trim(*f.model, condition));
  }
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMillisecond);

}  // namespace
