#include "leeway/sim/mission_observer.hpp"

#include <utility>

namespace leeway::sim {

MissionObserver::MissionObserver(const mission::Mission& m, std::vector<Observer*> recorders,
                                 std::function<std::optional<double>()> last_recorded_t)
    : referee_(m),
      stop_when_done_(m.stop_when_done),
      recorders_(m.stop_when_done ? std::move(recorders) : std::vector<Observer*>{}),
      last_recorded_t_(std::move(last_recorded_t)) {
  for (const Observer* o : recorders_) forces_ = forces_ || o->needs_forces();
}

void MissionObserver::on_step(const StepView& s) {
  const bool was_done = referee_.done();
  referee_.add(s.observation);
  if (was_done || !referee_.done()) return;
  // The recorders were notified before this observer when the instant is on their grid.
  const std::optional<double> last = last_recorded_t_ ? last_recorded_t_() : std::nullopt;
  if (!last || *last != s.t_s)
    for (Observer* o : recorders_) o->on_step(s);
}

}  // namespace leeway::sim
