#pragma once
// Fixed rudder and sail setpoints: for exercising the boat without feedback.

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"

namespace leeway::control {

struct OpenLoopParams {
  double rudder_rad = 0.0;  // rudder setpoint (rad)
  double sail_rad = 0.0;    // boom setpoint (rad), signed: + to port
};

class OpenLoop {
 public:
  explicit OpenLoop(const OpenLoopParams& p) : p_(p) {}
  boat::Command update(const boat::Observation&, double) const { return {p_.rudder_rad, p_.sail_rad}; }

 private:
  OpenLoopParams p_;
};

}  // namespace leeway::control
