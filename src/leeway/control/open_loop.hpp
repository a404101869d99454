#pragma once
// Fixed rudder and sail setpoints: for exercising the boat without feedback.

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::control {

struct OpenLoopParams {
  double rudder_rad = 0.0;  // rudder setpoint (rad)
  double sail_rad = 0.0;    // boom setpoint (rad), signed: + to port
};

class OpenLoop {
 public:
  struct Memory {};  // none: the command depends on the observation alone
  static constexpr bool kReadsObservation = false;  // nor on that: fixed setpoints
  explicit OpenLoop(const OpenLoopParams& p) : p_(p) {}
  boat::Command update(const boat::Observation&, double) const { return {p_.rudder_rad, p_.sail_rad}; }

  Memory memory() const { return {}; }
  void restore(const Memory&) {}

 private:
  OpenLoopParams p_;
};

// The [controller] section of type "open_loop": rudder_deg, sail_deg.
OpenLoopParams read_open_loop_params(core::ParamReader& r);

}  // namespace leeway::control
