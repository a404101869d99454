#include "leeway/mission/referee.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/io/summary_json.hpp"
#include "leeway/mission/geometry.hpp"

namespace {

using namespace leeway;
using mission::Leg;
using mission::Point;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

boat::Observation at(double t, double n, double e, double heading = 0.0, double wind_from = kPi) {
  boat::Observation o;
  o.t_s = t;
  o.north_m = n;
  o.east_m = e;
  o.heading_rad = heading;
  o.true_wind_from_rad = wind_from;
  return o;
}

// The rows of a straight run from p to q in `steps` steps of 1 s, starting at t0.
void run(mission::Referee& r, double& t, Point p, Point q, int steps = 20) {
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    r.add(at(t += 1.0, p.north_m + f * (q.north_m - p.north_m), p.east_m + f * (q.east_m - p.east_m)));
  }
}

mission::Mission one_mark(mission::Side side, Point next) {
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

TEST(Referee, AMarkKeptToPortIsRoundedCounterClockwiseOnTheChart) {
  // Up the east side of a mark at 100 m north, round its top and back down the west side.
  for (auto side : {mission::Side::kPort, mission::Side::kStarboard}) {
    mission::Referee r(one_mark(side, {0, 0}));
    double t = 0;
    r.add(at(t, 0, 10));
    run(r, t, {0, 10}, {110, 10});
    run(r, t, {110, 10}, {110, -10});
    run(r, t, {110, -10}, {0, -10});
    const auto s = r.score();
    if (side == mission::Side::kPort) {
      EXPECT_EQ(s.legs_done, 2) << "the mark stayed on the boat's left all the way round (and the waypoint, 10 m off, is reached)";
    } else {
      EXPECT_EQ(s.legs_done, 0) << "a mark to starboard cannot be rounded by turning left round it";
    }
  }
}

TEST(Referee, PassingAMarkOnTheWrongSideDoesNotRoundIt) {
  // Straight past the mark, leaving it to starboard (the boat passes west of it going north),
  // on to a waypoint farther north.
  for (auto side : {mission::Side::kPort, mission::Side::kStarboard}) {
    mission::Referee r(one_mark(side, {300, 0}));
    double t = 0;
    r.add(at(t, 0, -10));
    run(r, t, {0, -10}, {300, -10}, 60);
    EXPECT_EQ(r.score().legs_done, side == mission::Side::kStarboard ? 2 : 0);
  }
}

TEST(Referee, ARoundingUndoneByUnwindingMustBeWoundAgain) {
  mission::Referee r(one_mark(mission::Side::kPort, {0, 0}));
  double t = 0;
  r.add(at(t, 0, 10));
  run(r, t, {0, 10}, {110, 10});
  run(r, t, {110, 10}, {110, -10});  // over the top, counter-clockwise: wound
  EXPECT_EQ(r.score().legs_done, 1);
  // Once done, the leg stays done (the next waypoint is now the leg).
  run(r, t, {110, -10}, {110, 10});
  EXPECT_EQ(r.score().legs_done, 1);
}

mission::Mission race() {
  mission::Mission m;
  m.task = mission::Task::kFleetRace;
  Leg start;
  start.kind = Leg::Kind::kLine;
  start.line = {{0, -20}, {0, 20}};
  Leg mark;
  mark.kind = Leg::Kind::kMark;
  mark.at = {100, 0};
  mark.side = mission::Side::kPort;
  Leg finish = start;
  m.legs = {start, mark, finish};
  return m;
}

TEST(Referee, AFleetRaceIsTimedFromTheStartLineToTheFinishLine) {
  mission::Referee r(race());
  double t = 0;
  r.add(at(t, -10, 10));
  run(r, t, {-10, 10}, {10, 10});    // crosses the start at t = 10 s
  run(r, t, {10, 10}, {110, 10});
  run(r, t, {110, 10}, {110, -10});  // round the mark to port
  run(r, t, {110, -10}, {-10, -10}, 24);  // back over the line: 100 m of 120 at 5 m/s
  const auto s = r.score();
  ASSERT_TRUE(s.completed) << s.status;
  EXPECT_NEAR(s.start_s, 10.0, 1e-9);
  EXPECT_NEAR(s.leg_times_s.back(), 60.0 + 22.0, 1e-9);
  EXPECT_NEAR(s.elapsed_s, 72.0, 1e-9);
}

// A route whose only leg is a line has no start line: it is timed from the run's start, as a
// route of marks is (it scored 0.0 s, the start and the finish on one crossing).
TEST(Referee, ARouteOfOneLineIsTimedFromTheRunsStart) {
  mission::Mission m;
  m.task = mission::Task::kRoute;
  Leg line;
  line.kind = Leg::Kind::kLine;
  line.line = {{50, -20}, {50, 20}};
  m.legs = {line};
  mission::Referee r(m);
  double t = 0;
  r.add(at(t, 0, 0));
  run(r, t, {0, 0}, {100, 0});  // crosses the line at 50 m: t = 10 s
  const auto s = r.score();
  ASSERT_TRUE(s.completed) << s.status;
  EXPECT_NEAR(s.start_s, 0.0, 1e-9);
  EXPECT_NEAR(s.elapsed_s, 10.0, 1e-9);
}

TEST(Referee, ALineCrossedTheWrongWayOrOffItsEndsDoesNotCount) {
  mission::Referee r(race());
  double t = 0;
  r.add(at(t, 10, 10));
  run(r, t, {10, 10}, {-10, 10});   // backwards over the start line
  run(r, t, {-10, 10}, {-10, 30});
  run(r, t, {-10, 30}, {10, 30});   // forwards, but east of its end
  auto s = r.score();
  EXPECT_EQ(s.legs_done, 0);
  EXPECT_FALSE(s.completed);
  EXPECT_LT(s.start_s, 0.0);
  run(r, t, {10, 30}, {-10, 15});   // back behind it,
  run(r, t, {-10, 15}, {10, 15});   // then over it the right way
  s = r.score();
  EXPECT_EQ(s.legs_done, 1);
  EXPECT_GT(s.start_s, 0.0);
}

TEST(Referee, StationKeepingFollowsTheWrscRule) {
  mission::Mission m;
  m.task = mission::Task::kStationKeeping;
  m.station.anchor = {0, 0};
  auto hold = [&](double d_in, double d_out, double share_out) {
    mission::Referee r(m);
    double t = 0;
    r.add(at(t, 100, 0));
    run(r, t, {100, 0}, {15, 0}, 85);  // the window opens at t = 85 s, 15 m from the anchor
    const int rows = 300;
    for (int k = 1; k <= rows; ++k)
      r.add(at(t += 1.0, k <= share_out * rows ? d_out : d_in, 0));
    return r.score();
  };
  auto s = hold(5.0, 20.0, 0.3);
  EXPECT_TRUE(s.completed) << s.status;
  EXPECT_NEAR(s.start_s, 85.0, 1e-9);
  // 300 rows: 90 at 20 m and 210 at 5 m, plus the row at the window's start (15 m).
  EXPECT_NEAR(s.mean_distance_m, (15.0 + 90 * 20.0 + 210 * 5.0) / 301, 1e-9);
  s = hold(5.0, 20.0, 0.6);
  EXPECT_FALSE(s.completed) << "farther than 15 m for more than half the window";
  mission::Referee never(m);
  never.add(at(0, 100, 0));
  never.add(at(400, 16, 0));
  EXPECT_FALSE(never.score().completed);
}

// A boat that never came within the radius has no window: its mean distance and share outside
// are undefined (NaN here, null in summary.json), not a perfect-looking 0 that would bias a mean
// over seeds.
TEST(Referee, StationKeepingNeverReachedHasNoMeanDistance) {
  mission::Mission m;
  m.task = mission::Task::kStationKeeping;
  m.station.anchor = {0, 0};
  mission::Referee never(m);
  double t = 0;
  never.add(at(t, 100, 0));
  run(never, t, {100, 0}, {40, 0}, 60);
  const mission::Score s = never.score();
  EXPECT_FALSE(s.completed);
  EXPECT_LT(s.start_s, 0.0);
  EXPECT_TRUE(std::isnan(s.mean_distance_m));
  EXPECT_TRUE(std::isnan(s.outside_share));
  const auto j = io::mission_score_json(s);
  EXPECT_TRUE(j.at("mean_distance_m").is_null());
  EXPECT_TRUE(j.at("outside_share").is_null());
  EXPECT_EQ(mission::describe(s).find("nan"), std::string::npos) << mission::describe(s);
  // The case that must fail: one row inside the radius opens the window and defines both.
  never.add(at(t += 1.0, 10, 0));
  const mission::Score in = never.score();
  EXPECT_DOUBLE_EQ(in.mean_distance_m, 10.0);
  EXPECT_DOUBLE_EQ(in.outside_share, 0.0);
  EXPECT_DOUBLE_EQ(io::mission_score_json(in).at("mean_distance_m").get<double>(), 10.0);
}

TEST(Referee, StationKeepingIsIncompleteBeforeTheWindowHasRun) {
  mission::Mission m;
  m.task = mission::Task::kStationKeeping;
  mission::Referee r(m);
  double t = 0;
  r.add(at(t, 10, 0));
  for (int k = 0; k < 299; ++k) r.add(at(t += 1.0, 5, 0));
  EXPECT_FALSE(r.score().completed);
  r.add(at(t += 1.0, 5, 0));
  EXPECT_TRUE(r.score().completed);
}

TEST(Referee, TacksAndGybesAreCountedOncePastTheBand) {
  mission::Mission m;
  m.task = mission::Task::kRoute;
  mission::Referee r(m);
  const double wind_from = 0.0;  // from the north
  double t = 0;
  // Close hauled on starboard (heading -45 deg, wind from starboard), through the bow to +45.
  for (double h = -45; h <= 45; h += 1) r.add(at(t += 0.1, 0, 0, h * kDeg, wind_from));
  // Then bear away to a dead run and wobble +-5 deg about it: no gybe.
  for (double h = 45; h <= 180; h += 1) r.add(at(t += 0.1, 0, 0, h * kDeg, wind_from));
  for (int k = 0; k < 50; ++k) r.add(at(t += 0.1, 0, 0, (180 + (k % 2 ? 5 : -5)) * kDeg, wind_from));
  auto s = r.score();
  EXPECT_EQ(s.tacks, 1);
  EXPECT_EQ(s.gybes, 0);
  // Through the stern to 200 deg: a gybe.
  for (double h = 180; h <= 200; h += 1) r.add(at(t += 0.1, 0, 0, h * kDeg, wind_from));
  s = r.score();
  EXPECT_EQ(s.tacks, 1);
  EXPECT_EQ(s.gybes, 1);
  ASSERT_EQ(s.manoeuvres.size(), 2u);
  EXPECT_EQ(s.manoeuvres[0].kind, mission::Manoeuvre::Kind::kTack);
  EXPECT_EQ(s.manoeuvres[1].kind, mission::Manoeuvre::Kind::kGybe);
}

TEST(Referee, TheLongestStretchInTheNoGoZoneIsTimed) {
  mission::Mission m;
  m.task = mission::Task::kRoute;
  m.no_go_deg = 30;
  mission::Referee r(m);
  double t = 0;
  for (int k = 0; k < 100; ++k) r.add(at(t += 0.1, 0, 0, 45 * kDeg, 0.0));   // outside
  for (int k = 0; k <= 250; ++k) r.add(at(t += 0.1, 0, 0, 10 * kDeg, 0.0));  // inside 25 s
  for (int k = 0; k < 100; ++k) r.add(at(t += 0.1, 0, 0, 45 * kDeg, 0.0));
  for (int k = 0; k <= 50; ++k) r.add(at(t += 0.1, 0, 0, -10 * kDeg, 0.0));  // inside 5 s
  EXPECT_NEAR(r.score().longest_no_go_s, 25.0, 1e-6);
}

TEST(Referee, AreaScanningCountsTheCellsVisited) {
  mission::Mission m;
  m.task = mission::Task::kAreaScanning;
  m.area.corner = {0, 0};
  m.area.north_size_m = 40;
  m.area.east_size_m = 40;
  m.area.rows = 2;
  m.area.columns = 2;
  mission::Referee r(m);
  double t = 0;
  r.add(at(t, -5, 10));
  run(r, t, {-5, 10}, {45, 10});  // the two western cells, and out of the area
  auto s = r.score();
  EXPECT_NEAR(s.cells_share, 0.5, 1e-12);
  EXPECT_FALSE(s.completed);
  EXPECT_TRUE(s.cells_visited[0]);
  EXPECT_FALSE(s.cells_visited[1]);
  run(r, t, {45, 10}, {45, 30});
  run(r, t, {45, 30}, {5, 30});
  s = r.score();
  EXPECT_NEAR(s.cells_share, 1.0, 1e-12);
  EXPECT_TRUE(s.completed);
}

TEST(Referee, RowsAfterTheTimeLimitAreNotScored) {
  mission::Mission m = one_mark(mission::Side::kPort, {0, 0});
  m.legs.erase(m.legs.begin());
  m.legs[0].at = {100, 0};
  m.time_limit_s = 10;
  mission::Referee r(m);
  double t = 0;
  r.add(at(t, 0, 0));
  run(r, t, {0, 0}, {100, 0});  // reaches the waypoint at t = 19 s, after the limit
  EXPECT_FALSE(r.score().completed);
}

TEST(MissionGeometry, CrossingsAndSides) {
  const mission::Segment line{{0, 0}, {10, 0}};  // northward
  EXPECT_GT(mission::signed_distance(line, {5, 3}), 0.0) << "east of a northward line is its starboard side";
  EXPECT_NEAR(mission::crossing_fraction({5, -1}, {5, 3}, line), 0.25, 1e-12);
  EXPECT_LT(mission::crossing_fraction({11, -1}, {11, 3}, line), 0.0);
  EXPECT_NEAR(mission::ray_crossing_fraction({5, -1}, {5, 1}, {5, 0}, {1, 0}), 0.5, 1e-12);
  EXPECT_NEAR(mission::ray_crossing_fraction({9, -1}, {9, 3}, {5, 0}, {1, 0}), 0.25, 1e-12);
  EXPECT_LT(mission::ray_crossing_fraction({4, -1}, {4, 1}, {5, 0}, {1, 0}), 0.0) << "behind the ray's origin";
}

}  // namespace
