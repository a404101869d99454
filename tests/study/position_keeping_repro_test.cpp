#include "leeway/study/position_keeping_repro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/sim/recorder.hpp"

namespace leeway {
namespace {

using study::KeepingRun;

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

std::string fixed(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

// All 6 wind cases x 4 starts, run once for the whole suite (about 2 s).
const std::vector<KeepingRun>& runs() {
  static const std::vector<KeepingRun> r = study::run_position_keeping();
  return r;
}

bool all_finite(const boat::Observation& o) {
  for (double x : {o.t_s, o.north_m, o.east_m, o.heading_rad, o.course_rad, o.speed_over_ground_mps,
                   o.surge_mps, o.sway_mps, o.surge_accel_mps2, o.yaw_rate_rps, o.apparent_wind_speed_mps,
                   o.apparent_wind_angle_rad, o.rudder_rad, o.sail_rad})
    if (!std::isfinite(x)) return false;
  return true;
}

// keeping_figures on a hand-made recording: first entry below d_T, the maximum and mean from
// there on (exits included), the last distance.
TEST(PositionKeepingRepro, KeepingFiguresOfAHandMadeRecording) {
  sim::Recording rec;
  const double track[][3] = {{0, 0, 20}, {1, 0, 8}, {2, 6, 0}, {3, 0, 7.5}, {4, 3, 4}, {5, 0, 2}};
  for (auto& p : track) {
    sim::Record r;
    r.obs.t_s = p[0];
    r.obs.north_m = p[1];
    r.obs.east_m = p[2];
    rec.rows.push_back(r);
  }
  const auto f = study::keeping_figures(rec, 7.0);
  EXPECT_TRUE(f.reached);
  EXPECT_EQ(f.time_to_reach_s, 2.0);
  EXPECT_DOUBLE_EQ(f.max_distance_after_entry_m, 7.5);
  EXPECT_DOUBLE_EQ(f.mean_distance_after_entry_m, (6.0 + 7.5 + 5.0 + 2.0) / 4.0);
  EXPECT_DOUBLE_EQ(f.final_distance_m, 2.0);
  EXPECT_FALSE(f.settled);  // the recording ends within 10 s of entry: nothing measured
  // Rows from 10 s after entry on: entry at 2 s, so 12 s (5 m) and 13 s (1 m) count, 11 s does not.
  sim::Recording longer = rec;
  for (auto [t, d] : {std::pair{11.0, 6.5}, {12.0, 5.0}, {13.0, 1.0}}) {
    sim::Record r;
    r.obs.t_s = t;
    r.obs.north_m = d;
    longer.rows.push_back(r);
  }
  const auto g = study::keeping_figures(longer, 7.0);
  EXPECT_TRUE(g.settled);
  EXPECT_DOUBLE_EQ(g.max_distance_settled_m, 5.0);
  const auto never = study::keeping_figures(rec, 1.0);
  EXPECT_FALSE(never.reached);
  EXPECT_EQ(never.max_distance_after_entry_m, 0.0);
}

// Section 5 as Leeway reproduces it: 24 runs, each a full 200 s, none failed, no NaN anywhere.
TEST(PositionKeepingRepro, AllRunsCompleteWithoutFailure) {
  const auto& r = runs();
  ASSERT_EQ(r.size(), 24u);
  for (const auto& run : r) {
    EXPECT_FALSE(run.failed) << "case " << run.wind_case << " " << run.start << ": " << run.failure;
    ASSERT_FALSE(run.recording.rows.empty());
    EXPECT_NEAR(run.recording.rows.back().obs.t_s, 200.0, 1e-9) << run.wind_case << " " << run.start;
    bool finite = true;
    for (const auto& row : run.recording.rows)
      finite = finite && all_finite(row.obs) && std::isfinite(row.command.rudder_rad) &&
               std::isfinite(row.command.sail_rad);
    EXPECT_TRUE(finite) << "case " << run.wind_case << " " << run.start;
  }
}

// The paper's claim, part 1: in every case the boat reaches the target area (d_T = 7 m) within
// the 200 s run, from every start (60 m downwind, upwind and to either side).
TEST(PositionKeepingRepro, EveryRunReachesTheTargetArea) {
  for (const auto& run : runs()) {
    EXPECT_TRUE(run.figures.reached) << "case " << run.wind_case << " " << run.start;
    EXPECT_LE(run.figures.time_to_reach_s, 200.0);
    RecordProperty("case" + std::to_string(run.wind_case) + "_" + run.start + "_time_to_reach_s",
                   fixed(run.figures.time_to_reach_s));
  }
}

// The paper's claim, part 2: once in, the boat stays. The bound is the target area
// itself, 7.0 m, from the first entry on, in every case from every start. The paper's 6.4 m
// cannot hold from the entry itself (the boat enters at 7 m); it is held from 10 s after entry
// on (docs/reproductions.md). Case 6 (30 deg direction swings at 1 Hz) is the one that needs
// eq 20's sheet paid out (see tests/control/position_keeping_test.cpp).
TEST(PositionKeepingRepro, StaysInTheTargetAreaAfterEntryAndWithin6_4mOnceSettledInEveryCase) {
  double worst_all = 0.0, worst_settled = 0.0;
  for (const auto& run : runs()) {
    const double worst = run.figures.max_distance_after_entry_m;
    RecordProperty("case" + std::to_string(run.wind_case) + "_" + run.start + "_max_after_entry_m", fixed(worst));
    ASSERT_TRUE(std::isfinite(worst));
    EXPECT_GT(worst, 0.0) << "case " << run.wind_case << " " << run.start;  // it entered
    EXPECT_LE(worst, 7.0) << "case " << run.wind_case << " " << run.start;
    worst_all = std::max(worst_all, worst);
    // Once settled (10 s after entry), inside the paper's 6.4 m; measured 6.34 m at worst, so the
    // bound leaves 0.06 m for a change in the plant or the integration to show itself.
    ASSERT_TRUE(run.figures.settled) << "case " << run.wind_case << " " << run.start;
    EXPECT_LE(run.figures.max_distance_settled_m, 6.4) << "case " << run.wind_case << " " << run.start;
    worst_settled = std::max(worst_settled, run.figures.max_distance_settled_m);
  }
  RecordProperty("worst_m", fixed(worst_all));
  RecordProperty("worst_settled_m", fixed(worst_settled));
}

// With the wind steady in direction (cases 1-3: along the east-west axis), the north and south
// starts are mirror images about the wind's axis (north -> -north, heading theta -> pi - theta):
// the closed-loop runs, branch decisions included, mirror to rounding. Not for the whole 200 s:
// once the boat hovers head to wind at v ~ 0, section 4.3's step 4 switches between eqs 19-20
// and 21-22 on the sign of v, a discontinuous law that amplifies rounding differences (1e-14 on
// the approach) by about tenfold every 10 s of holding, and past 160-190 s a switch flips (the
// runs then differ by 0.6 rad of rudder). So: 1e-9 over the first 100 s (the approach and at
// least 30 s of holding; measured at most 7e-11), and the same first entry into the target area.
TEST(PositionKeepingRepro, NorthAndSouthStartsMirrorForTheFirst100sInASteadyDirection) {
  for (int c = 1; c <= 3; ++c) {
    const KeepingRun *north = nullptr, *south = nullptr;
    for (const auto& run : runs())
      if (run.wind_case == c) {
        if (run.start == "north") north = &run;
        if (run.start == "south") south = &run;
      }
    ASSERT_TRUE(north && south);
    ASSERT_EQ(north->recording.rows.size(), south->recording.rows.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < north->recording.rows.size(); ++i) {
      const auto& a = north->recording.rows[i].obs;
      const auto& b = south->recording.rows[i].obs;
      if (a.t_s > 100.0) break;
      worst = std::max({worst, std::abs(a.north_m + b.north_m), std::abs(a.east_m - b.east_m),
                        std::abs(core::wrap_pi(a.heading_rad + b.heading_rad - core::kPi)),
                        std::abs(a.surge_mps - b.surge_mps), std::abs(a.sway_mps + b.sway_mps),
                        std::abs(a.rudder_rad + b.rudder_rad), std::abs(a.sail_rad + b.sail_rad)});
    }
    RecordProperty("case" + std::to_string(c) + "_north_south_mirror_100s", sci(worst));
    EXPECT_LE(worst, 1e-9) << "case " << c;
    EXPECT_EQ(north->figures.time_to_reach_s, south->figures.time_to_reach_s) << c;
  }
}

// Determinism: the same 24 runs, run again, give the same doubles at every recorded row (position,
// heading, speed and both commands) and the same figures.
TEST(PositionKeepingRepro, RunsAreDeterministic) {
  const auto again = study::run_position_keeping();
  ASSERT_EQ(again.size(), runs().size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    const auto& x = again[i].recording.rows;
    const auto& y = runs()[i].recording.rows;
    ASSERT_EQ(x.size(), y.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const auto &a = x[k].obs, &b = y[k].obs;
      if (a.north_m != b.north_m || a.east_m != b.east_m || a.heading_rad != b.heading_rad ||
          a.surge_mps != b.surge_mps || x[k].command.rudder_rad != y[k].command.rudder_rad ||
          x[k].command.sail_rad != y[k].command.sail_rad)
        ++differ;
    }
    EXPECT_EQ(differ, 0u) << "case " << again[i].wind_case << " " << again[i].start;
    EXPECT_EQ(again[i].figures.time_to_reach_s, runs()[i].figures.time_to_reach_s);
    EXPECT_EQ(again[i].figures.max_distance_after_entry_m, runs()[i].figures.max_distance_after_entry_m);
    EXPECT_EQ(again[i].figures.final_distance_m, runs()[i].figures.final_distance_m);
  }
}

}  // namespace
}  // namespace leeway
