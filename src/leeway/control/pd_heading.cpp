#include "leeway/control/pd_heading.hpp"

#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

boat::Command PdHeading::update(const boat::Observation& obs, double) const {
  const double e = core::wrap_pi(obs.heading_rad - p_.heading_rad);
  // The boom goes to the side the wind blows toward: + (port) for wind from starboard.
  return {p_.kp * e + p_.kd_s * obs.yaw_rate_rps, boat::leeward_boom_sign(obs) * std::abs(p_.sail_rad)};
}

PdHeadingParams read_pd_heading_params(core::ParamReader& r) {
  PdHeadingParams c;
  c.heading_rad = r.degrees("heading_deg", -360, 360);
  c.kp = r.number("kp", 0, 100, "rad/rad", 1.0);
  c.kd_s = r.number("kd_s", 0, 100, "s", 1.0);
  c.sail_rad = r.degrees("sail_deg", 0, 180, 30.0);
  return c;
}

}  // namespace leeway::control
