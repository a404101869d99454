// Speed of the 4-DOF boat: the derivative, one RK4 step with gusts, and a whole 200 s run.
// Targets (docs/performance.md): an RK4 step with gusts in at most 1 us; the simulator adds
// little to its steps.

#include <benchmark/benchmark.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"

#include <sstream>

#include "leeway/control/sail_trim.hpp"
#include "leeway/io/trajectory_csv.hpp"

namespace {

using namespace leeway;

const boat::wille4dof::Model& model() {
  static const boat::wille4dof::Model m(
      io::load_boat_preset("wille2017").get<boat::wille4dof::Params>());
  return m;
}

// NORSOK gusts; with `wandering` also the direction fluctuation of eq 43.
env::Environment gusty_wind(double duration, bool wandering = false) {
  env::NorsokWindParams w;
  w.U_m10 = 5.0;
  w.from_rad = core::deg2rad(310.0);
  w.direction_noise = wandering ? core::deg2rad(0.5) : 0.0;
  return env::Environment(w, {}, duration, boat::wille4dof::wind_heights(model()), 1);
}

const boat::wille4dof::State kSailing{0, 0, 0.1, 0.05, 2.7, 0.12, 0.01, 0.005, 0.02, -0.2};

void BM_Deriv(benchmark::State& state) {
  const auto& m = model();
  const env::EnvSample e{core::polar_toward(4.5, core::deg2rad(130.0)), {0.0, 0.0}};
  boat::wille4dof::State s = kSailing;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    auto d = boat::wille4dof::deriv(m, s, {0.02, -0.2}, e);
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_Deriv);

// One RK4 step in gusts (state.range(0) = 1 adds the wandering direction).
void BM_Rk4StepWithGusts(benchmark::State& state) {
  const auto& m = model();
  const auto env = gusty_wind(200.0, state.range(0) != 0);
  const boat::Command c{0.02, -0.2};
  const auto rhs = [&](double t, const boat::wille4dof::State& x) {
    return boat::wille4dof::deriv(m, x, c, env, t);  // as the simulation integrates
  };
  boat::wille4dof::State s = kSailing;
  long k = 0;
  for (auto _ : state) {
    const double t = 0.01 * static_cast<double>(k++ % 20000);
    s = sim::rk4_step(rhs, t, kSailing, 0.01);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Rk4StepWithGusts)->Arg(0)->Arg(1);

// A full default run: scenario loading, gust synthesis, 20000 RK4 steps, recording.
void BM_Run200s(benchmark::State& state) {
  const sim::Scenario sc = io::load_scenario(io::kDefaultScenario);
  for (auto _ : state) {
    auto r = sim::run_scenario(sc);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Run200s)->Unit(benchmark::kMillisecond);

// The stepping simulator driven from outside: one step(command) per control period (one RK4
// step in the default scenario, whose control period is dt), no observers, steady wind. Compare
// with BM_Rk4StepWithGusts/0 for the cost of the loop around the physics.
void BM_SimulatorStepCommand(benchmark::State& state) {
  sim::Scenario sc = io::load_scenario(io::kDefaultScenario);
  sc.run.duration_s = 1e5;  // room for every iteration
  env::NorsokWindParams steady;  // no gust synthesis over that span: gusts are measured above
  steady.gusts = false;
  steady.from_rad = core::deg2rad(310.0);
  sc.wind = steady;
  const auto simulator = sim::make_simulator(sc);
  simulator->set_controller(nullptr);
  const boat::Command c{0.02, -0.2};
  for (auto _ : state) {
    if (simulator->done()) {
      state.PauseTiming();
      simulator->reset();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(simulator->step(c));
  }
}
BENCHMARK(BM_SimulatorStepCommand);

// Gust synthesis alone (1000 frequencies, 5 heights, 0.05 s grid over 200 s).
void BM_GustSynthesis200s(benchmark::State& state) {
  for (auto _ : state) {
    auto env = gusty_wind(200.0, true);
    benchmark::DoNotOptimize(env);
  }
}
BENCHMARK(BM_GustSynthesis200s)->Unit(benchmark::kMillisecond);

}  // namespace

// ---- Issue 10, part 1: the cost of one run ------------------------------------------------------
namespace {

// 20 000 RK4 steps alone, with gusts, the stepping of the default 200 s run without its
// controller, observers or CSV: the denominator of the "whole run <= 1.5 x its steps" target.
void BM_Rk4Steps20000WithGusts(benchmark::State& state) {
  const auto& m = model();
  const auto env = gusty_wind(200.0);
  const boat::Command c{0.02, -0.2};
  const auto rhs = [&](double t, const boat::wille4dof::State& x) {
    return boat::wille4dof::deriv(m, x, c, env, t);
  };
  for (auto _ : state) {
    boat::wille4dof::State s = kSailing;
    for (int k = 0; k < 20000; ++k) s = sim::rk4_step(rhs, 0.01 * k, s, 0.01);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Rk4Steps20000WithGusts)->Unit(benchmark::kMillisecond);

// The whole default course_control run as `leeway run` does it: loading the scenario, gusts,
// controller, trajectory.csv streamed at 10 Hz (into memory here, not to disk).
void BM_CourseControlRun200sWithCsv(benchmark::State& state) {
  for (auto _ : state) {
    const sim::Scenario sc = io::load_scenario(io::kDefaultScenario);
    std::ostringstream csv;
    io::TrajectoryCsvWriter writer(csv, false);
    auto r = sim::run_scenario(sc, &writer);
    writer.finish();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CourseControlRun200sWithCsv)->Unit(benchmark::kMillisecond);

// Gust synthesis of a 24-hour run (34 560 lines, 1.7 M samples, 5 heights).
void BM_GustSynthesis86400s(benchmark::State& state) {
  for (auto _ : state) {
    env::NorsokWindParams w;
    w.gust_frequencies = 34560;
    w.from_rad = core::deg2rad(310.0);
    auto env = env::Environment(w, {}, 86400.0, boat::wille4dof::wind_heights(model()), 1);
    benchmark::DoNotOptimize(env);
  }
}
BENCHMARK(BM_GustSynthesis86400s)->Unit(benchmark::kMillisecond)->Iterations(3);

// The course controller's sail trim search for one observation.
void BM_SailTrimSearch(benchmark::State& state) {
  const control::SailTrim trim(model().sail(), model().params().lambda_sat, {});
  boat::Observation obs;
  obs.apparent_wind_angle_rad = core::deg2rad(-31.0);
  obs.roll_rad = core::deg2rad(6.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(obs);
    benchmark::DoNotOptimize(trim.boom_angle(obs));
  }
}
BENCHMARK(BM_SailTrimSearch);

// One trajectory.csv row.
void BM_TrajectoryRow(benchmark::State& state) {
  std::ostringstream out;
  io::TrajectoryCsvWriter writer(out, false);
  boat::Observation o;
  o.t_s = 12.34;
  o.north_m = 123.4567;
  o.east_m = -0.34524;
  o.heading_rad = 0.01;
  o.speed_over_ground_mps = 2.40268;
  o.roll_rad = 0.108;
  o.apparent_wind_speed_mps = 6.122;
  o.apparent_wind_angle_rad = -0.52;
  o.true_wind_speed_mps = 4.34;
  const boat::Command c{0.03, -0.2};
  for (auto _ : state) {
    if (out.tellp() > (1 << 24)) {
      state.PauseTiming();
      out.str({});
      state.ResumeTiming();
    }
    writer.on_step(sim::StepView{o.t_s, {}, {}, o, c, nullptr});
    o.t_s += 0.1;
  }
}
BENCHMARK(BM_TrajectoryRow);

}  // namespace
