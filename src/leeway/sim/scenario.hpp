#pragma once
// A whole run, as a scenario file describes it: boat, environment, controller, start and
// settings. Loaded and validated by io/scenario_loader; run by sim/run_scenario.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/controller.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/sim/run_settings.hpp"

namespace leeway::sim {

using BoatParams = std::variant<boat::wille4dof::Params, boat::melin3dof::Params>;

// The start, in the shared terms of both boats; fields a boat lacks (roll on the 3-DOF boat) are
// ignored by it.
struct InitialConditions {
  double north_m = 0.0;
  double east_m = 0.0;
  double heading_rad = 0.0;
  double roll_rad = 0.0;
  double surge_mps = 0.0;      // body velocity over ground (m/s)
  double sway_mps = 0.0;
  double roll_rate_rps = 0.0;
  double yaw_rate_rps = 0.0;
  double rudder_rad = 0.0;     // actuator positions (rad)
  double sail_rad = 0.0;
};

struct Scenario {
  std::string source;          // file it came from, or "built-in:NAME"
  std::string name;            // short name for output
  std::string text;            // the scenario as loaded, for the summary's echo
  std::vector<std::string> overrides;  // the --set key=value strings applied on top
  BoatParams boat;
  std::string boat_preset;     // preset name, for the record
  InitialConditions initial;
  env::WindParams wind;
  env::CurrentParams current;
  control::ControllerParams controller;
  RunSettings run;
  std::uint64_t seed = 1;
  double metrics_from_s = 0.0;  // statistics in the summary start here (s)
};

}  // namespace leeway::sim
