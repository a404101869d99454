#pragma once
// A PD heading autopilot with the sail held at a fixed angle on the leeward side: the simplest
// closed loop that sails the boat, model-free, for either boat.

#include <numbers>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::control {

struct PdHeadingParams {
  double heading_rad = 0.0;  // desired heading (rad)
  double kp = 1.0;           // rudder per heading error (rad/rad)
  double kd_s = 1.0;         // rudder per yaw rate (rad per rad/s)
  double sail_rad = std::numbers::pi / 6;  // boom angle off the centreline, always set to leeward, 30 deg (rad)
};

class PdHeading {
 public:
  struct Memory {};  // none: the command depends on the observation alone
  explicit PdHeading(const PdHeadingParams& p) : p_(p) {}
  // Rudder kp e + kd r with e = wrap(psi - psi_d): positive rudder turns to port, so a boat
  // heading (or turning) to starboard of the setpoint gets positive rudder.
  boat::Command update(const boat::Observation& obs, double dt_s) const;

  Memory memory() const { return {}; }
  void restore(const Memory&) {}

 private:
  PdHeadingParams p_;
};

// The [controller] section of type "pd_heading": heading_deg, kp, kd_s, sail_deg.
PdHeadingParams read_pd_heading_params(core::ParamReader& r);

}  // namespace leeway::control
