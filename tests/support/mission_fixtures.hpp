#pragma once
// A route of one mark kept to port at 100 m north, then a waypoint back at the origin: the leg
// judge's and the mission follower's tests sail and judge it.

#include "leeway/mission/mission.hpp"

namespace leeway::testing {

inline mission::Mission mark_then_waypoint() {
  mission::Mission m;
  m.task = mission::Task::kRoute;
  mission::Leg mark;
  mark.kind = mission::Leg::Kind::kMark;
  mark.at = {100, 0};
  mark.side = mission::Side::kPort;
  mission::Leg wp;
  wp.at = {0, 0};
  m.legs = {mark, wp};
  return m;
}

}  // namespace leeway::testing
