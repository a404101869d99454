// Throughput of sim::BatchSimulator in C++ (issue 11's batch targets: N = 1024 boats, 1 M
// boat-steps/s for paper 1's 4-DOF boat in gusts, 4 M for paper 2's 3-DOF boat), the same work
// as bench/python_batch.py's batch timing without the interpreter: 200 batch steps of held
// commands from a reset, dt = control period = 0.01 s, 10 s scenarios. The rate is reported as
// items per second (one item = one boat-step). Argument: N. Mixed: each boat its own command.

#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/batch_simulator.hpp"

namespace {

using namespace leeway;

// bench/python_batch.py's GUSTY_3DOF.
constexpr const char* kGusty3Dof = R"(
[run]
duration_s = 10.0
dt_s = 0.01
control_dt_s = 0.01
record_dt_s = 0.1
[boat]
model = "melin3dof"
preset = "viel2018"
[initial]
heading_deg = 270.0
[wind]
model = "norsok"
speed_10m_mps = 6.0
from_deg = 270.0
gusts = true
[controller]
type = "open_loop"
sail_deg = 30.0
)";

constexpr int kSteps = 200;

// `mixed`: every boat under commands of its own (a policy's), not one command for all.
void run_batch(benchmark::State& state, const sim::Scenario& sc, bool mixed = false) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<sim::BatchBoat> boats(n);
  for (std::size_t k = 0; k < n; ++k) boats[k].seed = sc.seed + k;
  sim::BatchSimulator batch(sc, std::move(boats));
  std::vector<double> cmd(2 * n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    cmd[2 * k] = mixed ? 0.2 * std::sin(static_cast<double>(k)) : 0.0;
    cmd[2 * k + 1] = mixed ? 0.3 + 0.4 * std::abs(std::cos(static_cast<double>(k))) : 0.5;
  }
  for (auto _ : state) {
    batch.reset();
    for (int i = 0; i < kSteps; ++i) batch.step(cmd);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(n) * kSteps);
}

void BM_Batch4Dof(benchmark::State& state) {
  run_batch(state, io::load_scenario("course_control", {"run.duration_s=10.0", "run.control_dt_s=0.01"}));
}
BENCHMARK(BM_Batch4Dof)->Arg(16)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_Batch3Dof(benchmark::State& state) { run_batch(state, io::parse_scenario(kGusty3Dof, "gusty_3dof")); }
BENCHMARK(BM_Batch3Dof)->Arg(16)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_Batch3DofMixed(benchmark::State& state) { run_batch(state, io::parse_scenario(kGusty3Dof, "gusty_3dof"), true); }
BENCHMARK(BM_Batch3DofMixed)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
