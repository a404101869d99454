#pragma once
// What a run records: one row per recorded step, the observation and the command in force.

#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"

namespace leeway::sim {

struct Record {
  boat::Observation obs;
  boat::Command command;
};

struct Recording {
  std::vector<Record> rows;
};

}  // namespace leeway::sim
