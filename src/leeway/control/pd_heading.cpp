#include "leeway/control/pd_heading.hpp"

#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

boat::Command PdHeading::update(const boat::Observation& obs, double) const {
  const double e = core::wrap_pi(obs.heading_rad - p_.heading_rad);
  // The boom goes to the side the wind blows toward: + (port) for wind from starboard.
  return {p_.kp * e + p_.kd_s * obs.yaw_rate_rps, boat::leeward_boom_sign(obs) * std::abs(p_.sail_rad)};
}

}  // namespace leeway::control
