#include "leeway/sim/run_scenario.hpp"

#include <cmath>

#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

ScenarioResult run_scenario(const Scenario& sc, Observer* also) {
  const auto sim = make_simulator(sc);
  const auto rows = static_cast<std::size_t>(std::lround(sc.run.duration_s / sc.run.record_dt_s)) + 2;
  Recorder recorder(sc.record_forces, rows);
  sim->add_observer(recorder, sc.run.record_dt_s);
  if (also) sim->add_observer(*also, sc.run.record_dt_s);
  sim->run();
  ScenarioResult r;
  r.recording = recorder.take();
  r.final_observation = sim->observation();
  r.failed = sim->status() == Status::kFailed;
  r.failure_time_s = sim->failure_time();
  r.failure = sim->failure();
  return r;
}

}  // namespace leeway::sim
