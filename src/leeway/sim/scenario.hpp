#pragma once
// A whole run, as a scenario file describes it: boat, environment, controller, start and
// settings. Loaded and validated by io/scenario_loader; run by sim/run_scenario or stepped by
// sim/simulator.

#include <cstdint>
#include <string>
#include <vector>

#include "leeway/boat/initial_conditions.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/mission/mission.hpp"
#include "leeway/sim/run_settings.hpp"

namespace leeway::sim {

using InitialConditions = boat::InitialConditions;

struct Scenario {
  std::string source;          // file it came from, or "built-in:NAME"
  std::string name;            // short name for output
  std::string text;            // the scenario as loaded, for the summary's echo
  std::vector<std::string> overrides;  // the --set key=value strings applied on top
  core::AnyParams boat;        // kind: the registered boat name; value: its Params
  std::string boat_preset;     // preset name or file, for the record
  InitialConditions initial;
  env::WindParams wind;
  env::CurrentParams current;
  core::AnyParams controller;  // kind: the registered controller name (empty: none); value: its Params
  RunSettings run;
  std::uint64_t seed = 1;
  double metrics_from_s = 0.0;  // statistics in the summary start here (s)
  bool record_forces = false;   // trajectory.csv gets the forces part by part
  mission::Mission mission;     // [mission]: what the run is scored on (task kNone: nothing)
};

}  // namespace leeway::sim
