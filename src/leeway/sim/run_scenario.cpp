#include "leeway/sim/run_scenario.hpp"

#include <cmath>
#include <vector>

#include "leeway/sim/mission_observer.hpp"
#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

ScenarioResult run_scenario(const Scenario& sc, Observer* also, const Progress* progress, bool keep_recording) {
  const auto sim = make_simulator(sc);
  const auto rows = static_cast<std::size_t>(std::lround(sc.run.duration_s / sc.run.record_dt_s)) + 2;
  Recorder recorder(sc.record_forces, keep_recording ? rows : 0);
  MetricsAccumulator metrics(sc.metrics_from_s);
  // The observers at the record period; the referee shows them the instant that ends a task.
  std::vector<Observer*> recorders;
  if (keep_recording) recorders.push_back(&recorder);
  recorders.push_back(&metrics);
  if (also) recorders.push_back(also);
  for (Observer* o : recorders) sim->add_observer(*o, sc.run.record_dt_s);
  MissionObserver referee(sc.mission, std::move(recorders), [&metrics]() -> std::optional<double> {
    if (metrics.rows() == 0) return std::nullopt;
    return metrics.last().t_s;
  });
  const bool judged = sc.mission.task != mission::Task::kNone;
  if (judged) sim->add_observer(referee, sc.run.control_dt_s);
  ScenarioResult r;
  // Control period by control period (the steps run() takes), asking between them whether to stop.
  const double t0 = sim->time(), total = sim->end_time() - t0;
  for (long k = 0; !sim->done(); ++k) {
    if (progress && progress->stop_requested()) {
      r.interrupted = true;
      break;
    }
    sim->step();
    // A task done ends the run on the instant that finished it (the referee has just seen it).
    if (judged && referee.stops_the_run()) break;
    if (progress && k % 32 == 0) progress->tell(sim->time() - t0, total);
  }
  if (progress && !r.interrupted) progress->tell(total, total);
  r.recording = recorder.take();
  r.rows = metrics.rows();
  r.metrics = metrics.result();
  r.final_observation = sim->observation();
  // An interrupted run, or one whose task is done, ends at its last recorded row (the instant
  // that finished the task): the summary's final state is the trajectory's last line.
  const bool finished_task = judged && referee.stops_the_run();
  if ((r.interrupted || finished_task) && r.rows > 0) r.final_observation = metrics.last();
  r.failed = sim->status() == Status::kFailed;
  r.failure_time_s = sim->failure_time();
  r.failure = sim->failure();
  r.score = referee.score();
  return r;
}

}  // namespace leeway::sim
