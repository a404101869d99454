#include "leeway/sim/run_scenario.hpp"

#include <cmath>

#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

namespace {

// The referee on the shore, watching the rows the recording keeps.
class RefereeObserver final : public Observer {
 public:
  explicit RefereeObserver(const mission::Mission& m) : referee_(m) {}
  void on_step(const StepView& s) override { referee_.add(s.observation); }
  bool needs_forces() const override { return false; }
  mission::Score score() const { return referee_.score(); }
  bool done() const { return referee_.done(); }

 private:
  mission::Referee referee_;
};

}  // namespace

ScenarioResult run_scenario(const Scenario& sc, Observer* also, const Progress* progress, bool keep_recording) {
  const auto sim = make_simulator(sc);
  const auto rows = static_cast<std::size_t>(std::lround(sc.run.duration_s / sc.run.record_dt_s)) + 2;
  Recorder recorder(sc.record_forces, keep_recording ? rows : 0);
  MetricsAccumulator metrics(sc.metrics_from_s);
  if (keep_recording) sim->add_observer(recorder, sc.run.record_dt_s);
  sim->add_observer(metrics, sc.run.record_dt_s);
  if (also) sim->add_observer(*also, sc.run.record_dt_s);
  RefereeObserver referee(sc.mission);
  const bool judged = sc.mission.task != mission::Task::kNone;
  if (judged) sim->add_observer(referee, sc.run.record_dt_s);
  ScenarioResult r;
  // Control period by control period (the steps run() takes), asking between them whether to stop.
  const double t0 = sim->time(), total = sim->end_time() - t0;
  for (long k = 0; !sim->done(); ++k) {
    if (progress && progress->stop_requested()) {
      r.interrupted = true;
      break;
    }
    sim->step();
    // A task done ends the run on the row that finished it (the referee has just seen it).
    if (judged && sc.mission.stop_when_done && referee.done()) break;
    if (progress && k % 32 == 0) progress->tell(sim->time() - t0, total);
  }
  if (progress && !r.interrupted) progress->tell(total, total);
  r.recording = recorder.take();
  r.rows = metrics.rows();
  r.metrics = metrics.result();
  r.final_observation = sim->observation();
  // An interrupted run ends at its last recorded row: the summary's final state is the
  // trajectory's last line.
  if (r.interrupted && r.rows > 0) r.final_observation = metrics.last();
  r.failed = sim->status() == Status::kFailed;
  r.failure_time_s = sim->failure_time();
  r.failure = sim->failure();
  r.score = referee.score();
  return r;
}

}  // namespace leeway::sim
