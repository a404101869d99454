#include "leeway/mission/leg_judge.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/mission/referee.hpp"
#include "support/mission_fixtures.hpp"

namespace {

using namespace leeway;
using mission::Point;

constexpr double kPi = std::numbers::pi;

static_assert(std::is_trivially_copyable_v<mission::LegJudge>, "a controller keeps one in its Memory");

using leeway::testing::mark_then_waypoint;

// A closed loop of n points round `c` at radius r from bearing b0, clockwise (+1) or not (-1).
std::vector<Point> loop(Point c, double r, double b0, int sense, int n = 16) {
  std::vector<Point> out;
  for (int k = 1; k <= n; ++k) {
    const double b = b0 + sense * 2 * kPi * k / n;
    out.push_back({c.north_m + r * std::cos(b), c.east_m + r * std::sin(b)});
  }
  return out;
}

// The judge credits what the referee credits, row for row, on a track that winds round the mark
// the wrong way first (a loop clockwise: a mark to port is then one turn further off), then the
// right way twice, and goes on to the waypoint.
TEST(LegJudge, CreditsTheLegsTheRefereeCredits) {
  const auto m = mark_then_waypoint();
  mission::Referee referee(m);
  mission::LegJudge judge;
  std::vector<Point> track = {{0, 10}, {100, 10}};
  for (auto p : loop({100, 0}, 10, kPi / 2, +1)) track.push_back(p);  // clockwise: unwound
  for (auto p : loop({100, 0}, 10, kPi / 2, -1)) track.push_back(p);  // back to none
  int credited_at = -1;
  for (auto p : loop({100, 0}, 10, kPi / 2, -1)) track.push_back(p);  // wound: done
  track.push_back({50, 0});
  track.push_back({0, 0});
  double t = 0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    boat::Observation o;
    o.t_s = t += 1.0;
    o.north_m = track[i].north_m;
    o.east_m = track[i].east_m;
    referee.add(o);
    judge.add(m, track[i]);
    ASSERT_EQ(judge.legs_done(), referee.score().legs_done) << "row " << i;
    if (credited_at < 0 && judge.legs_done() == 1) credited_at = static_cast<int>(i);
  }
  EXPECT_EQ(judge.legs_done(), 2);
  // Not on the first counter-clockwise loop (it only undid the clockwise one): on the second.
  EXPECT_GT(credited_at, 2 + 16 + 16);
  EXPECT_LE(credited_at, 2 + 16 + 16 + 16);
}

// The case that must fail: the same track without the wrong-way loop is credited a loop sooner.
TEST(LegJudge, AWrongWayLoopMustBeUnwound) {
  const auto m = mark_then_waypoint();
  mission::LegJudge with_loop, without;
  std::vector<Point> a = {{0, 10}, {100, 10}}, b = a;
  for (auto p : loop({100, 0}, 10, kPi / 2, +1)) a.push_back(p);
  for (auto p : loop({100, 0}, 10, kPi / 2, -1)) {
    a.push_back(p);
    b.push_back(p);
  }
  for (auto p : a) with_loop.add(m, p);
  for (auto p : b) without.add(m, p);
  EXPECT_EQ(with_loop.legs_done(), 0);
  EXPECT_EQ(without.legs_done(), 1);
}

}  // namespace
