#include "leeway/control/station_keeper.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"

namespace leeway {
namespace {

using control::StationKeeper;
using control::StationKeeperParams;
using core::deg2rad;
using core::kPi;

// What the sensors report, set field by field: the keeper reads nothing else. Wind from north
// unless given: upwind is north, the racetrack's legs run east (leg +1, 3 m south of the target)
// and west (leg -1, 3 m north).
boat::Observation seen(double north, double east, double heading_deg, double wind_from_deg = 0.0,
                       double speed = 1.0, double drift_deg = 0.0) {
  boat::Observation o;
  o.north_m = north;
  o.east_m = east;
  o.heading_rad = deg2rad(heading_deg);
  o.course_rad = deg2rad(heading_deg + drift_deg);
  o.speed_over_ground_mps = speed;
  o.surge_water_mps = speed;
  o.true_wind_speed_mps = 6.0;
  o.true_wind_from_rad = deg2rad(wind_from_deg);
  o.apparent_wind_angle_rad = core::wrap_pi(deg2rad(wind_from_deg - heading_deg));
  return o;
}

double off_wind_deg(double heading_rad, double wind_from_deg) {
  return std::abs(core::rad2deg(core::wrap_pi(heading_rad - deg2rad(wind_from_deg))));
}

TEST(StationKeeper, ValidatesTheRacetrack) {
  EXPECT_NO_THROW(StationKeeper{StationKeeperParams{}});
  auto big = StationKeeperParams{};
  big.leg_half_length_m = 14.0;
  big.half_width_m = 6.0;  // corner at 15.2 m, outside the 15 m area
  EXPECT_THROW(StationKeeper{big}, core::InputError);
  auto nogo = StationKeeperParams{};
  nogo.close_hauled_rad = nogo.run_limit_rad;
  EXPECT_THROW(StationKeeper{nogo}, core::InputError);
  EXPECT_NO_THROW(io::load_scenario("station_keeper_4dof"));
  EXPECT_NO_THROW(io::load_scenario("station_keeper_3dof"));
  EXPECT_THROW(io::load_scenario("station_keeper_3dof", {"controller.leg_half_length_m=15"}), core::InputError);
  // The limits default to the boat's: paper 1's sigma_sat = 35 deg, paper 2's pi/4.
  const auto four = io::load_scenario("station_keeper_4dof").controller.get<StationKeeperParams>();
  const auto three = io::load_scenario("station_keeper_3dof").controller.get<StationKeeperParams>();
  EXPECT_NEAR(core::rad2deg(four.rudder_max_rad), 35.0, 1e-9);
  EXPECT_NEAR(core::rad2deg(three.rudder_max_rad), 45.0, 1e-9);
  // The hover is paper 2's boat's only: paper 1's boat keeps the racetrack alone.
  EXPECT_EQ(four.hover_radius_m, 0.0);
  EXPECT_EQ(three.hover_radius_m, 8.0);
  EXPECT_THROW(io::load_scenario("station_keeper_3dof", {"controller.hover_exit_m=5"}), core::InputError);
}

// Wherever the boat is and whatever the wind, the heading asked for lies between close hauled
// (50 deg) and the run limit (160 deg) off the wind, and the rudder within its limit.
TEST(StationKeeper, NeverAsksForTheNoGoZoneOrADeadRun) {
  const StationKeeperParams p;
  int n = 0;
  for (double wind = 0.0; wind < 360.0; wind += 45.0)
    for (double b = 0.0; b < 360.0; b += 30.0)
      for (double d : {0.0, 2.0, 5.0, 14.0, 60.0, 120.0}) {
        StationKeeper k(p);
        const auto cmd = k.update(seen(d * std::cos(deg2rad(b)), d * std::sin(deg2rad(b)), b + 17.0, wind), 0.05);
        const double off = off_wind_deg(k.memory().heading_d_rad, wind);
        EXPECT_GE(off, 50.0 - 1e-9) << wind << " " << b << " " << d;
        EXPECT_LE(off, 160.0 + 1e-9) << wind << " " << b << " " << d;
        EXPECT_LE(std::abs(cmd.rudder_rad), p.rudder_max_rad);
        ++n;
      }
  EXPECT_EQ(n, 8 * 12 * 6);
}

// The ends of the racetrack: past the east end of leg +1 the keeper changes leg and turns up
// through the wind (a tack: port rudder from east toward north); past the west end of leg -1 it
// bears away through a gybe (port rudder from west toward south). Before the end, no change.
TEST(StationKeeper, TacksAtOneEndAndGybesAtTheOther) {
  StationKeeper k({});
  k.update(seen(-3.0, 5.0, 90.0), 0.05);  // on leg +1's line, before its end (6 m)
  EXPECT_EQ(k.memory().leg, 1);
  EXPECT_EQ(k.memory().legs_sailed, 0);
  auto cmd = k.update(seen(-3.0, 7.0, 90.0), 0.05);  // past it
  EXPECT_EQ(k.memory().leg, -1);
  EXPECT_EQ(k.memory().legs_sailed, 1);
  EXPECT_NEAR(core::rad2deg(core::wrap_pi(k.memory().heading_d_rad)), -50.0, 1e-9);  // close hauled, port tack
  EXPECT_GT(cmd.rudder_rad, 0.0);  // turning to port, toward the wind
  StationKeeper g({});
  auto m = g.memory();
  m.leg = -1;
  g.restore(m);
  cmd = g.update(seen(3.0, -7.0, 270.0), 0.05);
  EXPECT_EQ(g.memory().leg, 1);
  // Back onto leg +1's line 6 m to leeward along the 6 m lookahead: a course of 135 deg.
  EXPECT_NEAR(core::rad2deg(g.memory().heading_d_rad), 135.0, 1e-9);
  EXPECT_GT(cmd.rudder_rad, 0.0);  // port from west: through south, a gybe
}

// Too slow to tack (0.3 m/s, below tack_speed 0.5 m/s), the same leg change wears round: the
// heading asked for is 160 deg off on the side the boat is on, reached by starboard rudder away
// from the wind; the manoeuvre is held as the boat gathers way. Must fail: at 1 m/s it tacks.
TEST(StationKeeper, WearsRoundWhenTooSlowToTack) {
  StationKeeper k({});
  auto cmd = k.update(seen(-3.0, 7.0, 90.0, 0.0, 0.3), 0.05);
  EXPECT_EQ(k.memory().leg, -1);
  EXPECT_TRUE(k.memory().wearing);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 160.0, 1e-9);
  EXPECT_LT(cmd.rudder_rad, 0.0);
  cmd = k.update(seen(-3.0, 7.2, 100.0, 0.0, 1.0), 0.05);
  EXPECT_TRUE(k.memory().wearing);
  EXPECT_LT(cmd.rudder_rad, 0.0);
  StationKeeper fast({});
  fast.update(seen(-3.0, 7.0, 90.0, 0.0, 1.0), 0.05);
  EXPECT_TRUE(fast.memory().tacking);
  EXPECT_FALSE(fast.memory().wearing);
}

// Far from the target the corridor widens with the distance off the line, so a beat from 100 m
// downwind does not tack every 12 m: 50 m along the axis it holds its tack.
TEST(StationKeeper, TheCorridorWidensFarAway) {
  StationKeeper k({});
  k.update(seen(-100.0, 30.0, 50.0), 0.05);
  EXPECT_EQ(k.memory().leg, 1);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 50.0, 1e-9);  // close hauled, starboard tack
  k.update(seen(-100.0, 50.0, 50.0), 0.05);
  EXPECT_EQ(k.memory().leg, 1);
  k.update(seen(-100.0, 56.0, 50.0), 0.05);  // past 6 + 0.5 x 97 m: tack
  EXPECT_EQ(k.memory().leg, -1);
}

// Over the ground: with the drift angle steady at +10 deg (set to starboard), the heading asked
// for is the course back to the line less 10 deg (the filter starts from the first reading).
TEST(StationKeeper, TakesTheDriftOutOfTheHeading) {
  StationKeeper plain({}), drifting({});
  for (int i = 0; i < 400; ++i) {
    plain.update(seen(-3.0, 0.0, 90.0, 0.0, 1.0, 0.0), 0.05);
    drifting.update(seen(-3.0, 0.0, 90.0, 0.0, 1.0, 10.0), 0.05);
  }
  EXPECT_NEAR(core::rad2deg(drifting.memory().heading_d_rad - plain.memory().heading_d_rad), -10.0, 0.02);
  // At rest the drift is noise and is not taken in.
  StationKeeper still({});
  still.update(seen(-3.0, 0.0, 90.0, 0.0, 0.1, 40.0), 0.05);
  EXPECT_EQ(still.memory().drift_rad, 0.0);
}

// The sail: to leeward at half the apparent wind angle, the angle of attack at most attack_max,
// eased with heel beyond the limit, never past the wind.
TEST(StationKeeper, SailToLeewardAtHalfTheApparentAngle) {
  StationKeeper k({});
  auto o = seen(0.0, 0.0, 0.0);
  o.apparent_wind_angle_rad = deg2rad(60.0);  // from starboard: boom to port (+)
  EXPECT_NEAR(core::rad2deg(k.update(o, 0.05).sail_rad), 30.0, 1e-9);
  o.apparent_wind_angle_rad = deg2rad(-100.0);
  EXPECT_NEAR(core::rad2deg(k.update(o, 0.05).sail_rad), -50.0, 1e-9);
  StationKeeperParams lift;
  lift.attack_max_rad = deg2rad(20.0);
  StationKeeper l(lift);
  o.apparent_wind_angle_rad = deg2rad(100.0);
  EXPECT_NEAR(core::rad2deg(l.update(o, 0.05).sail_rad), 80.0, 1e-9);
  o.apparent_wind_angle_rad = deg2rad(40.0);
  o.roll_rad = deg2rad(25.0);  // 5 deg past the limit, eased 2 x 5 deg
  EXPECT_NEAR(core::rad2deg(l.update(o, 0.05).sail_rad), 30.0, 1e-9);
  o.roll_rad = deg2rad(60.0);  // eased all the way: the boom lies along the wind
  EXPECT_NEAR(core::rad2deg(l.update(o, 0.05).sail_rad), 40.0, 1e-9);
}

// On a run the boom crosses once: within 10 deg of dead aft it stays where it is, then crosses
// when the wind is clearly on the other side. Must fail: the bare leeward rule would have crossed
// at 179 deg.
TEST(StationKeeper, TheBoomCrossesOncePerGybe) {
  StationKeeper k({});
  auto o = seen(0.0, 0.0, 0.0);
  std::vector<double> awa = {160.0, 175.0, -179.0, 178.0, -175.0, -172.0, -165.0, -171.0};
  std::vector<int> side;
  for (double a : awa) {
    o.apparent_wind_angle_rad = deg2rad(a);
    side.push_back(static_cast<int>(core::sign(k.update(o, 0.05).sail_rad)));
  }
  EXPECT_EQ(side, (std::vector<int>{1, 1, 1, 1, 1, 1, -1, -1}));
  EXPECT_NE(side[2], -1);
}

// A boat heading `heading_deg` at `water` m/s through a current (cn, ce) (m/s), wind 6 m/s from
// the north: the log gives the speed through the water, the GPS the velocity over the ground.
boat::Observation in_current(double north, double east, double heading_deg, double water, double cn, double ce) {
  boat::Observation o = seen(north, east, heading_deg, 0.0, water);
  const double h = deg2rad(heading_deg);
  const double gn = water * std::cos(h) + cn, ge = water * std::sin(h) + ce;
  o.surge_mps = gn * std::cos(h) + ge * std::sin(h);
  o.sway_mps = -gn * std::sin(h) + ge * std::cos(h);
  o.speed_over_ground_mps = std::hypot(gn, ge);
  o.course_rad = std::atan2(ge, gn);
  return o;
}

StationKeeperParams hovering() {
  StationKeeperParams p;
  p.hover_radius_m = 8.0;
  p.hover_exit_m = 12.0;
  return p;
}

// Feeds the same observation for 200 s (the current's filter, 10 s, has settled to 1e-8).
boat::Command settle(StationKeeper& k, const boat::Observation& o) {
  boat::Command c{};
  for (int i = 0; i < 4000; ++i) c = k.update(o, 0.05);
  return c;
}

// A 0.3 m/s current setting east across a north wind: on the target the keeper heaves to
// heading west, stemming it, and eases the sheet 10 deg past the apparent wind while faster
// through the water than the 0.3 m/s that stems it (the sail then pulls nothing). Must fail:
// in still water there is nothing to stem and the racetrack's leg is sailed, sheet drawing.
TEST(StationKeeper, HeavesToAgainstACrossCurrent) {
  StationKeeper k(hovering());
  auto o = in_current(0.0, 0.0, 270.0, 0.6, 0.0, 0.3);
  o.apparent_wind_angle_rad = deg2rad(80.0);
  const auto cmd = settle(k, o);
  EXPECT_TRUE(k.memory().hovering);
  EXPECT_NEAR(k.memory().current_e, 0.3, 1e-6);
  EXPECT_NEAR(k.memory().current_n, 0.0, 1e-6);
  EXPECT_NEAR(core::rad2deg(core::wrap_2pi(k.memory().heading_d_rad)), 270.0, 1e-6);
  EXPECT_NEAR(core::rad2deg(cmd.sail_rad), 90.0, 1e-9);  // 80 + 10 deg: luffing
  // At the speed that stems it exactly, the sheet draws as on a leg (half the apparent angle).
  StationKeeper slow(hovering());
  auto s = in_current(0.0, 0.0, 270.0, 0.3, 0.0, 0.3);
  s.apparent_wind_angle_rad = deg2rad(80.0);
  EXPECT_NEAR(core::rad2deg(settle(slow, s).sail_rad), 40.0, 1e-5);
  StationKeeper still(hovering());
  const auto c = settle(still, in_current(0.0, 0.0, 270.0, 0.6, 0.0, 0.0));
  EXPECT_FALSE(still.memory().hovering);
  EXPECT_NE(core::rad2deg(core::wrap_2pi(still.memory().heading_d_rad)), 270.0);
  EXPECT_LT(std::abs(core::rad2deg(c.sail_rad)), 60.0);
}

// Off the target the hover aims across the current toward it: 5 m north of it the pull is
// 0.1/s x 5 m = 0.5 m/s, capped at 0.8 of the current (0.24 m/s) southward, so through the
// water it asks for (-0.24, -0.3): a heading of 231.3 deg. Past hover_exit_m (12 m) the racetrack
// takes over again.
TEST(StationKeeper, TheHoverPullsTowardTheTargetAndEndsFarOff) {
  StationKeeper k(hovering());
  settle(k, in_current(5.0, 0.0, 270.0, 0.3, 0.0, 0.3));
  ASSERT_TRUE(k.memory().hovering);
  EXPECT_NEAR(core::rad2deg(core::wrap_2pi(k.memory().heading_d_rad)),
              core::rad2deg(std::atan2(-0.3, -0.24)) + 360.0, 1e-3);
  k.update(in_current(11.0, 0.0, 270.0, 0.3, 0.0, 0.3), 0.05);
  EXPECT_TRUE(k.memory().hovering);  // between the 8 m entry and the 12 m exit
  k.update(in_current(13.0, 0.0, 270.0, 0.3, 0.0, 0.3), 0.05);
  EXPECT_FALSE(k.memory().hovering);
  EXPECT_EQ(k.memory().leg, -1);  // the racetrack resumes on the leg the heading (west) is on
}

// A hover cannot tack, so it is not begun where stemming the current means beating: a current
// setting straight downwind (stemming it is head to wind) or 45 deg off it (stemming it 45 deg
// off the wind, within hover_stem_min 65 deg), nor on the wrong tack. Upwind (stemming it is a
// run), it is, on either.
TEST(StationKeeper, NoHoverWhereStemmingTheCurrentIsABeat) {
  for (double toward : {180.0, 135.0, 225.0}) {
    StationKeeper k(hovering());
    const double t = deg2rad(toward);
    settle(k, in_current(0.0, 0.0, 90.0, 0.6, 0.3 * std::cos(t), 0.3 * std::sin(t)));
    EXPECT_FALSE(k.memory().hovering) << toward;
  }
  // Nor on the other tack: heading north-east, a current setting east is stemmed on port, so
  // the hover waits for the racetrack to bring the boat onto it rather than tack slowly.
  StationKeeper wrong(hovering());
  settle(wrong, in_current(0.0, 0.0, 60.0, 0.6, 0.0, 0.3));
  EXPECT_FALSE(wrong.memory().hovering);
  StationKeeper run(hovering());
  auto o = in_current(0.0, 0.0, 170.0, 0.6, 0.3, 0.0);
  o.apparent_wind_angle_rad = deg2rad(170.0);
  const auto cmd = settle(run, o);
  EXPECT_TRUE(run.memory().hovering);
  EXPECT_NEAR(off_wind_deg(run.memory().heading_d_rad, 0.0), 160.0, 1e-9);  // the run limit
  // Too fast on a run the sail cannot be eased past square: it is hauled in, here all the way.
  EXPECT_NEAR(cmd.sail_rad, 0.0, 1e-9);
}

// Memory restores: the same observations after a restore give the same commands.
TEST(StationKeeper, RestoreReplays) {
  StationKeeper a({}), b({});
  for (int i = 0; i < 50; ++i) a.update(seen(-3.0 + 0.1 * i, 0.2 * i, 80.0 + i, 10.0, 1.2, 5.0), 0.05);
  b.restore(a.memory());
  for (int i = 0; i < 50; ++i) {
    const auto o = seen(2.0 - 0.1 * i, 8.0 - 0.3 * i, 200.0 - i, 20.0, 1.0, -3.0);
    const auto ca = a.update(o, 0.05), cb = b.update(o, 0.05);
    EXPECT_EQ(ca.rudder_rad, cb.rudder_rad);
    EXPECT_EQ(ca.sail_rad, cb.sail_rad);
  }
}

// The same observation in a current (by its components): the velocity over the ground is the water's plus the
// current's (current_north, current_east in m/s).
boat::Observation with_current(double north, double east, double heading_deg, double current_north,
                             double current_east, double speed = 1.0) {
  auto o = seen(north, east, heading_deg, 0.0, speed);
  const double h = deg2rad(heading_deg);
  o.surge_mps = speed + current_north * std::cos(h) + current_east * std::sin(h);
  o.sway_mps = -current_north * std::sin(h) + current_east * std::cos(h);
  return o;
}

StationKeeperParams turning(double radius_m, double descent_s = 0.0) {
  StationKeeperParams p;
  p.turn_radius_m = radius_m;
  p.descent_lookahead_s = descent_s;
  return p;
}

// The leg ends where its turn, a 6.45 m circle, would reach as far as one begun on a beam reach at
// the leg's end (6 m): close hauled 6 m below leg +1's line (the end 6 + 0.5 x 6 = 9 m), heading
// 50 deg, 40 deg toward the tack's side, it runs R sin 40 = 4.15 m on, to 13.15 m. Must fail:
// without the turn's radius it tacks at 9 m.
TEST(StationKeeper, ALegPointingTowardItsTurnRunsOn) {
  StationKeeper k(turning(6.45)), plain({});
  for (int i = 0; i < 2; ++i)  // the second update finds the bow on the heading asked for
    for (auto* s : {&k, &plain}) s->update(with_current(-9.0, 0.0, 50.0, 0.0, 0.0), 0.05);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 50.0, 1e-9);
  EXPECT_TRUE(k.memory().on_leg);
  k.update(with_current(-9.0, 12.9, 50.0, 0.0, 0.0), 0.05);
  plain.update(with_current(-9.0, 9.2, 50.0, 0.0, 0.0), 0.05);
  EXPECT_EQ(k.memory().leg, 1);
  EXPECT_EQ(plain.memory().leg, -1);
  k.update(with_current(-9.0, 13.4, 50.0, 0.0, 0.0), 0.05);
  EXPECT_EQ(k.memory().leg, -1);
  // On a beam reach in still water it ends at 6 m, as without.
  StationKeeper beam(turning(6.45));
  beam.update(with_current(-3.0, 0.0, 90.0, 0.0, 0.0), 0.05);
  beam.update(with_current(-3.0, 5.9, 90.0, 0.0, 0.0), 0.05);
  EXPECT_EQ(beam.memory().leg, 1);
  beam.update(with_current(-3.0, 6.1, 90.0, 0.0, 0.0), 0.05);
  EXPECT_EQ(beam.memory().leg, -1);
}

// A current along the leg (0.3 m/s east, estimated from the velocities over the ground and through
// the water) carries the turn on over its quarter circle, (pi/2) 6.45 m / 1 m/s = 10.1 s: 3.0 m.
// The leg ends that much earlier, at 3.0 m. Must fail: without the radius, not before 6 m.
TEST(StationKeeper, ACurrentAlongTheLegEndsItEarlier) {
  StationKeeper k(turning(6.45)), plain({});
  for (auto* s : {&k, &plain}) s->update(with_current(-3.0, 0.0, 90.0, 0.0, 0.3), 0.05);
  EXPECT_NEAR(k.memory().current_e, 0.3, 1e-12);
  EXPECT_NEAR(k.memory().current_n, 0.0, 1e-12);
  k.update(with_current(-3.0, 2.8, 90.0, 0.0, 0.3), 0.05);
  EXPECT_EQ(k.memory().leg, 1);
  for (auto* s : {&k, &plain}) s->update(with_current(-3.0, 3.2, 90.0, 0.0, 0.3), 0.05);
  EXPECT_EQ(k.memory().leg, -1);
  EXPECT_EQ(plain.memory().leg, 1);
}

// 3 m upwind of leg +1's line with a 0.3 m/s current setting to leeward (south), the lookahead
// down onto the line is 6 + 45 x 0.3 = 19.5 m: a course atan(3 / 19.5) = 8.7 deg below the leg's.
// Must fail: the same current setting to windward leaves the 6 m lookahead (26.6 deg below).
TEST(StationKeeper, DescendsGentlyWhenTheCurrentSetsToLeeward) {
  StationKeeper down(turning(0.0, 45.0)), up(turning(0.0, 45.0));
  down.update(with_current(0.0, 0.0, 90.0, -0.3, 0.0), 0.05);
  up.update(with_current(0.0, 0.0, 90.0, 0.3, 0.0), 0.05);
  EXPECT_NEAR(core::rad2deg(down.memory().heading_d_rad), 90.0 + core::rad2deg(std::atan(3.0 / 19.5)), 1e-9);
  EXPECT_NEAR(core::rad2deg(up.memory().heading_d_rad), 90.0 + core::rad2deg(std::atan(3.0 / 6.0)), 1e-9);
}

// Paper 1's boat gets the turn's radius from its rudder, l4 / sin(sigma_sat) = 6.45 m, and the
// gentle descent; paper 2's keeps both off, its racetrack as before.
TEST(StationKeeper, TheFourDofBoatPlansItsTurns) {
  const auto four = io::load_scenario("station_keeper_4dof").controller.get<StationKeeperParams>();
  const auto three = io::load_scenario("station_keeper_3dof").controller.get<StationKeeperParams>();
  EXPECT_NEAR(four.turn_radius_m, 6.45, 0.01);
  EXPECT_EQ(four.descent_lookahead_s, 45.0);
  EXPECT_EQ(three.turn_radius_m, 0.0);
  EXPECT_EQ(three.descent_lookahead_s, 0.0);
  EXPECT_THROW(StationKeeper{turning(-1.0)}, core::InputError);
}

// The current estimate and the turn plan are in the memory: a restored keeper replays them.
TEST(StationKeeper, RestoreReplaysTheTurnPlan) {
  StationKeeper a(turning(6.45, 45.0)), b(turning(6.45, 45.0));
  for (int i = 0; i < 50; ++i) a.update(with_current(-3.0, 0.1 * i, 90.0, -0.2, 0.1 * std::sin(0.3 * i)), 0.05);
  b.restore(a.memory());
  for (int i = 0; i < 80; ++i) {
    const auto o = with_current(-3.5, 5.0 + 0.1 * i, 85.0 - i, -0.2, 0.3);
    const auto ca = a.update(o, 0.05), cb = b.update(o, 0.05);
    EXPECT_EQ(ca.rudder_rad, cb.rudder_rad);
  }
  EXPECT_EQ(a.memory().legs_sailed, b.memory().legs_sailed);
  EXPECT_GT(a.memory().legs_sailed, 0);
}


// Footing off to build way: 17 m downwind of leg +1's line the keeper asks for close hauled
// (50 deg off the wind from north); sliding at 35 deg of leeway at 0.8 m/s (the keel stalled)
// with foot_speed 2 m/s, the limit widens to 50 + (90 - 50)(1 - 0.8 / 2) = 74 deg, and stays
// widened (70 deg at 1 m/s) once the leeway is gone, until the boat makes 2 m/s. Must fail: with
// footing off (the default) the stalled boat is held close hauled.
TEST(StationKeeper, FootsOffWhenTheKeelStalls) {
  const auto stalled = [](double speed, double leeway_deg) {
    auto o = seen(-20.0, 0.0, 50.0, 0.0, speed);
    o.sway_water_mps = speed * std::tan(deg2rad(leeway_deg));
    return o;
  };
  StationKeeperParams p;
  p.foot_speed_mps = 2.0;
  StationKeeper k(p);
  k.update(stalled(0.8, 0.0), 0.05);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 50.0, 1e-9);
  EXPECT_FALSE(k.memory().footing);
  k.update(stalled(0.8, 35.0), 0.05);
  EXPECT_TRUE(k.memory().footing);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 74.0, 1e-9);
  k.update(stalled(1.0, 0.0), 0.05);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 70.0, 1e-9);
  k.update(stalled(2.0, 0.0), 0.05);
  EXPECT_FALSE(k.memory().footing);
  EXPECT_NEAR(core::rad2deg(k.memory().heading_d_rad), 50.0, 1e-9);
  StationKeeper off({});
  off.update(stalled(0.8, 35.0), 0.05);
  EXPECT_NEAR(core::rad2deg(off.memory().heading_d_rad), 50.0, 1e-9);
  // On paper 1's boat only; paper 2's keeps it off.
  EXPECT_EQ(io::load_scenario("station_keeper_4dof").controller.get<StationKeeperParams>().foot_speed_mps, 2.0);
  EXPECT_EQ(io::load_scenario("station_keeper_3dof").controller.get<StationKeeperParams>().foot_speed_mps, 0.0);
  p.foot_off_rad = p.run_limit_rad;
  EXPECT_THROW(StationKeeper{p}, core::InputError);
}

}  // namespace
}  // namespace leeway
