#include "leeway/control/rudder_course.hpp"

#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

double steered_angle(const boat::Observation& obs, const RudderCourseParams& p) {
  const double theta = obs.heading_rad, phi = obs.course_rad;
  return std::cos(theta - phi) - std::cos(p.eps_theta_rad) >= 0.0 ? phi : theta;
}

double rudder_for_course(const boat::Observation& obs, double theta_bar, const RudderCourseParams& p) {
  const double e = steered_angle(obs, p) - theta_bar;
  if (std::cos(e) >= 0.0) return p.rudder_max_rad * std::sin(e);  // eq 10
  return p.rudder_max_rad * core::sign(std::sin(e));             // eq 11
}

}  // namespace leeway::control
