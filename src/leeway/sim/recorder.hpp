#pragma once
// What a run records, and the observer that records it: one row per recorded step, the
// observation and the command in force, and optionally the forces part by part.

#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/sim/observer.hpp"

namespace leeway::sim {

// One recorded step.
struct Record {
  boat::Observation obs;  // what the sensors reported then
  boat::Command command;  // the setpoints in force then
};

// A run's rows in time order; forces[i] belongs to rows[i] when forces were recorded.
struct Recording {
  std::vector<Record> rows;
  std::vector<boat::ForceBreakdown> forces;  // empty unless recorded
};

// Keeps every step it is shown.
class Recorder final : public Observer {
 public:
  explicit Recorder(bool with_forces = false, std::size_t expected_rows = 0) : with_forces_(with_forces) {
    recording_.rows.reserve(expected_rows);
    if (with_forces_) recording_.forces.reserve(expected_rows);
  }
  void on_step(const StepView& s) override {
    recording_.rows.push_back({s.observation, s.command});
    if (with_forces_ && s.forces) recording_.forces.push_back(*s.forces);
  }
  bool needs_forces() const override { return with_forces_; }
  const Recording& recording() const { return recording_; }
  Recording take() { return std::move(recording_); }

 private:
  bool with_forces_;
  Recording recording_;
};

}  // namespace leeway::sim
