#pragma once
// Runs a loaded scenario: builds the boat, environment and controller it names and calls the
// simulation loop with the concrete types.

#include <string>

#include "leeway/sim/recorder.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::sim {

struct ScenarioResult {
  Recording recording;
  boat::Observation final_observation;
  bool failed = false;
  double failure_time_s = 0.0;
  std::string failure;
};

// Throws InputError for parameters the boat rejects; a run that goes bad returns failed = true.
ScenarioResult run_scenario(const Scenario& scenario);

}  // namespace leeway::sim
