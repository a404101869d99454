#pragma once
// How a route is sailed, as points to steer for in turn: a waypoint itself; a line's middle,
// pushed through the line so that the way to it crosses it; for a mark, points on an arc round
// it on the side it is to be kept, from abeam of the way in (reached) to abeam of the way out; for area
// scanning, the ends of rows across the wind, row after row. control/mission_follower steers
// from one to the next; the referee judges the track against the mission itself, not this plan.

#include <limits>
#include <numbers>
#include <vector>

#include "leeway/mission/mission.hpp"

namespace leeway::mission {

struct Target {
  Point at;
  // > 0: come within this distance of it (m): a waypoint's acceptance radius, and the rounding
  // radius for the first point round a mark, so that the boat is on the mark's side before it
  // turns round it. 0: passing abeam of it is enough (past the perpendicular through it to the
  // line sailed), as for the other points round a mark.
  double reach_m = 0.0;
  // A line's target, past the line: done once the track has crossed `line` itself toward it
  // (beside the line's ends does not count, as for the referee).
  bool through_line = false;
  Segment line;
  int leg = 0;  // the mission's leg it belongs to
  // > 0: the line follower's corridor toward it (m), for a line that must be held closely (a
  // scan's row, within its cells); 0: the follower's own.
  double corridor_m = 0.0;
};

// The targets of a route (kRoute, kFleetRace, kUpwindBeat) sailed from `start`, rounding marks
// `rounding_radius_m` off, in steps of at most 45 deg of the arc. In the wind from
// `wind_from_rad` (when given), a point of the arc that lies upwind of the one before it (the
// chord within kUpwindChord of the wind) must be reached too: a boat beating round the top of a
// windward mark may otherwise tack across the mark's wrong side between two points it passes.
inline constexpr double kUpwindChord = 60.0 * std::numbers::pi / 180.0;  // close hauled + shifts
std::vector<Target> plan_route(const Mission& mission, Point start, double rounding_radius_m,
                               double wind_from_rad = std::numeric_limits<double>::quiet_NaN());

// The targets of an area scan in the wind from `wind_from_rad`: rows through the cells' centres
// across the wind (scan_along_east), each crossing the whole area and `overrun_m` beyond it so
// that the turn to the next row is made outside, alternately one way and the other. The first row
// is the most upwind, begun from its end nearer `start`: one beat to it, and every step to the
// next row is then downwind (a boat that bears away cannot stall in irons doing it). A row is
// sailed in a corridor of half the rows' spacing, so that a close-hauled row, tacked along, stays
// within a quarter of it (the line follower tacks at half its corridor off the line).
std::vector<Target> plan_scan(const ScanArea& area, double wind_from_rad, Point start, double overrun_m);

// Rows along east are beam reaches when the wind blows along north: the axis closer to square
// across the wind from `wind_from_rad` (clockwise from north).
bool scan_along_east(double wind_from_rad);

}  // namespace leeway::mission
