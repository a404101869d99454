#pragma once
// Runs a loaded scenario from start to end on the stepping simulator, recording at the
// scenario's record period: what `leeway run`, sweeps and the reproductions use.

#include <string>

#include "leeway/mission/referee.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/observer.hpp"
#include "leeway/sim/progress.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::sim {

struct ScenarioResult {
  Recording recording;                  // every recorded row, the last sound state included;
                                        // empty when the run was asked not to keep it
  std::size_t rows = 0;                 // how many rows were recorded (kept or not)
  RunMetrics metrics;                   // of the recorded rows from scenario.metrics_from_s,
                                        // computed as the run goes (= compute_metrics(recording))
  boat::Observation final_observation;  // the last sound state as the sensors saw it
  bool failed = false;                  // the run stopped early (NaN, divergence, capsize)
  double failure_time_s = 0.0;          // when (s)
  std::string failure;                  // why
  mission::Score score;                 // the referee's, against the scenario's [mission] (task
                                        // kNone without one), from every control instant: it does
                                        // not depend on the record period
  bool interrupted = false;             // stopped on request (Progress::stop) before its end:
                                        // the recording and final_observation end at the last
                                        // recorded row
};

// A scenario with a [mission] ends on the control instant its task is done (mission.stop_when_done,
// the default), not at its duration; that instant is recorded (and shown to `also`) as the last
// row even off the record period's grid, and is final_observation.
// Throws InputError for parameters the boat rejects; a run that goes bad returns failed = true.
// `also`, when given, sees the same steps as the recording (at the record period), as they come:
// e.g. a writer that streams trajectory.csv.
// `progress`, when given, hears the simulated time reached of the run's end, and its stop flag
// ends the run early (interrupted = true) with everything recorded up to then.
// keep_recording = false: `recording` stays empty and memory does not grow with the run (for
// callers that stream the rows through `also` and need only the metrics, like `leeway run`).
ScenarioResult run_scenario(const Scenario& scenario, Observer* also = nullptr,
                            const Progress* progress = nullptr, bool keep_recording = true);

}  // namespace leeway::sim
