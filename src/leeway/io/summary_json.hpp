#pragma once
// summary.json: the scenario echoed, the final state, the run's metrics and its status.

#include <string>

#include <nlohmann/json.hpp>

#include "leeway/io/atomic_file.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::io {

// The observation as JSON, angles in degrees.
nlohmann::ordered_json observation_json(const boat::Observation& o);
nlohmann::ordered_json metrics_json(const sim::RunMetrics& m);
// The referee's score: the task's own figures, then tacks, gybes and each manoeuvre.
nlohmann::ordered_json mission_score_json(const mission::Score& s);

// An interrupted run's summary has status "interrupted" and says where it stopped.
nlohmann::ordered_json summary_json(const sim::Scenario& sc, const sim::ScenarioResult& result,
                                    const sim::RunMetrics& metrics);

// The JSON text written to a file: 2-space indentation and a final newline; invalid UTF-8 in a
// string is replaced by U+FFFD.
std::string json_text(const nlohmann::ordered_json& j);

// Writes json_text(j) to `path` (through a temporary renamed into place); throws
// core::OutputError when the file cannot be written, a full disk at the last flush included.
void write_json(const std::string& path, const nlohmann::ordered_json& j);

// Writes `summary` to `summary_path` beside `trajectory` (finished, not yet published) and renames
// both into place: the old summary removed first and the new one renamed in last, so a summary
// is only ever beside the trajectory it describes and means the run's files are complete.
// core::OutputError when a file cannot be written or the old summary cannot be removed.
void publish_run_outputs(AtomicFile& trajectory, const std::string& summary_path,
                         const nlohmann::ordered_json& summary);

}  // namespace leeway::io
