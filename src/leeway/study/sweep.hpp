#pragma once
// Parameter sweeps: one scenario run over the Cartesian product of lists of override values,
// each run's metrics collected in one table.

#include <string>
#include <vector>

#include "leeway/sim/metrics.hpp"
#include "leeway/sim/progress.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::study {

// One swept key and its values, as TOML value strings: {"wind.from_deg", {"300", "310"}}.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

// The most values one start:stop:step range may give.
inline constexpr long kMaxAxisValues = 100000;

// Parses "key=v1,v2,..." or "key=start:stop:step" (inclusive of stop within half a step).
// Throws core::InputError naming the text, for a range of more than kMaxAxisValues values too.
SweepAxis parse_axis(const std::string& text);

struct SweepRun {
  std::vector<std::string> overrides;  // this run's key=value strings, one per axis
  sim::Scenario scenario;              // as loaded (its text dropped after the run)
  sim::ScenarioResult result;          // status and final state; the recording is dropped
  sim::RunMetrics metrics;
  std::string bad_input;               // why the boat refused this combination, if it did
};

// Loads `scenario` with `base_overrides` then each combination's overrides, and runs it. Every
// combination is loaded before the first run, so a value the scenario loader rejects fails the
// sweep at once; one the boat rejects (actuator limits, mass matrix) marks that run bad_input.
// The runs go to `jobs` threads (0: one per core); the results are the same for any number.
//
// `progress`, when given, hears the runs done of the total as each run ends; once its stop flag
// is set no new combination starts and the runs under way stop: the sweep returns only the runs
// that finished (in their grid order), so the caller tells an interrupted sweep by the flag and
// by fewer runs than combinations.
std::vector<SweepRun> run_sweep(const std::string& scenario,
                                const std::vector<std::string>& base_overrides,
                                const std::vector<SweepAxis>& axes, unsigned jobs = 0,
                                const sim::Progress* progress = nullptr);

// sweep.csv (through a temporary renamed into place; core::OutputError when it cannot be
// written, a full disk at the last flush included): one row per run, the swept values, the run's status (ok, failed, bad_input), the
// failure time, the metrics and the failure's or bad input's message.
void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepRun>& runs);

}  // namespace leeway::study
