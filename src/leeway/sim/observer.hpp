#pragma once
// Anything that wants to see a run as it goes (the recorder, a user's logger, a live stream):
// the simulator calls it at its period with the step's time, state, observation, command and
// forces, and knows nothing else of it.

#include <span>

#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/observation.hpp"

namespace leeway::sim {

// One instant of a run, valid during the call only.
struct StepView {
  double t_s;                             // time (s)
  std::span<const double> state;          // the boat's state, in the order of state_fields
  std::span<const boat::StateField> state_fields;
  const boat::Observation& observation;   // what the sensors report at t_s
  const boat::Command& command;           // the setpoints in force from t_s on
  const boat::ForceBreakdown* forces;     // the forces at t_s under that command; null unless
                                          // the observer asks for them (needs_forces)
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Called at every multiple of the observer's period, at the run's last step, and at the last
  // sound step of a run that goes bad (once per instant).
  virtual void on_step(const StepView& step) = 0;
  // Whether on_step wants StepView::forces (computing them costs about one derivative).
  virtual bool needs_forces() const { return true; }
};

}  // namespace leeway::sim
