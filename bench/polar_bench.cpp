// leeway polar's cost: one point (a trim search of about 29 settled time simulations) and the
// issue's whole polar (5 wind speeds x 31 angles) on every core. Target: the whole polar under a
// minute on the 2-core build machine (docs/performance.md, "leeway polar").
#include <benchmark/benchmark.h>

#include "leeway/io/scenario_loader.hpp"
#include "leeway/study/polar.hpp"

namespace {

const leeway::sim::Scenario& scenario() {
  static const leeway::sim::Scenario sc = leeway::io::load_scenario("fresh_breeze_dsyhs");
  return sc;
}

void BM_PolarPointBeamReach12kn(benchmark::State& state) {
  const leeway::study::PolarSettings s;
  for (auto _ : state) benchmark::DoNotOptimize(leeway::study::polar_point(scenario(), 12.0, 90.0, s));
}
BENCHMARK(BM_PolarPointBeamReach12kn)->Unit(benchmark::kMillisecond);

void BM_PolarIssue13Grid(benchmark::State& state) {
  leeway::study::PolarSettings s;  // 4, 6, 8, 12, 16 kn x 30..180 deg step 5, one thread per core
  for (auto _ : state) benchmark::DoNotOptimize(leeway::study::compute_polar(scenario(), s));
}
BENCHMARK(BM_PolarIssue13Grid)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
