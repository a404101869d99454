#pragma once
// Parameter sweeps: one scenario run over the Cartesian product of lists of override values,
// each run's metrics collected in one table.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "leeway/io/atomic_file.hpp"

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
  std::size_t index = 0;               // place in the whole grid: the row order of sweep.csv
  std::vector<std::string> overrides;  // this run's key=value strings, one per axis
  std::uint64_t seed = 0;              // the run's seed, as loaded
  sim::ScenarioResult result;          // status and final state; the recording is dropped
  sim::RunMetrics metrics;
  std::string bad_input;               // why the scenario or the boat refused this combination
};

// The number of combinations of `axes` (their product), and the overrides of combination
// `index` (0 <= index < it): the last axis varies fastest.
std::size_t sweep_combinations(const std::vector<SweepAxis>& axes);
std::vector<std::string> sweep_overrides(const std::vector<SweepAxis>& axes, std::size_t index);

struct SweepOptions {
  unsigned jobs = 0;       // runs in parallel (0: one per core); the results do not depend on it
  // Runs only the combinations whose index mod `shards` is `shard` (0 <= shard < shards), in
  // their grid order: a job array runs shard 0..N-1 of N and merge_sweep_csv joins them.
  std::size_t shard = 0, shards = 1;
  // Hears the runs done of the runs of this shard as each run ends; once its stop flag is set no
  // new combination starts and the runs under way stop.
  const sim::Progress* progress = nullptr;
};

// What a streamed sweep did.
struct SweepOutcome {
  std::size_t combinations = 0;  // in the whole grid
  std::size_t selected = 0;      // in this shard (all of them unsharded)
  std::size_t finished = 0;      // handed to the sink: fewer than selected when interrupted
  std::size_t failed = 0, bad_input = 0;
  std::vector<std::string> first_bad_overrides;  // the first bad combination in grid order, and why
  std::string first_bad_message;
  bool interrupted = false;
};

// Runs the sweep and hands each run to `sink` as it ends, in grid order (one call at a time,
// from the sweep's threads), keeping none: memory does not grow with the number of runs. A
// worker starts a combination only while fewer than 2 jobs' worth of runs wait for an earlier
// one to end, so that at most that many finished runs are held.
//
// `scenario` is read once. Every combination (of this shard) is loaded and dropped before the
// first run, so a value the scenario loader rejects fails the sweep at once with core::InputError; one the boat
// rejects (actuator limits, mass matrix) marks that run bad_input. Interrupted, the runs that
// finished are handed over (in grid order, those after a run cut short included) and the others
// omitted.
SweepOutcome stream_sweep(const std::string& scenario, const std::vector<std::string>& base_overrides,
                          const std::vector<SweepAxis>& axes, const SweepOptions& options,
                          const std::function<void(SweepRun&&)>& sink);

// The same, every run kept and returned in grid order (tests, small sweeps, the Python layer):
// an interrupted sweep returns only the runs that finished, so the caller tells it by the flag
// and by fewer runs than combinations.
std::vector<SweepRun> run_sweep(const std::string& scenario,
                                const std::vector<std::string>& base_overrides,
                                const std::vector<SweepAxis>& axes, unsigned jobs = 0,
                                const sim::Progress* progress = nullptr);

// sweep.csv written row by row, through a temporary renamed into place by publish()
// (core::OutputError when it cannot be written, a full disk at the last flush included): one row
// per run, the swept values, the run's status (ok, failed, bad_input), the failure time, the
// metrics and the failure's or bad input's message.
class SweepCsvWriter {
 public:
  SweepCsvWriter(const std::string& path, const std::vector<SweepAxis>& axes);
  void write(const SweepRun& run);
  void publish();

 private:
  io::AtomicFile file_;
};

// The header line of sweep.csv for `axes` (with its newline).
std::string sweep_csv_header(const std::vector<SweepAxis>& axes);

// All of `runs` at once.
void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepRun>& runs);

// Runs the sweep and streams its rows into `path` (published even when interrupted, with the
// runs that finished; not when the sweep fails with an exception).
SweepOutcome sweep_to_csv(const std::string& path, const std::string& scenario,
                          const std::vector<std::string>& base_overrides, const std::vector<SweepAxis>& axes,
                          const SweepOptions& options);

}  // namespace leeway::study
