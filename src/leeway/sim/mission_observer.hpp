#pragma once
// The referee on the shore as an observer of a run: it judges every control instant (the instants
// the boat's actions can change at), whatever the record period, and says when the run should end
// on the instant that finished the task (mission.stop_when_done). `leeway run` (run_scenario) and
// Python's Simulator.run() end their runs through it, so both give the same trajectory.

#include <functional>
#include <optional>
#include <vector>

#include "leeway/mission/referee.hpp"
#include "leeway/sim/observer.hpp"

namespace leeway::sim {

class MissionObserver final : public Observer {
 public:
  // `recorders`: the record-period observers, shown the finishing instant when the run stops on
  // it and their grid missed it; `last_recorded_t`: the time of their last row (none yet: nullopt).
  MissionObserver(const mission::Mission& m, std::vector<Observer*> recorders,
                  std::function<std::optional<double>()> last_recorded_t);
  // Add it at the control period, after the recorders (they are then notified first).
  void on_step(const StepView& s) override;
  // The instant that finishes the task may be a row the recording needs forces for.
  bool needs_forces() const override { return forces_; }
  mission::Score score() const { return referee_.score(); }
  bool done() const { return referee_.done(); }
  // The task is done and the mission ends the run then: step no further.
  bool stops_the_run() const { return stop_when_done_ && referee_.done(); }

 private:
  mission::Referee referee_;
  bool stop_when_done_;
  std::vector<Observer*> recorders_;
  std::function<std::optional<double>()> last_recorded_t_;
  bool forces_ = false;
};

}  // namespace leeway::sim
