#include "leeway/sim/run_scenario.hpp"

#include <cmath>
#include <vector>

#include "leeway/sim/simulator.hpp"

namespace leeway::sim {

namespace {

// The referee on the shore, judging every control instant (the instants the boat's actions can
// change at), whatever the record period. The instant that finishes the task ends the run: the
// observers at the record period that did not see it are shown it, so the recording and the
// trajectory end on it.
class RefereeObserver final : public Observer {
 public:
  // `recorders` are shown the finishing instant when the run stops on it (stop_when_done).
  RefereeObserver(const mission::Mission& m, std::vector<Observer*> recorders, const MetricsAccumulator& metrics)
      : referee_(m), recorders_(m.stop_when_done ? std::move(recorders) : std::vector<Observer*>{}), metrics_(metrics) {
    for (const Observer* o : recorders_) forces_ = forces_ || o->needs_forces();
  }
  void on_step(const StepView& s) override {
    const bool was_done = referee_.done();
    referee_.add(s.observation);
    // The recorders were notified before this observer when the instant is on their grid.
    if (!was_done && referee_.done() && (metrics_.rows() == 0 || metrics_.last().t_s != s.t_s))
      for (Observer* o : recorders_) o->on_step(s);
  }
  // The instant that finishes the task may be a row the recording needs forces for.
  bool needs_forces() const override { return forces_; }
  mission::Score score() const { return referee_.score(); }
  bool done() const { return referee_.done(); }

 private:
  mission::Referee referee_;
  std::vector<Observer*> recorders_;
  const MetricsAccumulator& metrics_;
  bool forces_ = false;
};

}  // namespace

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
  RefereeObserver referee(sc.mission, std::move(recorders), metrics);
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
    if (judged && sc.mission.stop_when_done && referee.done()) break;
    if (progress && k % 32 == 0) progress->tell(sim->time() - t0, total);
  }
  if (progress && !r.interrupted) progress->tell(total, total);
  r.recording = recorder.take();
  r.rows = metrics.rows();
  r.metrics = metrics.result();
  r.final_observation = sim->observation();
  // An interrupted run, or one whose task is done, ends at its last recorded row (the instant
  // that finished the task): the summary's final state is the trajectory's last line.
  const bool finished_task = judged && sc.mission.stop_when_done && referee.done();
  if ((r.interrupted || finished_task) && r.rows > 0) r.final_observation = metrics.last();
  r.failed = sim->status() == Status::kFailed;
  r.failure_time_s = sim->failure_time();
  r.failure = sim->failure();
  r.score = referee.score();
  return r;
}

}  // namespace leeway::sim
