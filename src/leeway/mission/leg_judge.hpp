#pragma once
// Whether the legs of a route are done, in turn, by the rules the referee scores them by: a
// waypoint within the acceptance radius, a line crossed toward the side the route goes on to, a
// mark wound round on its side (the string rule, at one half-line from the mark). Trivially
// copyable, so that a controller can keep one in its memory and know what the referee credits.

#include <cstddef>

#include "leeway/mission/mission.hpp"

namespace leeway::mission {

class LegJudge {
 public:
  // The next position of the track, in time order. Returns the fraction of the step from the
  // last position at which the leg in progress was done (1 for a waypoint reached at the very
  // first position), or a negative number when it was not.
  double add(const Mission& m, Point p);
  int legs_done() const { return legs_done_; }

 private:
  // The outward half-line of the mark of leg i, from where the leg began.
  Point rounding_direction(const Mission& m, std::size_t i) const;

  int legs_done_ = 0;
  bool first_ = true;
  Point p_prev_;
  Point leg_from_;   // where the current leg began: the previous leg's point, or the start
  int winding_ = 0;  // crossings of the current mark's half-line, + in the rounding's sense
};

}  // namespace leeway::mission
