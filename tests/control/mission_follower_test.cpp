// The mission follower moves on from a leg when the referee's rules credit it, not when its plan
// is used up: a mark wound round the wrong way is sailed again; one credited half way round the
// arc is left for the next leg at once.
#include "leeway/control/mission_follower.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "support/mission_fixtures.hpp"

namespace {

using namespace leeway;
using mission::Point;

constexpr double kPi = std::numbers::pi;

using leeway::testing::mark_then_waypoint;

boat::Observation at(double t, Point p) {
  boat::Observation o;
  o.t_s = t;
  o.north_m = p.north_m;
  o.east_m = p.east_m;
  o.heading_rad = 0.0;
  o.surge_water_mps = 2.0;
  o.speed_over_ground_mps = 2.0;
  o.true_wind_speed_mps = 5.0;
  o.true_wind_from_rad = kPi / 2;  // from the east: no point of the arc is upwind of the last
  return o;
}

struct Steered {
  Point for_;        // the end of the line steered along after the last point of the track
  Point arc_first;   // the plan's first point round the mark
};

// Sails the follower along `track`, one update a second.
Steered steered_for(const std::vector<Point>& track) {
  control::MissionFollower f{control::MissionFollowerParams{}};
  f.set_mission(mark_then_waypoint());
  double t = 0.0;
  for (auto p : track) f.update(at(t += 1.0, p), 1.0);
  return {f.current_line().b, f.plan().front().at};
}

// Up the east side, round the top counter-clockwise through every point of the plan's arc
// (rho = 10 m), down the west side.
std::vector<Point> rounding(bool wrong_way_loop_first) {
  std::vector<Point> track = {{0, 10}, {100, 10}};
  if (wrong_way_loop_first)  // once round the mark clockwise (bearings from it rising)
    for (int k = 1; k <= 16; ++k) {
      const double b = kPi / 2 + 2 * kPi * k / 16;
      track.push_back({100 + 10 * std::cos(b), 10 * std::sin(b)});
    }
  for (int k = 1; k <= 8; ++k) {
    const double b = kPi / 2 - kPi * k / 8;
    track.push_back({100 + 10 * std::cos(b), 10 * std::sin(b)});
  }
  track.push_back({95, -10});
  return track;
}

TEST(MissionFollower, ARoundingTheRefereeWouldNotCreditIsSailedAgain) {
  // Every arc point passed, but the clockwise loop left the mark unrounded: back to the arc's first
  // point (abeam of the mark on the way in, 10 m east of it).
  const Steered s = steered_for(rounding(true));
  EXPECT_NEAR(s.arc_first.east_m, 10.0, 0.1);
  EXPECT_EQ(s.for_.north_m, s.arc_first.north_m);
  EXPECT_EQ(s.for_.east_m, s.arc_first.east_m);
}

TEST(MissionFollower, ACreditedRoundingGoesOnToTheNextLeg) {
  // The case that must fail for the test above: the same rounding without the loop is credited
  // and the follower steers for the waypoint.
  const Point b = steered_for(rounding(false)).for_;
  EXPECT_EQ(b.north_m, 0.0);
  EXPECT_EQ(b.east_m, 0.0);
}

}  // namespace
