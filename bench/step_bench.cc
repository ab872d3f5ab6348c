// The in-loop step with controllers and manoeuvre (issue 16): a manoeuvre
// generator's step, rk4_step and the evaluation after the step that the
// next step's controllers read, as the flight loop does, over the
// Appendix E manoeuvres (3 g level turn, altitude change with turn), with
// heap allocations counted inside the timed loop.
// BM_FlightStep… times f111::Flight::step itself over the same flight as
// fly() sequences it (the loop's own checks, the manoeuvre's and controllers'
// decisions, RK4 and the evaluation after the step), with no observer.
// Run: build/bin/step_bench
#include <benchmark/benchmark.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "f111/aircraft/aircraft.h"
#include "f111/common/data_path.h"
#include "f111/common/units.h"
#include "f111/control/controller_gains.h"
#include "f111/manoeuvre/specs.h"
#include "f111/scenario/scenario.h"
#include "f111/sim/flight.h"
#include "f111/trim/trim.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Counting replacements for the global allocation functions (this
// executable only), so that the benchmark can show allocations per step
// (as tests/database/table_test.cc counts them). GCC cannot see that these
// replacements pair malloc with free.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t /*size*/) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

struct Fixture {
  f111::Scenario scenario;
  std::shared_ptr<const f111::AircraftDatabase> database;
  std::shared_ptr<const f111::AircraftModel> model;
  f111::TrimSummary trim;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture out;
    out.scenario = f111::load_scenario(f111::default_data_dir() / "scenarios" / "appendix_e.json");
    out.database = std::make_shared<const f111::AircraftDatabase>(f111::AircraftDatabase::load(
        f111::default_data_dir() / "database", out.scenario.aircraft.database));
    f111::AircraftConfig config;
    config.sweep_deg = out.scenario.aircraft.sweep_deg;
    config.weapons_drag_index = out.scenario.aircraft.drag_index;
    out.model = std::make_shared<const f111::AircraftModel>(out.database, config);
    f111::TrimCondition condition;
    condition.mass_kg = out.scenario.aircraft.mass_kg;
    condition.altitude_ft = out.scenario.trim.altitude_ft;
    condition.mach = out.scenario.trim.mach;
    condition.tas_mps = out.scenario.trim.tas_mps;
    out.trim = f111::trim(*out.model, condition);
    return out;
  }();
  return f;
}

// How the step's first RK4 stage is evaluated.
enum class FirstStage {
  kReused,  // from the evaluation after the previous step, as f111::Flight does
  kFull     // a full model evaluation (the loop before issue 16's change)
};

// One manoeuvre flown from a state, step by step, as the loop flies it.
class ManoeuvreRun {
 public:
  ManoeuvreRun(const Fixture& f, std::size_t index, const f111::AircraftState& start,
               const f111::PilotInputs& inputs, FirstStage first_stage)
      : f_(f),
        first_stage_(first_stage),
        manoeuvre_(f111::make_manoeuvre(f.scenario.manoeuvres[index])),
        state_(start),
        inputs_(inputs) {
    f111::evaluate(*f.model, state_, inputs_, scratch_, derivative_);
    const f111::AircraftOutputs& o = derivative_.outputs;
    const f111::ControllerGains gains = f111::schedule_controller_gains(
        f.scenario.aircraft.sweep_deg, o.mach, f111::m_to_ft(state_.airframe.altitude_m),
        o.dynamic_pressure_Pa);
    manoeuvre_->start(f111::ManoeuvreStart{*f.model, state_, derivative_, inputs_, gains, kDt});
    steps_ = std::lround(manoeuvre_->duration_s() / kDt) - 1;
  }

  bool done() const { return k_ >= steps_; }

  void step() {
    const f111::ManoeuvreContext context{*f_.model, state_, derivative_,
                                         static_cast<double>(k_) * kDt, kDt};
    inputs_ = manoeuvre_->step(context).inputs;
    state_ = first_stage_ == FirstStage::kReused
                 ? f111::rk4_step(*f_.model, state_, inputs_, kDt, scratch_, derivative_.outputs)
                 : f111::rk4_step(*f_.model, state_, inputs_, kDt, scratch_);
    f111::evaluate(*f_.model, state_, inputs_, scratch_, derivative_);
    ++k_;
  }

  const f111::AircraftState& state() const { return state_; }
  const f111::PilotInputs& inputs() const { return inputs_; }

  static constexpr double kDt = 1.0 / 60.0;

 private:
  const Fixture& f_;
  FirstStage first_stage_;
  std::unique_ptr<f111::Manoeuvre> manoeuvre_;
  f111::AircraftState state_;
  f111::PilotInputs inputs_;
  f111::AircraftScratch scratch_;
  f111::AircraftDerivative derivative_;
  long steps_ = 0;
  long k_ = 0;
};

// One timed step of `run`, its heap allocations added to `allocations`.
template <class Run>
void counted_step(Run& run, long& allocations) {
  const long before = g_allocations.load(std::memory_order_relaxed);
  run.step();
  allocations += g_allocations.load(std::memory_order_relaxed) - before;
  benchmark::DoNotOptimize(run.state());
}

void set_allocation_counter(benchmark::State& state, long allocations) {
  state.SetItemsProcessed(state.iterations());
  state.counters["allocs_per_step"] =
      static_cast<double>(allocations) / static_cast<double>(state.iterations());
}

void step_manoeuvre(benchmark::State& state, std::size_t index, FirstStage first_stage) {
  const Fixture& f = fixture();
  // Manoeuvre 2 starts where manoeuvre 1 ends, as in the run.
  f111::AircraftState start = f.trim.state;
  f111::PilotInputs inputs = f.trim.inputs;
  if (index == 1) {
    ManoeuvreRun first(f, 0, start, inputs, first_stage);
    while (!first.done()) first.step();
    start = first.state();
    inputs = first.inputs();
  }
  auto run = std::make_unique<ManoeuvreRun>(f, index, start, inputs, first_stage);
  long allocations = 0;
  for (auto _ : state) {
    if (run->done()) {
      state.PauseTiming();
      run = std::make_unique<ManoeuvreRun>(f, index, start, inputs, first_stage);
      state.ResumeTiming();
    }
    counted_step(*run, allocations);
  }
  set_allocation_counter(state, allocations);
  state.counters["realtime_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * ManoeuvreRun::kDt, benchmark::Counter::kIsRate);
}

void BM_StepLevelTurn(benchmark::State& state) { step_manoeuvre(state, 0, FirstStage::kReused); }
BENCHMARK(BM_StepLevelTurn)->Unit(benchmark::kMicrosecond);

void BM_StepAltitudeChangeTurn(benchmark::State& state) {
  step_manoeuvre(state, 1, FirstStage::kReused);
}
BENCHMARK(BM_StepAltitudeChangeTurn)->Unit(benchmark::kMicrosecond);

// The same with a full first stage: the before of the reuse, in one run.
void BM_StepLevelTurnFullFirstStage(benchmark::State& state) {
  step_manoeuvre(state, 0, FirstStage::kFull);
}
BENCHMARK(BM_StepLevelTurnFullFirstStage)->Unit(benchmark::kMicrosecond);

void BM_StepAltitudeChangeTurnFullFirstStage(benchmark::State& state) {
  step_manoeuvre(state, 1, FirstStage::kFull);
}
BENCHMARK(BM_StepAltitudeChangeTurnFullFirstStage)->Unit(benchmark::kMicrosecond);

// f111::Flight flying the Appendix E manoeuvres in turn, as fly() does.
class FlightRun {
 public:
  explicit FlightRun(const Fixture& f) : f_(f), flight_(f.model, f.trim, options()) { next(); }

  bool done() const { return finished_; }
  // Between manoeuvres: the next one must be commanded (not timed).
  bool manoeuvre_ended() const { return flight_.done(); }

  void step() { flight_.step(); }

  // Commands the next manoeuvre, or marks the run finished.
  void next() {
    if (manoeuvre_ == f_.scenario.manoeuvres.size() ||
        flight_.status() != f111::FlightStatus::kFlying) {
      finished_ = true;
      return;
    }
    flight_.command(f_.scenario.manoeuvres[manoeuvre_++], /*bumpless=*/false);
  }

  const f111::AircraftState& state() const { return flight_.state(); }

 private:
  static f111::FlightOptions options() {
    // Appendix E as the app flies it (the report's held controls).
    f111::FlightOptions o = f111::report_flight_options();
    o.output_rate_hz = 1.0;
    return o;
  }

  const Fixture& f_;
  f111::Flight flight_;
  std::size_t manoeuvre_ = 0;
  bool finished_ = false;
};

void BM_FlightStepAppendixE(benchmark::State& state) {
  const Fixture& f = fixture();
  auto run = std::make_unique<FlightRun>(f);
  long allocations = 0;
  for (auto _ : state) {
    if (run->manoeuvre_ended()) {
      state.PauseTiming();
      run->next();
      if (run->done()) run = std::make_unique<FlightRun>(f);
      state.ResumeTiming();
    }
    counted_step(*run, allocations);
  }
  // A manoeuvre's end (its record, the holds) allocates once per manoeuvre,
  // not per step: the counter shows that share.
  set_allocation_counter(state, allocations);
}
BENCHMARK(BM_FlightStepAppendixE)->Unit(benchmark::kMicrosecond);

}  // namespace
