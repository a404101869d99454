#pragma once
// How a boat takes the sail command: as a sheet that only limits how far the wind may push the
// sail out (paper 2's 3-DOF boat), or as a boom angle that a servo holds (paper 1's 4-DOF boat).

namespace leeway::control {

enum class SailActuator {
  kSheet,  // the command is the sheet's limit |delta_s|; the wind sets the sail within it
  kBoom,   // the command is the boom angle itself
};

}  // namespace leeway::control
