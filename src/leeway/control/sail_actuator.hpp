#pragma once
// How a boat takes the sail command: as a sheet that only limits how far the wind may push the
// sail out (paper 2's 3-DOF boat), or as a boom angle that a servo holds (paper 1's 4-DOF boat).

#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::control {

enum class SailActuator {
  kSheet,  // the command is the sheet's limit |delta_s|; the wind sets the sail within it
  kBoom,   // the command is the boom angle itself
};

// The section's `sail_actuator` key ("sheet" or "boom"), by default the plant's own: a sheet on
// paper 2's boat, a boom servo on paper 1's. "sheet" on a boat without one is an InputError.
SailActuator read_sail_actuator(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
