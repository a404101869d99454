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

// Writes JSON with 2-space indentation; throws core::OutputError when the file cannot be written.
void write_json(const std::string& path, const nlohmann::ordered_json& j);

}  // namespace leeway::io
