// Leeway's station keeper in whole runs on both boats (docs/missions.md, "Station keeper"): from
// 16 seeded starts (bearing, distance 30-120 m, heading and wind direction at random, a 0.3 m/s
// current in half of them) it reaches the 15 m area and never leaves it once inside; and the WRSC
// station-keeping rule previewed (mean distance over 300 s from the first time within 15 m) with
// a 0.3 m/s current from each of 4 directions, 8 seeds.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace leeway {
namespace {

constexpr double kRadius = 15.0;   // the area, and the WRSC rule's 15 m
constexpr double kWindow = 300.0;  // the WRSC rule's 5 minutes (s)

struct Hold {
  bool failed = false;
  double reach_s = -1.0;     // first time within kRadius (s); -1: never
  double max_after = 0.0;    // the farthest from the target after that (m)
  double mean_after = 0.0;   // the mean distance after that (m)
  double wrsc_mean = 0.0;    // the mean distance over kWindow from reach_s (m)
  double wrsc_out = 0.0;     // the share of that window farther than kRadius
  bool window_full = false;  // the run lasted the whole window
};

Hold measure(const sim::ScenarioResult& r) {
  Hold h;
  h.failed = r.failed;
  double sum = 0.0, wsum = 0.0;
  int n = 0, wn = 0, wout = 0;
  for (const auto& row : r.recording.rows) {
    const double d = std::hypot(row.obs.north_m, row.obs.east_m);
    if (h.reach_s < 0.0 && d <= kRadius) h.reach_s = row.obs.t_s;
    if (h.reach_s < 0.0) continue;
    h.max_after = std::max(h.max_after, d);
    sum += d;
    ++n;
    if (row.obs.t_s < h.reach_s + kWindow) {
      wsum += d;
      ++wn;
      wout += d > kRadius;
    } else {
      h.window_full = true;
    }
  }
  if (n) h.mean_after = sum / n;
  if (wn) h.wrsc_mean = wsum / wn, h.wrsc_out = double(wout) / wn;
  return h;
}

Hold run(const std::string& scenario, const std::vector<std::string>& overrides) {
  return measure(sim::run_scenario(io::load_scenario(scenario, overrides)));
}

// One start: where, facing what, in which wind and current.
struct Start {
  double bearing_deg, distance_m, heading_deg, wind_from_deg, current_toward_deg;
  bool current;
};

std::vector<Start> starts(unsigned seed, int n) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> deg(0.0, 360.0), dist(30.0, 120.0);
  std::vector<Start> out;
  for (int i = 0; i < n; ++i) out.push_back({deg(g), dist(g), deg(g), deg(g), deg(g), i % 2 == 1});
  return out;
}

std::vector<std::string> overrides(const Start& s, int seed) {
  const double b = s.bearing_deg * M_PI / 180.0;
  return {fmt::format("initial.north_m={}", s.distance_m * std::cos(b)),
          fmt::format("initial.east_m={}", s.distance_m * std::sin(b)),
          fmt::format("initial.heading_deg={}", s.heading_deg),
          fmt::format("wind.from_deg={}", s.wind_from_deg),
          fmt::format("current.speed_mps={}", s.current ? 0.3 : 0.0),
          fmt::format("current.toward_deg={}", s.current_toward_deg),
          fmt::format("run.seed={}", seed)};
}

struct Summary {
  int reached = 0, left = 0, failed = 0;
  double worst_max = 0.0, mean_of_means = 0.0, worst_mean = 0.0;
};

// The 16 starts for one boat and wind; every run lasts 600 s.
Summary sixteen_starts(const std::string& scenario, std::vector<std::string> extra, const char* label) {
  Summary s;
  const auto st = starts(2026, 16);
  for (int i = 0; i < 16; ++i) {
    auto o = overrides(st[i], i + 1);
    o.insert(o.end(), extra.begin(), extra.end());
    const Hold h = run(scenario, o);
    s.failed += h.failed;
    if (h.reach_s < 0.0) continue;
    ++s.reached;
    s.left += h.max_after > kRadius;
    s.worst_max = std::max(s.worst_max, h.max_after);
    s.mean_of_means += h.mean_after / 16.0;
    s.worst_mean = std::max(s.worst_mean, h.mean_after);
    std::printf("%s start %2d: %5.1f deg %5.1f m wind %5.1f current %s reach %5.1f s max %5.2f m mean %5.2f m\n",
                label, i, st[i].bearing_deg, st[i].distance_m, st[i].wind_from_deg,
                st[i].current ? "0.3" : "0  ", h.reach_s, h.max_after, h.mean_after);
  }
  std::printf("%s: %d/16 reached, %d left, %d failed; worst max %.2f m, mean %.2f m (worst %.2f m)\n", label,
              s.reached, s.left, s.failed, s.worst_max, s.mean_of_means, s.worst_mean);
  return s;
}

// Every start reaches the area, none fails. The 3-DOF boat then never leaves it; paper 1's boat
// circles about 7 m out at full rudder (its turning circle in gusts) and a few starts' loops
// still swing out past 15 m (docs/missions.md gives them): bounded here at 25 m, the mean under
// 10 m (measured 8.7-8.8 m).
void expect_reaches(const Summary& s) {
  EXPECT_EQ(s.failed, 0);
  EXPECT_EQ(s.reached, 16);
}

TEST(StationKeeperRun, SixteenStartsFourDofGusts5) {
  const auto s = sixteen_starts("station_keeper_4dof", {"wind.speed_10m_mps=5"}, "4dof U10=5");
  expect_reaches(s);
  EXPECT_LT(s.worst_max, 25.0);
  EXPECT_LT(s.mean_of_means, 10.0);
}
TEST(StationKeeperRun, SixteenStartsFourDofGusts8) {
  const auto s = sixteen_starts("station_keeper_4dof", {"wind.speed_10m_mps=8"}, "4dof U10=8");
  expect_reaches(s);
  EXPECT_LT(s.worst_max, 25.0);
  EXPECT_LT(s.mean_of_means, 10.0);
}
TEST(StationKeeperRun, SixteenStartsThreeDofHolds) {
  const auto s = sixteen_starts("station_keeper_3dof", {}, "3dof");
  expect_reaches(s);
  EXPECT_EQ(s.left, 0);
  EXPECT_LT(s.worst_max, kRadius);
}

// The WRSC rule previewed: a 0.3 m/s current toward each of 4 directions, 8 seeds (the gusts'
// seed and a start from the seeded draw), the scenario's wind.
struct Wrsc {
  int complete = 0;
  double worst_mean = 0.0, mean = 0.0;
};

Wrsc wrsc(const std::string& scenario, std::vector<std::string> extra, const char* label) {
  Wrsc w;
  const auto st = starts(2019, 8);
  for (double toward : {0.0, 90.0, 180.0, 270.0}) {
    for (int seed = 1; seed <= 8; ++seed) {
      const auto& s = st[seed - 1];
      const double b = s.bearing_deg * M_PI / 180.0;
      std::vector<std::string> o = {fmt::format("initial.north_m={}", s.distance_m * std::cos(b)),
                                    fmt::format("initial.east_m={}", s.distance_m * std::sin(b)),
                                    fmt::format("initial.heading_deg={}", s.heading_deg),
                                    "current.speed_mps=0.3", fmt::format("current.toward_deg={}", toward),
                                    fmt::format("run.seed={}", seed)};
      o.insert(o.end(), extra.begin(), extra.end());
      const Hold h = run(scenario, o);
      const bool complete = !h.failed && h.reach_s >= 0.0 && h.window_full && h.wrsc_out <= 0.5;
      w.complete += complete;
      w.worst_mean = std::max(w.worst_mean, h.wrsc_mean);
      w.mean += h.wrsc_mean / 32.0;
      std::printf("%s WRSC toward %3.0f seed %d: %5.1f deg %5.1f m reach %5.1f s mean %5.2f m out %4.2f\n", label,
                  toward, seed, s.bearing_deg, s.distance_m, h.reach_s, h.wrsc_mean, h.wrsc_out);
    }
  }
  std::printf("%s WRSC: %d/32 complete, mean distance %.2f m (worst run %.2f m)\n", label, w.complete, w.mean,
              w.worst_mean);
  return w;
}

// Complete in every run (within 15 m more than half the window); on paper 1's boat every run
// under the 10 m (measured: means 8.81 and 8.42 m, worst runs 9.56 and 9.39 m, with the
// footing off of model-notes 14; without it, a start whose keel stalled close hauled wore round so
// slowly that the current carried it 46 m off: 13.6 and 17.5 m), under 3 m on paper 2's
// (measured 2.10 m, worst run 4.62 m, with its hover: the 5 m).
TEST(StationKeeperRun, WrscPreviewFourDof) {
  for (const char* u : {"5", "8"}) {
    const auto w = wrsc("station_keeper_4dof", {fmt::format("wind.speed_10m_mps={}", u)},
                        u[0] == '5' ? "4dof U10=5" : "4dof U10=8");
    EXPECT_EQ(w.complete, 32);
    EXPECT_LT(w.mean, 9.0);
    EXPECT_LT(w.worst_mean, 10.0);
  }
}
TEST(StationKeeperRun, WrscPreviewThreeDof) {
  const auto w = wrsc("station_keeper_3dof", {}, "3dof");
  EXPECT_EQ(w.complete, 32);
  EXPECT_LT(w.mean, 3.0);
  EXPECT_LT(w.worst_mean, 5.0);
}

// Must fail: a current stronger than the boat can stem (1.5 m/s setting straight downwind on
// paper 1's boat in 5 m/s) carries it off; so does a keeper whose sail is let fly (attack 0).
TEST(StationKeeperRun, ACurrentItCannotStemOrNoDriveLosesTheStation) {
  const Hold strong = run("station_keeper_4dof", {"current.speed_mps=1.5", "current.toward_deg=90"});
  EXPECT_TRUE(strong.reach_s < 0.0 || strong.max_after > kRadius) << strong.max_after;
  const Hold no_drive = run("station_keeper_3dof", {"controller.attack_max_deg=0"});
  EXPECT_LT(no_drive.reach_s, 0.0);
}

}  // namespace
}  // namespace leeway
