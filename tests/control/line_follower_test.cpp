#include "leeway/control/line_follower.hpp"

#include <cmath>
#include <type_traits>

#include <gtest/gtest.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace leeway {
namespace {

using control::LineFollower;
using control::LineFollowerParams;
using control::Manoeuvre;
using control::SailActuator;
using core::deg2rad;
using core::kPi;
using core::wrap_pi;

// A line 1 km north from the origin; r = 40 m, so q switches beyond 20 m.
LineFollowerParams params(SailActuator actuator = SailActuator::kSheet) {
  LineFollowerParams p;
  p.line = {{0.0, 0.0}, {1000.0, 0.0}};
  p.corridor_m = 40.0;
  p.sail_actuator = actuator;
  return p;
}

// What the sensors report: the boat at (north, east) with a heading and forward speed, the true
// wind from `wind_from_deg`; the apparent wind is worked out from them as a vane would see it.
boat::Observation seen(double north, double east, double heading_deg, double wind_from_deg = 0.0,
                       double speed = 2.0, double sail_deg = 0.0) {
  boat::Observation o;
  o.north_m = north;
  o.east_m = east;
  o.heading_rad = core::wrap_2pi(deg2rad(heading_deg));
  o.surge_mps = o.surge_water_mps = speed;
  o.true_wind_speed_mps = 5.0;
  o.true_wind_from_rad = core::wrap_2pi(deg2rad(wind_from_deg));
  // Apparent wind in the body frame (x forward, y starboard), blowing toward: true less boat.
  const double rel_toward = o.true_wind_from_rad + kPi - o.heading_rad;
  const double wx = 5.0 * std::cos(rel_toward) - speed, wy = 5.0 * std::sin(rel_toward);
  o.apparent_wind_speed_mps = std::hypot(wx, wy);
  o.apparent_wind_angle_rad = wrap_pi(std::atan2(wy, wx) + kPi);
  o.sail_rad = deg2rad(sail_deg);
  return o;
}

void expect_angle(double got, double want, double tol = 1e-9) {
  EXPECT_NEAR(wrap_pi(got - want), 0.0, tol)
      << "got " << core::rad2deg(got) << " deg, want " << core::rad2deg(want);
}

TEST(LineFollower, MemoryIsTriviallyCopyableAndNamesAreDistinct) {
  static_assert(std::is_trivially_copyable_v<LineFollower::Memory>);
  EXPECT_STREQ(control::to_string(Manoeuvre::kSail), "sail");
  EXPECT_STREQ(control::to_string(Manoeuvre::kGybeTurn), "gybe_turn");
}

TEST(LineFollower, RejectsADegenerateLineAndParametersOutOfRange) {
  EXPECT_NO_THROW(LineFollower{params()});
  auto p = params();
  p.line.b = p.line.a;
  EXPECT_THROW(LineFollower{p}, core::InputError);
  p = params();
  p.corridor_m = 0.0;
  EXPECT_THROW(LineFollower{p}, core::InputError);
  p = params();
  p.close_hauled_rad = kPi / 2;
  EXPECT_THROW(LineFollower{p}, core::InputError);
  p = params();
  p.gybe_sheet_rad = p.sail_max_rad + 0.1;
  EXPECT_THROW(LineFollower{p}, core::InputError);
}

TEST(LineFollower, CrossTrackErrorIsPositiveToStarboard) {
  const mission::Segment north{{0, 0}, {100, 0}}, west{{0, 0}, {0, -100}};
  EXPECT_DOUBLE_EQ(control::cross_track_error(north, 50, 7), 7.0);   // east of a line north
  EXPECT_DOUBLE_EQ(control::cross_track_error(north, 50, -7), -7.0);
  EXPECT_DOUBLE_EQ(control::cross_track_error(west, 7, -50), 7.0);   // north of a line west
}

// Step 4 on a line across the wind (wind from north, line east): the heading closes the line at
// gamma_inf from far away and lies along it on it; step 6's rudder turns toward it.
TEST(LineFollower, Step4HeadingAttractedToTheLineAndStep6RudderSign) {
  auto p = params();
  p.line = {{0, 0}, {0, 1000}};  // east
  LineFollower f(p);
  f.update(seen(0, 100, 90), 0.1);
  expect_angle(f.desired_heading(), kPi / 2);
  f.update(seen(-400, 100, 90), 0.1);  // 400 m south: to starboard of a line east, e = +400
  expect_angle(f.desired_heading(), kPi / 2 - (2 * p.incidence_rad / kPi) * std::atan(10.0));
  EXPECT_GT(f.desired_heading(), 0.0);  // closing toward north-east
  // Heading east while theta_bar is about 48 deg: to starboard of it, so positive rudder (port).
  const auto c = f.update(seen(-400, 100, 90), 0.1);
  EXPECT_NEAR(c.rudder_rad, p.rudder_max_rad * std::sin(kPi / 2 - f.desired_heading()), 1e-9);
  EXPECT_GT(c.rudder_rad, 0.0);
  // More than 90 deg off: full rudder, the shorter way round.
  const auto full = f.update(seen(-400, 100, 200), 0.1);
  EXPECT_DOUBLE_EQ(full.rudder_rad, p.rudder_max_rad);
}

// Step 5: the line dead upwind, so close hauled on the tack the boat is on: theta_bar =
// wind_from - q zeta, q = +1 with the wind from starboard. The sheet of step 7 close hauled is
// (pi / 4)(1 - cos zeta); a broad reach eases it out to (pi / 4)(1 + cos zeta_down).
TEST(LineFollower, Step5CloseHauledOnTheTackAndStep7Sheet) {
  LineFollower f(params());
  const auto c = f.update(seen(0, 0, 315), 0.1);
  EXPECT_EQ(f.tack(), 1);
  expect_angle(f.desired_heading(), -kPi / 4);
  EXPECT_NEAR(c.rudder_rad, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(c.sail_rad), kPi / 4 * (1 - std::cos(kPi / 4)), 1e-9);
  LineFollower run(params());
  const auto d = run.update(seen(0, 0, 20, 180.0), 0.1);  // line dead downwind
  EXPECT_EQ(run.tack(), -1);  // wind from the starboard quarter: theta_bar = psi + zeta_down
  expect_angle(run.desired_heading(), deg2rad(20.0));
  EXPECT_NEAR(std::abs(d.sail_rad), kPi / 4 * (1 + std::cos(deg2rad(20.0))), 1e-9);
}

// On the boom servo the sheet becomes a boom angle to leeward, no wider than the apparent wind
// less boom_attack: close hauled with 30 deg of attack asked, the boom goes to |awa| - 30 deg.
TEST(LineFollower, SheetToBoomOnTheLeewardSideWithinTheAttack) {
  auto p = params(SailActuator::kBoom);
  const auto o = seen(0, 0, 315);  // wind from the starboard bow: boom to port
  EXPECT_NEAR(LineFollower(p).update(o, 0.1).sail_rad, kPi / 4 * (1 - std::cos(kPi / 4)), 1e-9);
  p.boom_attack_rad = deg2rad(30.0);
  const double widest = std::abs(o.apparent_wind_angle_rad) - p.boom_attack_rad;
  ASSERT_LT(widest, kPi / 4 * (1 - std::cos(kPi / 4)));
  EXPECT_NEAR(LineFollower(p).update(o, 0.1).sail_rad, widest, 1e-9);
  const auto port = seen(0, 0, 45);  // wind from the port bow: boom to starboard
  EXPECT_LT(LineFollower(p).update(port, 0.1).sail_rad, 0.0);
}

// Step 2's hysteresis: driving e back and forth across the line, and across the r / 2 edge,
// flips q once at most; a boat that goes from one side of the corridor to the other must flip it.
TEST(LineFollower, TackHysteresisDoesNotChatterAtTheCorridorEdge) {
  LineFollower f(params());
  f.update(seen(0, -25, 45), 0.1);  // 25 m to port: q = -1
  ASSERT_EQ(f.tack(), -1);
  int flips = 0, q = f.tack();
  for (int i = 0; i < 200; ++i) {
    f.update(seen(i, (i % 2 ? 19.0 : -19.0), 45), 0.1);  // either side of the line, inside r / 2
    flips += f.tack() != q;
    q = f.tack();
  }
  EXPECT_EQ(flips, 0);
  for (int i = 0; i < 200; ++i) {
    f.update(seen(i, (i % 2 ? 19.9 : 20.1), 315), 0.1);  // about the r / 2 edge
    flips += f.tack() != q;
    q = f.tack();
  }
  EXPECT_EQ(flips, 1);  // to q = +1 the first time beyond 20 m, and kept
  EXPECT_EQ(f.tack(), 1);
  // The case that must flip: from beyond r / 2 to starboard to beyond it to port.
  f.update(seen(0, -21, 315), 0.1);
  EXPECT_EQ(f.tack(), -1);
}

// A tack is a manoeuvre: it lasts until the heading is near the new close-hauled course, and a
// boat stuck head to wind beyond the timeout bears away on the side the wind is on to a beam
// reach, then tries again.
TEST(LineFollower, TackAndRecoveryFromIrons) {
  auto p = params();
  LineFollower f(p);
  f.update(seen(0, -25, 45), 0.1);  // q = -1, close hauled on port tack (heading 45)
  f.update(seen(10, 25, 45), 0.1);  // now 25 m to starboard: q = +1, tack to 315
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kTack);
  expect_angle(f.desired_heading(), -kPi / 4);
  // Stuck head to wind with the wind a little on starboard: the tack goes on until the timeout,
  double t = 0.0;
  while (t < p.in_irons_timeout_s - 0.15) {
    f.update(seen(10, 25, 355, 0.0, 0.0), 0.1);
    t += 0.1;
  }
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kTack);  // must not give up early
  f.update(seen(10, 25, 355, 0.0, 0.0), 0.1);
  f.update(seen(10, 25, 355, 0.0, 0.0), 0.1);
  ASSERT_EQ(f.manoeuvre(), Manoeuvre::kRecover);
  EXPECT_EQ(f.memory().failed_tacks, 1);
  expect_angle(f.desired_heading(), -kPi / 2);  // wind from starboard: beam reach heading west
  // After recover_s on the beam reach, back to sailing; already on the new tack, no tack needed.
  for (t = 0.0; t < p.recover_s + 0.05; t += 0.1) f.update(seen(10, 25, 270, 0.0, 2.0), 0.1);
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kSail);
  expect_angle(f.desired_heading(), -kPi / 4);
  // A tack that completes is counted.
  f.update(seen(10, -25, 315), 0.1);  // q = -1 again: tack to 45
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kTack);
  f.update(seen(10, -25, 40), 0.1);
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kSail);
  EXPECT_EQ(f.memory().tacks, 1);
}

// A tack waits for way on: too slow through the water, the boat stays close hauled on the tack it
// is on; fast enough, it tacks; slow for 3 recover_s, it tacks anyway. The case that must fail:
// tack_speed_mps = 0 (the test above) tacks at once, at any speed.
TEST(LineFollower, ATackWaitsForWayOn) {
  auto p = params();
  p.tack_speed_mps = 1.5;
  LineFollower f(p);
  f.update(seen(0, -25, 45, 0.0, 2.0), 0.1);    // q = -1, close hauled on port tack (heading 45)
  f.update(seen(10, 25, 45, 0.0, 1.0), 0.1);    // q = +1 wanted, but at 1 m/s
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kSail);
  expect_angle(f.desired_heading(), kPi / 4);  // close hauled on the tack it is on
  f.update(seen(11, 25, 45, 0.0, 1.6), 0.1);    // way on: tack to 315
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kTack);
  expect_angle(f.desired_heading(), -kPi / 4);

  LineFollower slow(p);
  slow.update(seen(0, -25, 45, 0.0, 1.0), 0.1);
  double t = 0.0;
  for (; t < 3.0 * p.recover_s - 0.15; t += 0.1) slow.update(seen(10, 25, 45, 0.0, 1.0), 0.1);
  EXPECT_EQ(slow.manoeuvre(), Manoeuvre::kSail);
  slow.update(seen(10, 25, 45, 0.0, 1.0), 0.1);
  slow.update(seen(10, 25, 45, 0.0, 1.0), 0.1);
  EXPECT_EQ(slow.manoeuvre(), Manoeuvre::kTack);  // waited 30 s: tacks anyway
}

// The gybe schedule on the boom servo: hold the old broad reach while the boom comes in to the
// gybe sheet, then turn with the boom sheeted in; the boom crosses once even when the wind
// swings back and forth across the stern; eased out on the new side once on the new course.
TEST(LineFollower, GybeScheduleTheBoomCrossesOnce) {
  auto p = params(SailActuator::kBoom);
  p.sail_max_rad = deg2rad(85.0);
  LineFollower f(p);
  const double wind = 180.0;  // the line runs dead downwind
  auto c = f.update(seen(0, -25, 20, wind, 2.0, 60.0), 0.1);  // q = -1: wind on the starboard quarter
  ASSERT_EQ(f.manoeuvre(), Manoeuvre::kSail);
  EXPECT_GT(c.sail_rad, deg2rad(30.0));  // boom to port, eased
  c = f.update(seen(10, 25, 20, wind, 2.0, 60.0), 0.1);  // 25 m to starboard: q = +1, gybe to 340
  ASSERT_EQ(f.manoeuvre(), Manoeuvre::kGybeSheetIn);
  expect_angle(f.desired_heading(), deg2rad(20.0));  // the old course held
  EXPECT_NEAR(c.sail_rad, p.gybe_sheet_rad, 1e-12);
  c = f.update(seen(10, 25, 20, wind, 2.0, 11.0), 0.1);  // boom in: turn
  ASSERT_EQ(f.manoeuvre(), Manoeuvre::kGybeTurn);
  expect_angle(f.desired_heading(), deg2rad(-20.0));
  EXPECT_GT(c.rudder_rad, 0.0);  // to port, the stern through the wind
  // The stern swings through the wind, and the wind back and forth across it.
  int crossings = 0;
  double side = 1.0;
  for (double h : {5.0, -3.0, 4.0, -4.0, 3.0, -2.0}) {
    c = f.update(seen(10, 25, h, wind, 2.0, core::rad2deg(c.sail_rad)), 0.1);
    EXPECT_EQ(f.manoeuvre(), Manoeuvre::kGybeTurn);
    EXPECT_LE(std::abs(c.sail_rad), p.gybe_sheet_rad + 1e-12);
    if (core::sign(c.sail_rad) != side) ++crossings;
    side = core::sign(c.sail_rad);
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_LT(side, 0.0);  // the wind from the port quarter now: boom to starboard
  c = f.update(seen(10, 25, -18, wind, 2.0, -10.0), 0.1);
  EXPECT_EQ(f.manoeuvre(), Manoeuvre::kSail);
  EXPECT_EQ(f.memory().gybes, 1);
  EXPECT_LT(c.sail_rad, -deg2rad(30.0));  // eased out on the new side
}

// Outside a gybe the boom stays on its side until the apparent wind is more than by_the_lee on
// it (a dead run's yaw does not swing it across); a boom that followed the leeward side of the
// vane at every reading would cross at each swing.
TEST(LineFollower, BoomHoldsItsSideByTheLee) {
  auto p = params(SailActuator::kBoom);
  p.line = {{0, 0}, {-1000, 0}};  // dead downwind with the wind from north
  p.downwind_rad = 0.0;           // a follower that runs dead downwind, to swing the stern about
  LineFollower f(p);
  auto c = f.update(seen(0, 0, 178, 0.0, 0.5), 0.1);  // the wind 2 deg on the port quarter
  const double side = core::sign(c.sail_rad);
  for (double h : {182.0, 176.0, 184.0, 179.0, 185.0}) {  // within by_the_lee = 10 deg
    c = f.update(seen(0, 0, h, 0.0, 0.5), 0.1);
    EXPECT_EQ(core::sign(c.sail_rad), side) << h;
  }
  c = f.update(seen(0, 0, 195, 0.0, 0.5), 0.1);  // 15 deg by the lee: over it goes
  EXPECT_EQ(core::sign(c.sail_rad), -side);
}

TEST(LineFollower, MemoryRestoresTheSameCommands) {
  LineFollower a(params());
  a.update(seen(0, -25, 45), 0.1);
  a.update(seen(10, 25, 45), 0.1);
  LineFollower b(params());
  b.restore(a.memory());
  const auto ca = a.update(seen(12, 24, 20), 0.1), cb = b.update(seen(12, 24, 20), 0.1);
  EXPECT_EQ(ca.rudder_rad, cb.rudder_rad);
  EXPECT_EQ(ca.sail_rad, cb.sail_rad);
  EXPECT_EQ(a.manoeuvre(), b.manoeuvre());
}

// The loader: actuator kind and limits from the boat, a sheet refused on the boom-servo boat.
TEST(LineFollower, ReaderTakesItsDefaultsFromThePlant) {
  const std::string base =
      "[run]\nduration_s = 1\n[boat]\nmodel = \"{}\"\npreset = \"{}\"\n[wind]\nmodel = \"scripted\"\n"
      "speed_mps = 5\nfrom_deg = 0\n[controller]\ntype = \"line_follower\"\n";
  const auto load = [&](const char* model, const char* preset, const std::string& extra = "") {
    std::string text = base;
    text.replace(text.find("{}"), 2, model);
    text.replace(text.find("{}"), 2, preset);
    return io::parse_scenario(text + extra, "test").controller.get<LineFollowerParams>();
  };
  const auto m3 = load("melin3dof", "viel2018");
  EXPECT_EQ(m3.sail_actuator, SailActuator::kSheet);
  EXPECT_NEAR(m3.rudder_max_rad, kPi / 4, 1e-9);
  EXPECT_NEAR(m3.sail_max_rad, kPi / 2, 1e-9);
  EXPECT_NEAR(m3.close_hauled_rad, deg2rad(40.0), 1e-9);
  EXPECT_EQ(m3.boom_attack_rad, 0.0);
  EXPECT_FALSE(m3.astern_rudder_reversal);
  EXPECT_EQ(m3.tack_speed_mps, 0.5);
  const auto w4 = load("wille4dof", "wille2017");
  EXPECT_EQ(w4.sail_actuator, SailActuator::kBoom);
  EXPECT_NEAR(w4.rudder_max_rad, deg2rad(35.0), 1e-9);
  EXPECT_NEAR(w4.sail_max_rad, deg2rad(85.0), 1e-9);
  EXPECT_NEAR(w4.close_hauled_rad, deg2rad(45.0), 1e-9);
  EXPECT_NEAR(w4.boom_attack_rad, deg2rad(30.0), 1e-9);
  EXPECT_TRUE(w4.astern_rudder_reversal);
  EXPECT_EQ(w4.tack_speed_mps, 1.5);
  EXPECT_NEAR(w4.irons_boom_rad, deg2rad(85.0), 1e-9);
  EXPECT_NEAR(w4.irons_out_rad, deg2rad(90.0), 1e-9);
  EXPECT_NEAR(w4.foot_rad, deg2rad(45.0), 1e-9);
  EXPECT_NEAR(m3.irons_out_rad, deg2rad(30.0), 1e-9);  // paper 2's boat as before
  EXPECT_EQ(m3.foot_rad, 0.0);
  EXPECT_TRUE(w4.slow_recovery);
  EXPECT_FALSE(m3.slow_recovery);
  EXPECT_THROW(load("wille4dof", "wille2017", "sail_actuator = \"sheet\"\n"), core::InputError);
  EXPECT_THROW(load("melin3dof", "viel2018", "b_north_m = 0.0\n"), core::InputError);  // a = b
}

// In irons the boom is let out on the side it takes on the tack recovered to (to port with the
// wind to come from starboard), not backed to windward; out until the bow is irons_out off.
TEST(LineFollower, InIronsTheBoomGoesOutToLeewardOfTheTackToCome) {
  auto p = params(SailActuator::kBoom);
  p.irons_out_rad = kPi / 2;
  LineFollower f(p);
  boat::Command c{};
  for (double t = 0.0; t < p.in_irons_timeout_s + 0.2; t += 0.1) c = f.update(seen(10, 0, 355, 0.0, 0.0), 0.1);
  ASSERT_EQ(f.manoeuvre(), Manoeuvre::kRecover);  // wind 5 deg on starboard: recover_side +1
  EXPECT_NEAR(c.sail_rad, p.irons_boom_rad, 1e-12);
  EXPECT_NEAR(c.rudder_rad, p.rudder_max_rad, 1e-12);  // full port helm, toward heading 270
  c = f.update(seen(10, 0, 300, 0.0, 0.0), 0.1);     // 60 deg off: still out
  EXPECT_NEAR(c.sail_rad, p.irons_boom_rad, 1e-12);
  c = f.update(seen(10, 0, 265, 0.0, 0.5), 0.1);     // past the beam: trimmed again
  EXPECT_LT(c.sail_rad, p.irons_boom_rad - deg2rad(10.0));
}

// Paper 1's boat with the realistic preset (weather helm, issue 13) started head to wind at
// 0.5 m/s in 5 m/s of gusty wind: out of irons (the true wind more than 60 deg off the bow)
// within 30 s, i.e. the 14 s in-irons timeout and 16 s to turn astern with the boom out (measured
// 22.5-23.8 s over seeds 1-4). The case that must fail: the boom held on the centreline
// (irons_boom_deg = 0, the sheet not let go) lies head to wind for the whole minute, as the boom
// backed to windward did (docs/model-notes.md, "Getting out of irons").
double time_out_of_irons(int seed, const std::string& irons_boom_deg) {
  const auto sc = io::load_scenario(
      "line_follower_beat", {"boat.preset=wille2017_dsyhs", "initial.heading_deg=0", "initial.surge_mps=0.5",
                             "run.duration_s=60", "run.record_dt_s=0.1", "run.seed=" + std::to_string(seed),
                             "controller.irons_boom_deg=" + irons_boom_deg});
  const auto run = sim::run_scenario(sc);
  EXPECT_FALSE(run.failed) << run.failure;
  for (const auto& row : run.recording.rows)
    if (std::abs(wrap_pi(row.obs.true_wind_from_rad - row.obs.heading_rad)) > deg2rad(60.0)) return row.obs.t_s;
  return INFINITY;
}

TEST(LineFollowerClosedLoop, RealisticPresetGetsOutOfIrons) {
  for (int seed = 1; seed <= 4; ++seed) EXPECT_LT(time_out_of_irons(seed, "85"), 30.0) << "seed " << seed;
  EXPECT_EQ(time_out_of_irons(1, "0"), INFINITY);
}

}  // namespace
}  // namespace leeway
