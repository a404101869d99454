#pragma once
// Plane geometry of marks and lines in the north/east plane, shared by the referee that judges a
// track and the follower that sails it, so both agree on what crossing a line or rounding a mark is.

#include <cmath>
#include <cstddef>
#include <numbers>

#include "leeway/mission/mission.hpp"

namespace leeway::mission {

inline Point operator-(Point p, Point q) { return {p.north_m - q.north_m, p.east_m - q.east_m}; }
inline Point operator+(Point p, Point q) { return {p.north_m + q.north_m, p.east_m + q.east_m}; }
inline Point operator*(double s, Point p) { return {s * p.north_m, s * p.east_m}; }
inline double dot(Point p, Point q) { return p.north_m * q.north_m + p.east_m * q.east_m; }
inline double norm(Point p) { return std::hypot(p.north_m, p.east_m); }
inline double distance(Point p, Point q) { return norm(p - q); }

// The z-component of p x q with x east and y north: > 0 when q lies counter-clockwise of p on a
// chart (north up), the way a boat turns round a mark it keeps to port.
inline double cross_chart(Point p, Point q) { return p.east_m * q.north_m - p.north_m * q.east_m; }

// p turned 90 deg clockwise on the chart (to the right of a boat heading along p).
inline Point right_of(Point p) { return {-p.east_m, p.north_m}; }

// The point a leg is sailed toward: a line's middle, else the leg's point.
inline Point leg_point(const Leg& l) { return l.kind == Leg::Kind::kLine ? 0.5 * (l.line.a + l.line.b) : l.at; }

// p scaled to unit length; (1, 0) (north) for a zero vector.
Point unit(Point p);

// The signed distance (m) of p from the infinite line through a -> b: > 0 on the right of a boat
// sailing from a to b (its starboard side), < 0 on its left.
double signed_distance(const Segment& line, Point p);

// The fraction s in [0, 1] along p0 -> p1 where it crosses the segment `line` (its end points
// included), or a negative number when it does not.
double crossing_fraction(Point p0, Point p1, const Segment& line);

// The fraction s in [0, 1] along p0 -> p1 where it crosses the half-line from `origin` along
// `direction`, or a negative number when it does not.
double ray_crossing_fraction(Point p0, Point p1, Point origin, Point direction);

// How far round (rad, [0, 2 pi)) from bearing `from_rad` to `to_rad` about a mark: counter-
// clockwise on the chart (bearings falling) for a mark kept to port, clockwise for starboard.
double rounding_sweep(double from_rad, double to_rad, bool port);

// Beyond this sweep (rad) the route bends against the rounding side by less than 90 deg, and the
// mark is passed on its side rather than wound round (referee and route plan alike).
inline constexpr double kPassingSweep = 1.5 * std::numbers::pi;

// The bearing of v, clockwise from north (rad).
inline double bearing(Point v) { return std::atan2(v.east_m, v.north_m); }

// How the mark of leg i (a kMark) is rounded by a boat coming from `from`: on the side that keeps
// it to port (or starboard), from abeam of the way in (bearing b_in from the mark) to abeam of the
// way out to the next leg (b_out), `sweep` round in the rounding's sense (bearings from the mark
// fall going round counter-clockwise, the way round a mark kept to port). When the route bends
// against the side by less than 90 deg (sweep > kPassingSweep) the mark is passed, not wound
// round (the taut string from the way in to the way out already leaves it on its side), abeam
// (`across`) of the straight line from `from` to the next leg. Referee and route plan alike.
struct RoundingArc {
  bool port = true;
  double b_in = 0.0, b_out = 0.0, sweep = 0.0;
  double across = 0.0;
  bool passed() const { return sweep > kPassingSweep; }
};
RoundingArc rounding_arc(const Mission& m, std::size_t i, Point from);

}  // namespace leeway::mission
