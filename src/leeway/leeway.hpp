#pragma once
// Leeway's public API: include this (or the headers it lists) from your own code. What it does
// not list is internal: it may change between versions without notice (docs/design.md).
//
// Link leeway::core for the physics and the simulator alone (no file format on the link line),
// leeway::leeway for scenario files, CSV and JSON output as well.

// Version
#include "leeway/version.hpp"

// Units, angles, errors, small vectors
#include "leeway/core/angles.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/core/vec.hpp"

// The environment
#include "leeway/env/environment.hpp"
#include "leeway/env/wind.hpp"

// Boats: the interface (a concept), what controllers see and send, the two papers' boats
#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/initial_conditions.hpp"
#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/boat/param_spec.hpp"
#include "leeway/boat/wille4dof.hpp"

// Controllers: the interface and the built-in ones
#include "leeway/control/controller.hpp"
#include "leeway/control/course_control.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/control/position_keeping.hpp"

// The simulator, its observers, the registries and whole runs
#include "leeway/sim/observer.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/registry.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/run_settings.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/sim/simulate.hpp"
#include "leeway/sim/simulator.hpp"

// Files (leeway::leeway only): scenarios in, trajectories out
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/trajectory_csv.hpp"
