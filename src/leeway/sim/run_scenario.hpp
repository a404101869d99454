#pragma once
// Runs a loaded scenario from start to end on the stepping simulator, recording at the
// scenario's record period: what `leeway run`, sweeps and the reproductions use.

#include <string>

#include "leeway/sim/observer.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::sim {

struct ScenarioResult {
  Recording recording;                  // every recorded row, the last sound state included
  boat::Observation final_observation;  // the last sound state as the sensors saw it
  bool failed = false;                  // the run stopped early (NaN, divergence, capsize)
  double failure_time_s = 0.0;          // when (s)
  std::string failure;                  // why
};

// Throws InputError for parameters the boat rejects; a run that goes bad returns failed = true.
// `also`, when given, sees the same steps as the recording (at the record period), as they come:
// e.g. a writer that streams trajectory.csv.
ScenarioResult run_scenario(const Scenario& scenario, Observer* also = nullptr);

}  // namespace leeway::sim
