#pragma once
// What a run records: one row per recorded step, the observation and the command in force.

#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"

namespace leeway::sim {

// One recorded step.
struct Record {
  boat::Observation obs;  // what the sensors reported then
  boat::Command command;  // the setpoints in force then
};

// A run's rows in time order.
struct Recording {
  std::vector<Record> rows;
};

}  // namespace leeway::sim
