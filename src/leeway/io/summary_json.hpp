#pragma once
// summary.json: the scenario echoed, the final state, the run's metrics and its status.

#include <string>

#include <nlohmann/json.hpp>

#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::io {

// The observation as JSON, angles in degrees.
nlohmann::ordered_json observation_json(const boat::Observation& o);
nlohmann::ordered_json metrics_json(const sim::RunMetrics& m);

nlohmann::ordered_json summary_json(const sim::Scenario& sc, const sim::ScenarioResult& result,
                                    const sim::RunMetrics& metrics);

// The JSON text written to a file: 2-space indentation and a final newline; invalid UTF-8 in a
// string is replaced by U+FFFD.
std::string json_text(const nlohmann::ordered_json& j);

// Writes json_text(j) to `path` (through a temporary renamed into place); throws
// core::OutputError when the file cannot be written, a full disk at the last flush included.
void write_json(const std::string& path, const nlohmann::ordered_json& j);

}  // namespace leeway::io
