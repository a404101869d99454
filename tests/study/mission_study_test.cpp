// The missions benchmark (leeway mission) over its full matrix: what the issue asks of each task on
// both boats, asserted as measured (docs/missions.md gives the table and what is not met).
#include "leeway/study/missions.hpp"

#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>

namespace {

using namespace leeway;

std::vector<study::MissionRun> run(std::vector<std::string> tasks) {
  study::MissionStudyOptions o;
  o.tasks = std::move(tasks);
  return study::run_mission_study(study::mission_cases(o), 0);
}

TEST(MissionStudy, FleetRaceAndBeatAreCompletedByBothBoatsFromEverySeedAtFiveAndEight) {
  const auto runs = run({"fleet_race", "upwind_beat"});
  ASSERT_EQ(runs.size(), 2u * 2 * 2 * 8);  // tasks x boats x winds x seeds
  for (const auto& r : runs) {
    const std::string id = r.c.task + " " + r.c.boat + " " + std::to_string(r.c.wind_mps) + " seed " + std::to_string(r.c.seed);
    EXPECT_FALSE(r.failed) << id << ": " << r.failure;
    EXPECT_TRUE(r.score.completed) << id << ": " << r.score.status;
    EXPECT_GT(r.score.tacks, 2) << id << ": both go upwind";
    EXPECT_LE(r.score.longest_no_go_s, 20.0) << id << ": no stretch over 20 s in the no-go zone";
    if (r.c.task == "upwind_beat") {
      EXPECT_GT(r.score.mean_vmg_mps, 0.5) << id;
    }
  }
}

TEST(MissionStudy, WrscStationKeepingIsCompletedInACurrentFromFourDirections) {
  const auto runs = run({"wrsc_station_keeping"});
  ASSERT_EQ(runs.size(), 2u * 4 * 8);  // boats x current directions x seeds
  std::map<std::string, double> sum;
  for (const auto& r : runs) {
    const std::string id = r.c.boat + " toward " + std::to_string(r.c.current_toward_deg) + " seed " + std::to_string(r.c.seed);
    EXPECT_TRUE(r.score.completed) << id << ": " << r.score.status;
    EXPECT_LT(r.score.mean_distance_m, 15.0) << id;
    // Paper 1's boat under the issue's 10 m in every run (9.74 m at worst, the current downwind).
    if (r.c.boat == "4dof") {
      EXPECT_LT(r.score.mean_distance_m, 9.8) << id;
    }
    sum[r.c.boat] += r.score.mean_distance_m / 32.0;
    // The 3-DOF boat under the issue's 5 m in every run: hove to against the current toward 0,
    // 90 and 270 deg (measured 0.9-1.7 m), the racetrack's short beat when it sets downwind
    // (toward 180 deg, where stemming it is head to wind: 2.9-4.6 m).
    if (r.c.boat == "3dof") {
      EXPECT_LT(r.score.mean_distance_m, r.c.current_toward_deg == 180.0 ? 5.0 : 2.0) << id;
    }
  }
  EXPECT_NEAR(sum["4dof"], 8.94, 0.05);
  EXPECT_NEAR(sum["3dof"], 2.02, 0.05);  // measured 2.021 m
}

TEST(MissionStudy, TheKeeperReachesTheAreaFromEveryStart) {
  const auto runs = run({study::kKeeperStarts});
  ASSERT_EQ(runs.size(), 2u * 16);
  for (const auto& r : runs) {
    EXPECT_TRUE(r.settled) << r.c.boat << " start " << r.c.seed;
    // Neither boat leaves the 15 m area once settled: paper 2's at most 6.7 m out, paper 1's 13.5 m
    // (measured; docs/missions.md).
    EXPECT_LE(r.max_distance_settled_m, r.c.boat == "3dof" ? 7.0 : 13.6) << r.c.boat << " start " << r.c.seed;
  }
}

TEST(MissionStudy, AreaScanningVisitsEveryCell) {
  for (const auto& r : run({"area_scanning"})) EXPECT_TRUE(r.score.completed) << r.c.boat << " " << r.c.wind_mps << " seed " << r.c.seed << ": " << r.score.status;
}

// The study's own overrides come after each case's and win; the table's labels say what ran. The
// case that must fail: before, a wind set for the whole study was labelled with each case's.
TEST(MissionStudy, TheLabelsAreTheValuesRun) {
  study::MissionStudyOptions o;
  o.tasks = {"upwind_beat"};
  o.seeds = 1;
  auto cases = study::mission_cases(o);
  ASSERT_EQ(cases.size(), 4u);  // two boats at 5 and 8 m/s
  for (auto& c : cases) c.overrides.push_back("run.duration_s=5");
  const auto runs = study::run_mission_study(cases, 0, {"wind.speed_10m_mps=6.5", "boat.model=\"melin3dof\"",
                                                        "boat.preset=\"viel2018\"", "current.speed_mps=0.2"});
  for (const auto& r : runs) {
    EXPECT_EQ(r.c.wind_mps, 6.5);
    EXPECT_EQ(r.c.boat, "3dof");
    EXPECT_EQ(r.c.current_mps, 0.2);
    EXPECT_EQ(r.c.overrides.back(), "current.speed_mps=0.2");
  }
}

TEST(MissionStudy, CasesAreSeededAndTheStartsLieWhereTheIssueSays) {
  study::MissionStudyOptions o;
  o.tasks = {study::kKeeperStarts};
  const auto a = study::mission_cases(o), b = study::mission_cases(o);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].overrides, b[i].overrides);
    const double d = std::hypot(a[i].start_north_m, a[i].start_east_m);
    EXPECT_GE(d, 30.0);
    EXPECT_LE(d, 120.0);
  }
}

}  // namespace
