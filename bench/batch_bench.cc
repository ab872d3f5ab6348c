// Batch throughput (issue 16): the §7 study's matrix (29 cases, each a
// trim and a 17 s flight at 60 Hz with 20 Hz output) through run_batch,
// cases per second against --jobs. The database is loaded once per
// run_batch (per process in the app). Run: build/bin/batch_bench
#include <benchmark/benchmark.h>

#include <filesystem>

#include "f111/batch/batch_run.h"
#include "f111/batch/matrix.h"
#include "f111/common/data_path.h"

namespace {

void BM_StudyMatrix(benchmark::State& state) {
  const f111::Matrix matrix =
      f111::load_matrix(f111::default_data_dir() / "studies" / "velocity_bleed_off.json");
  const std::vector<f111::BatchCase> cases = f111::expand_cases(matrix);
  f111::BatchOptions options;
  options.out_dir = std::filesystem::temp_directory_path() / "f111sim_batch_bench";
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(f111::run_batch(matrix, cases, options));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases.size()));
  state.counters["cases_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * cases.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StudyMatrix)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
