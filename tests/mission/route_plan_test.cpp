#include "leeway/mission/route_plan.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "leeway/mission/geometry.hpp"
#include "leeway/mission/referee.hpp"

namespace {

using namespace leeway;
using mission::Leg;
using mission::Point;

mission::Mission mark_then(mission::Side side, Point next) {
  mission::Mission m;
  m.task = mission::Task::kRoute;
  Leg mark;
  mark.kind = Leg::Kind::kMark;
  mark.at = {100, 0};
  mark.side = side;
  Leg wp;
  wp.at = next;
  m.legs = {mark, wp};
  return m;
}

// Flies the plan point to point in 1 m steps and gives the track to the referee: the plan is
// right when a boat that sails it exactly has done every leg.
mission::Score sail(const mission::Mission& m, const std::vector<mission::Target>& plan, Point start) {
  mission::Referee r(m);
  boat::Observation o;
  o.north_m = start.north_m;
  o.east_m = start.east_m;
  r.add(o);
  Point p = start;
  for (const auto& t : plan) {
    const double d = mission::distance(p, t.at);
    const int n = std::max(1, static_cast<int>(d));
    for (int k = 1; k <= n; ++k) {
      const Point q = p + (static_cast<double>(k) / n) * (t.at - p);
      o.t_s += 1.0;
      o.north_m = q.north_m;
      o.east_m = q.east_m;
      r.add(o);
    }
    p = t.at;
  }
  return r.score();
}

TEST(RoutePlan, AMarkIsRoundedOnAnArcOnItsSide) {
  for (auto side : {mission::Side::kPort, mission::Side::kStarboard}) {
    const auto m = mark_then(side, {0, 0});  // up to the mark and straight back: 180 deg
    const auto plan = mission::plan_route(m, {0, 0}, 10.0);
    // 180 deg in steps of 45 deg: five points 10 m off the mark, then the waypoint.
    ASSERT_EQ(plan.size(), 6u);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR(mission::distance(plan[k].at, {100, 0}), 10.0, 1e-9);
    // Kept to port, the way in passes east of it (on the boat's right).
    EXPECT_NEAR(plan[0].at.east_m, side == mission::Side::kPort ? 10.0 : -10.0, 1e-9);
    EXPECT_NEAR(plan[2].at.north_m, 110.0, 1e-9);
    EXPECT_GT(plan[5].reach_m, 0.0);
    EXPECT_GT(plan[0].reach_m, 0.0) << "the way round a mark starts on its side";
    EXPECT_EQ(plan[1].reach_m, 0.0);
    EXPECT_EQ(sail(m, plan, {0, 0}).legs_done, 2);
  }
}

TEST(RoutePlan, PointsUpwindRoundAWindwardMarkMustBeReached) {
  // Up to a mark dead upwind (wind from the north) and back: kept to port, the arc runs from
  // east of it over its top to its west. The points climbing to the top are upwind of the ones
  // before them; those coming down are not.
  const auto m = mark_then(mission::Side::kPort, {0, 0});
  const auto plan = mission::plan_route(m, {0, 0}, 10.0, 0.0);
  ASSERT_EQ(plan.size(), 6u);
  EXPECT_GT(plan[0].reach_m, 0.0);
  EXPECT_GT(plan[1].reach_m, 0.0);  // east to north-east: the chord heads north-north-west
  EXPECT_EQ(plan[2].reach_m, 0.0);  // to the top: 67.5 deg off the wind, a close reach
  EXPECT_EQ(plan[3].reach_m, 0.0);  // down the other side
  EXPECT_EQ(plan[4].reach_m, 0.0);
  // Without a wind, only the first.
  EXPECT_EQ(mission::plan_route(m, {0, 0}, 10.0)[1].reach_m, 0.0);
}

TEST(RoutePlan, ARoundingAgainstTheTurnGoesTheLongWay) {
  // The next waypoint is to the west (a left turn); kept to starboard, the mark must be wound
  // clockwise: 270 deg of arc.
  const auto m = mark_then(mission::Side::kStarboard, {100, -200});
  const auto plan = mission::plan_route(m, {0, 0}, 10.0);
  ASSERT_EQ(plan.size(), 7u + 1u);
  EXPECT_EQ(sail(m, plan, {0, 0}).legs_done, 2);
  // The plan for the other side would not do for this one.
  const auto wrong = mission::plan_route(mark_then(mission::Side::kPort, {100, -200}), {0, 0}, 10.0);
  EXPECT_EQ(sail(m, wrong, {0, 0}).legs_done, 0);
}

TEST(RoutePlan, LinesArePassedThroughTowardTheNextLeg) {
  mission::Mission m;
  m.task = mission::Task::kFleetRace;
  Leg start;
  start.kind = Leg::Kind::kLine;
  start.line = {{0, 20}, {0, -20}};
  Leg mark;
  mark.kind = Leg::Kind::kMark;
  mark.at = {200, 30};
  Leg finish = start;
  m.legs = {start, mark, finish};
  const auto plan = mission::plan_route(m, {-30, 0}, 10.0);
  EXPECT_NEAR(plan.front().at.north_m, 10.0, 1e-9);  // north of the start, where the mark is
  EXPECT_NEAR(plan.back().at.north_m, -10.0, 1e-9);  // south of the finish, away from the mark
  const auto s = sail(m, plan, {-30, 0});
  EXPECT_TRUE(s.completed) << s.status;
}

TEST(RoutePlan, AScanCoversEveryCell) {
  mission::ScanArea a;
  a.corner = {0, 0};
  a.north_size_m = 80;
  a.east_size_m = 120;
  a.rows = 4;
  a.columns = 6;
  // Winds from the north, the south, the east and the west.
  for (double from_deg : {0.0, 180.0, 90.0, 270.0}) {
    const double from = from_deg * std::numbers::pi / 180;
    const bool along_east = mission::scan_along_east(from);
    const auto plan = mission::plan_scan(a, from, {-20, -20}, 15.0);
    EXPECT_EQ(plan.size(), 2u * (along_east ? 4 : 6));
    mission::Mission m;
    m.task = mission::Task::kAreaScanning;
    m.area = a;
    EXPECT_TRUE(sail(m, plan, {-20, -20}).completed);
    // The upwind row first, from its end nearer the start (south-west of the area).
    const Point first = plan.front().at;
    // The northmost row's centre is 70 m north, the southmost 10 m; the eastmost column 110 m east.
    const double want = from_deg == 0.0 ? 70.0 : from_deg == 180.0 ? 10.0 : from_deg == 90.0 ? 110.0 : 10.0;
    EXPECT_NEAR(along_east ? first.north_m : first.east_m, want, 1e-9) << from_deg;
    EXPECT_LT(along_east ? first.east_m : first.north_m, 0.0) << "begun from the end nearer the start";
    // Every step to the next row is downwind.
    for (std::size_t k = 2; k < plan.size(); k += 2) {
      const Point step = plan[k].at - plan[k - 1].at;
      EXPECT_LT(std::cos(mission::bearing(step) - from), -0.99) << from_deg;
    }
  }
  // Wind from the north: rows along east are beam reaches.
  EXPECT_TRUE(mission::scan_along_east(0.0));
  EXPECT_FALSE(mission::scan_along_east(std::numbers::pi / 2));
}

}  // namespace
