#pragma once
// Paper 2's rudder law (section 3.1, eqs 10-11): steer the COURSE toward the desired orientation
// while the boat's course and heading agree within eps_theta, the heading otherwise.
// Model-free: it uses only the observation.

#include <numbers>
#include "leeway/boat/observation.hpp"

namespace leeway::control {

struct RudderCourseParams {
  double rudder_max_rad = std::numbers::pi / 4;  // delta_r,max, pi/4 (rad)
  double eps_theta_rad = std::numbers::pi / 8;   // eps_theta in [0, pi/2], pi/8 as the authors' code (rad)
};

// Theta of eq 10: the course phi if cos(theta - phi) - cos(eps_theta) >= 0, else the heading.
double steered_angle(const boat::Observation& obs, const RudderCourseParams& p);

// delta_r of eqs 10-11 toward desired orientation theta_bar (rad). Positive rudder turns to
// port, so a boat steering to starboard of theta_bar gets positive rudder.
double rudder_for_course(const boat::Observation& obs, double theta_bar, const RudderCourseParams& p);

}  // namespace leeway::control
