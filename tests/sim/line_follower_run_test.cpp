// The line follower in closed loop on both boats: a beat to a point 500 m dead upwind (tacks),
// a run to a point 500 m dead downwind (gybes), on paper 1's 4-DOF boat in NORSOK gusts and on
// paper 2's 3-DOF boat in a steady wind. Everything is measured from the recording as a referee
// would, not from the controller's own counters: a tack is the true wind changing sides across
// the bow, a gybe across the stern, a boom crossing the boom changing sides.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace leeway {
namespace {

using core::deg2rad;
using core::wrap_pi;

enum class Boat { k4Dof, k3Dof };
enum class Leg { kBeat, kRun };

struct Case {
  Boat boat = Boat::k4Dof;
  Leg leg = Leg::kBeat;
  double wind_mps = 5.0;         // U_m10 (4-DOF, NORSOK gusts) or the steady speed (3-DOF)
  double duration_s = 900.0;
  std::string controller_extra = {};  // more [controller] keys
  std::uint64_t seed = 1;
  bool from_rest_head_to_wind = false;  // start at rest 2 deg off the wind, not under way
  bool reach_east = false;  // beat only: the line runs east instead (a beam reach, wind from north)
};

constexpr double kLength = 500.0;  // the line from (0, 0) north to (500, 0)
constexpr double kCorridor = 40.0;

// The line runs north; the wind comes from north for a beat, from south for a run.
std::string scenario_text(const Case& c) {
  const bool beat = c.leg == Leg::kBeat;
  const std::string wind =
      c.boat == Boat::k4Dof
          ? fmt::format("model = \"norsok\"\nspeed_10m_mps = {}\nfrom_deg = {}\ngusts = true\n"
                        "direction_noise_deg_per_sqrt_s = 0.5\ndirection_limit_deg = 5.0\n",
                        c.wind_mps, beat ? 0.0 : 180.0)
          : fmt::format("model = \"scripted\"\nspeed_mps = {}\nfrom_deg = {}\n", c.wind_mps, beat ? 0.0 : 180.0);
  const std::string boat = c.boat == Boat::k4Dof ? "model = \"wille4dof\"\npreset = \"wille2017\"\n"
                                                 : "model = \"melin3dof\"\npreset = \"viel2018\"\n";
  return fmt::format(
      "[run]\nduration_s = {}\ndt_s = 0.01\ncontrol_dt_s = 0.1\nrecord_dt_s = 0.1\nseed = {}\n"
      "[boat]\n{}[initial]\nheading_deg = {}\nsurge_mps = {}\n[wind]\n{}"
      "[controller]\ntype = \"line_follower\"\na_north_m = 0.0\na_east_m = 0.0\nb_north_m = {}\n"
      "b_east_m = {}\ncorridor_m = {}\n{}",
      c.duration_s, c.seed, boat, c.from_rest_head_to_wind ? 2.0 : beat ? 315.0 : 20.0,
      c.from_rest_head_to_wind ? 0.0 : 1.5, wind, c.reach_east ? 0.0 : kLength, c.reach_east ? kLength : 0.0,
      kCorridor, c.controller_extra);
}

struct Track {
  bool failed = false;
  double reached_s = -1.0;     // first time past the perpendicular through b within the corridor
  int tacks = 0, gybes = 0;    // the true wind changing sides across the bow / the stern
  int boom_crossings = 0;      // the boom (sail) changing sides, 1 deg deadband
  double longest_in_irons_s = 0.0;  // longest stretch with the true wind within 30 deg of the bow
  double longest_later_s = 0.0;     // the same, leaving out a stretch from the start
  double until_s = 0.0;        // the counts are up to here: the reach, or the run's end
};

Track run(const Case& c) {
  const auto sc = io::parse_scenario(scenario_text(c), "line_follower_run_test");
  const auto r = sim::run_scenario(sc);
  Track t;
  t.failed = r.failed;
  // The wind's side changes only once it is 10 deg clear of the bow-stern line, so a boat
  // wobbling head to wind or dead downwind is not counted tacking or gybing at each wobble.
  int wind_side = 0, boom_side = 0;
  double irons_from = -1.0;
  const double tail = sc.run.record_dt_s;
  for (const auto& row : r.recording.rows) {
    const auto& o = row.obs;
    t.until_s = o.t_s;
    const double twa = wrap_pi(o.true_wind_from_rad - o.heading_rad);
    if (std::abs(std::sin(twa)) > std::sin(deg2rad(10.0))) {
      const int side = twa > 0.0 ? 1 : -1;
      if (wind_side != 0 && side != wind_side) (std::abs(twa) < core::kPi / 2 ? t.tacks : t.gybes)++;
      wind_side = side;
    }
    if (std::abs(o.sail_rad) > deg2rad(1.0)) {
      const int side = o.sail_rad > 0.0 ? 1 : -1;
      if (boom_side != 0 && side != boom_side) ++t.boom_crossings;
      boom_side = side;
    }
    if (std::abs(twa) < deg2rad(30.0)) {
      if (irons_from < 0.0) irons_from = o.t_s;
      t.longest_in_irons_s = std::max(t.longest_in_irons_s, o.t_s - irons_from + tail);
      if (irons_from > 0.0) t.longest_later_s = std::max(t.longest_later_s, o.t_s - irons_from + tail);
    } else {
      irons_from = -1.0;
    }
    if (o.north_m >= kLength && std::abs(o.east_m) <= kCorridor) {
      t.reached_s = o.t_s;
      break;
    }
  }
  return t;
}

std::string describe(const Case& c, const Track& t) {
  return fmt::format("{} {} {} m/s seed {}: reached {:.1f} s (VMG {:.2f} m/s), {} tacks, {} gybes, {} boom crossings, "
                     "longest in irons {:.1f} s",
                     c.boat == Boat::k4Dof ? "4-DOF" : "3-DOF", c.leg == Leg::kBeat ? "beat" : "run", c.wind_mps, c.seed,
                     t.reached_s, t.reached_s > 0 ? kLength / t.reached_s : 0.0, t.tacks, t.gybes,
                     t.boom_crossings, t.longest_in_irons_s);
}

// A beat dead upwind: the boat reaches b, tacking inside the corridor (the tack lines r / 2 =
// 20 m either side, about 40 m of the line per tack at 45 deg: 5 to 30 tacks for 500 m covers
// both boats and both winds), never more than 20 s in irons, and without a gybe.
bool beat_ok(const Track& t) {
  return !t.failed && t.reached_s > 0.0 && t.tacks >= 5 && t.tacks <= 30 && t.gybes == 0 &&
         t.longest_in_irons_s <= 20.0;
}

// A run dead downwind: the boat reaches b gybing between broad reaches, and the boom crosses
// exactly once per gybe.
bool run_ok(const Track& t) {
  return !t.failed && t.reached_s > 0.0 && t.gybes >= 2 && t.tacks == 0 && t.boom_crossings == t.gybes;
}

Track measured(const Case& c) {
  const Track t = run(c);
  std::printf("%s\n", describe(c, t).c_str());
  return t;
}

// A follower that pinches at 10 deg to the wind and never gives up stalls head to wind.
const std::string kPinching = "close_hauled_deg = 10.0\nin_irons_timeout_s = 600.0\n";
// The paper's law run dead downwind, with the boom always to leeward of the vane.
const std::string kDeadRun = "downwind_deg = 0.0\nby_the_lee_deg = 0.0\n";

TEST(LineFollowerRun, BeatsUpwindOnThe4DofBoatInGusts) {
  for (double u : {5.0, 8.0}) {
    const Case c{Boat::k4Dof, Leg::kBeat, u};
    const Track t = measured(c);
    EXPECT_TRUE(beat_ok(t)) << describe(c, t);
  }
  EXPECT_FALSE(beat_ok(measured({Boat::k4Dof, Leg::kBeat, 5.0, 900.0, kPinching})));
}

TEST(LineFollowerRun, BeatsUpwindOnThe3DofBoat) {
  for (double u : {5.0, 8.0}) {
    const Case c{Boat::k3Dof, Leg::kBeat, u};
    const Track t = measured(c);
    EXPECT_TRUE(beat_ok(t)) << describe(c, t);
  }
  EXPECT_FALSE(beat_ok(measured({Boat::k3Dof, Leg::kBeat, 5.0, 900.0, kPinching})));
}

// The same beats and runs on the 4-DOF boat in the gusts of seeds 2-8.
TEST(LineFollowerRun, BeatsAndRunsOnThe4DofBoatOverSeeds) {
  for (std::uint64_t seed = 2; seed <= 8; ++seed) {
    for (double u : {5.0, 8.0}) {
      Case beat{Boat::k4Dof, Leg::kBeat, u}, run{Boat::k4Dof, Leg::kRun, u};
      beat.seed = run.seed = seed;
      const Track b = measured(beat), r = measured(run);
      EXPECT_TRUE(beat_ok(b)) << "seed " << seed << ": " << describe(beat, b);
      EXPECT_TRUE(run_ok(r)) << "seed " << seed << ": " << describe(run, r);
    }
  }
}

// From rest head to wind the 4-DOF boat gathers no way for its first tacks: each fails, and the
// recovery (bear away, boom let out to leeward, rudder reversed astern, then gather way) brings
// it round. The stretch in irons at the start is the drift astern before the bow falls off; after
// it, no later stretch passes 15 s (the recovery's timeout is 14 s). Without the recovery, and
// without footing off for speed when slow (which alone gets it going, in 436 s), the boat never
// reaches b.
TEST(LineFollowerRun, RecoversFromFailedTacksOnThe4DofBoat) {
  Case c{Boat::k4Dof, Leg::kBeat, 5.0};
  c.from_rest_head_to_wind = true;
  const Track t = measured(c);
  EXPECT_GT(t.reached_s, 0.0) << describe(c, t);
  EXPECT_LE(t.longest_later_s, 15.0) << describe(c, t);
  std::printf("  longest in irons after the start: %.1f s\n", t.longest_later_s);
  c.controller_extra = "in_irons_timeout_s = 600.0\nfoot_deg = 0.0\n";
  EXPECT_LT(measured(c).reached_s, 0.0);
}

// A tack on the 3-DOF boat from close hauled (heading 315 deg, wind from north) onto a line that
// runs east, a beam reach: step 7 eases the sheet for the reach while the bow is still coming
// through the wind, where a sheet (it cannot back the sail) lets the sail lie slack along the
// wind; the boat, whose rudder force goes with the speed squared, then stopped head to wind
// (31.8 s within 30 deg of it with the follower before the fix). Held to half the apparent wind's angle the sail draws through the
// tack: at most the 20 s.
TEST(LineFollowerRun, TacksOntoAReachWithoutStallingOnThe3DofBoat) {
  Case c{Boat::k3Dof, Leg::kBeat, 5.0, 120.0};
  c.reach_east = true;
  const Track t = measured(c);
  EXPECT_FALSE(t.failed);
  EXPECT_EQ(t.tacks, 1) << describe(c, t);
  EXPECT_LE(t.longest_in_irons_s, 20.0) << describe(c, t);
  // The measure catches a stall: from rest head to wind (the known limit, model-notes 13) the
  // sail cannot draw and the boat drifts 36 s in irons before the bow falls off.
  Case rest{Boat::k3Dof, Leg::kBeat, 5.0, 120.0};
  rest.from_rest_head_to_wind = true;
  EXPECT_GT(measured(rest).longest_in_irons_s, 20.0);
}

TEST(LineFollowerRun, RunsDownwindOnThe4DofBoatInGusts) {
  for (double u : {5.0, 8.0}) {
    const Case c{Boat::k4Dof, Leg::kRun, u};
    const Track t = measured(c);
    EXPECT_TRUE(run_ok(t)) << describe(c, t);
  }
  const Track dead = measured({Boat::k4Dof, Leg::kRun, 5.0, 900.0, kDeadRun});
  EXPECT_FALSE(run_ok(dead));
  EXPECT_GT(dead.boom_crossings, dead.gybes + 2);  // the boom swings across with the yaw
}

TEST(LineFollowerRun, RunsDownwindOnThe3DofBoat) {
  for (double u : {5.0, 8.0}) {
    const Case c{Boat::k3Dof, Leg::kRun, u};
    const Track t = measured(c);
    EXPECT_TRUE(run_ok(t)) << describe(c, t);
  }
  EXPECT_FALSE(run_ok(measured({Boat::k3Dof, Leg::kRun, 5.0, 900.0, kDeadRun})));
}

}  // namespace
}  // namespace leeway
