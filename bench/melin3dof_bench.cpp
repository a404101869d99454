// Speed of the 3-DOF boat of paper 2 (issue 10): one RK4 step (target 0.15 us) and the whole
// 200 s open-loop run that bench/compare_peer.sh also times in Python.

#include <sstream>

#include <benchmark/benchmark.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace {

using namespace leeway;
namespace m3 = boat::melin3dof;

const m3::Model& model() {
  static const m3::Model m(io::load_boat_preset("viel2018", "melin3dof").get<m3::Params>());
  return m;
}

// One RK4 step in paper 2's steady wind (10 m/s from 270 deg), under a held command.
void BM_Melin3DofRk4Step(benchmark::State& state) {
  const auto& m = model();
  env::ScriptedWindParams w;
  w.speed_mean = 10.0;
  w.from_mean_rad = core::deg2rad(270.0);
  const env::Environment env(w, {}, 200.0, m3::wind_heights(m), 1);
  const boat::Command c{0.0, core::deg2rad(45.0)};
  const auto rhs = [&](double t, const m3::State& x) { return m3::deriv(m, x, c, env, t); };
  const m3::State x0{0.0, 0.0, 0.3, 1.0, 0.05, 0.01};
  long k = 0;
  for (auto _ : state) {
    const double t = 0.01 * static_cast<double>(k++ % 20000);
    benchmark::DoNotOptimize(sim::rk4_step(rhs, t, x0, 0.01));
  }
}
BENCHMARK(BM_Melin3DofRk4Step);

// bench/peer_open_loop.toml as `leeway run` runs it, trajectory.csv into memory.
void BM_PeerOpenLoopRun200s(benchmark::State& state) {
  for (auto _ : state) {
    const sim::Scenario sc = io::load_scenario(LEEWAY_SOURCE_DIR "/bench/peer_open_loop.toml");
    std::ostringstream csv;
    io::TrajectoryCsvWriter writer(csv, false);
    auto r = sim::run_scenario(sc, &writer);
    writer.finish();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PeerOpenLoopRun200s)->Unit(benchmark::kMillisecond);

}  // namespace
