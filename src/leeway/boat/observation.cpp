#include "leeway/boat/observation.hpp"

#include "leeway/core/angles.hpp"

namespace leeway::boat {

double drift_angle(const Observation& obs) {
  if (obs.speed_over_ground_mps < kMinCourseSpeed) return 0.0;  // no course at rest
  return core::wrap_pi(obs.course_rad - obs.heading_rad);
}

double leeward_boom_sign(const Observation& obs) { return windward_side(obs); }

double windward_side(const Observation& obs) {
  return obs.apparent_wind_angle_rad < 0.0 ? -1.0 : 1.0;
}

}  // namespace leeway::boat
