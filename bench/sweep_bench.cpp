// Throughput of sweeps (docs/performance.md, "Every core"): the fixed cost of one combination
// (loading its scenario) and runs per second of the Table 2 scenario on 1 and 2 threads.
// The Monte-Carlo target (10 000 runs of 200 s in under 60 s on 2 cores) is 12 ms per run and
// core at most: BM_SweepRuns/200 with 2 jobs reports the rate it reaches.

#include <benchmark/benchmark.h>

#include <string>

#include "leeway/io/scenario_loader.hpp"
#include "leeway/study/sweep.hpp"

namespace {

using namespace leeway;

// One combination's load: the scenario text parsed with its overrides and validated, the boat's
// foil tables included (parsed once per process since the embedded ones cannot change).
void BM_LoadScenario(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    auto sc = io::load_scenario("course_control", {"run.seed=" + std::to_string(seed++)});
    benchmark::DoNotOptimize(sc);
  }
}
BENCHMARK(BM_LoadScenario)->Unit(benchmark::kMicrosecond);

// A sweep of 8 seeds of the Table 2 scenario, run.duration_s = range(0) s, on range(1) jobs;
// items are runs.
void BM_SweepRuns(benchmark::State& state) {
  const std::vector<std::string> base = {"run.duration_s=" + std::to_string(state.range(0)), "run.metrics_from_s=0"};
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1:8:1")};
  study::SweepOptions options;
  options.jobs = static_cast<unsigned>(state.range(1));
  std::size_t runs = 0;
  for (auto _ : state)
    runs += study::stream_sweep("course_control", base, axes, options, [](study::SweepRun&& r) {
              benchmark::DoNotOptimize(r);
            }).finished;
  state.SetItemsProcessed(static_cast<std::int64_t>(runs));
}
BENCHMARK(BM_SweepRuns)->Args({2, 1})->Args({2, 2})->Args({200, 1})->Args({200, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
