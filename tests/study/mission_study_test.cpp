// The missions benchmark (leeway mission) over its full matrix: what the issue asks of each task on
// both boats, asserted as measured (docs/missions.md gives the table and what is not met).
#include "leeway/study/missions.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"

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

std::string read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// missions.md says the current the runs had (not the benchmark's 0.3 m/s whatever was set), and
// missions.csv leaves a station score empty when the boat never came within the radius.
TEST(MissionStudy, TheTablesSayTheCurrentRunAndLeaveAnUnreachedStationEmpty) {
  const std::string dir = ::testing::TempDir() + "/mission_tables";
  std::vector<study::MissionRun> runs(2);
  for (int i = 0; i < 2; ++i) {
    auto& r = runs[i];
    r.c.task = "wrsc_station_keeping";
    r.c.boat = "4dof";
    r.c.current_mps = 1.5;
    r.c.current_toward_deg = 180.0;
    r.c.seed = i + 1;
    mission::Mission m;
    m.task = mission::Task::kStationKeeping;
    mission::Referee ref(m);
    boat::Observation o;
    o.true_wind_from_rad = 1.5;  // abeam: no time in the no-go zone
    o.north_m = i == 0 ? 100.0 : 5.0;  // seed 1 never within 15 m; seed 2 at 5 m
    for (int k = 0; k <= 300; ++k) {
      o.t_s = k;
      ref.add(o);
    }
    r.score = ref.score();
  }
  const std::string md = study::write_mission_study(runs, dir, false);
  EXPECT_NE(md.find("1.5 m/s toward 180 deg"), std::string::npos) << md;
  EXPECT_EQ(md.find("0.3 m/s"), std::string::npos) << md;
  // The mean is over the run that reached the radius, not pulled toward 0 by the one that did not.
  EXPECT_NE(md.find("mean distance 5.00 m mean"), std::string::npos) << md;
  EXPECT_NE(md.find("1 of 2 never within the radius"), std::string::npos) << md;
  const std::string csv = read(dir + "/missions.csv");
  // ...,"status",elapsed_s,mean_vmg_mps,mean_distance_m,outside_share,cells_share,tacks,gybes,
  // longest_no_go_s,max_distance_settled_m (empty: these runs never settled)
  // (the race's elapsed time, the beat's VMG and the area's cells are not a station's: empty)
  EXPECT_NE(csv.find("never within 15 m of the anchor\",,,,,,0,0,0.0,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"completed\",,,5.000,0.000,,"), std::string::npos) << csv;
}

// n made-up runs of the 4-DOF boat on `task`, seeds 1 to n, scored as `kind`, nothing done yet.
std::vector<study::MissionRun> made_up_runs(std::size_t n, const char* task, mission::Task kind) {
  std::vector<study::MissionRun> runs(n);
  for (std::size_t i = 0; i < n; ++i) {
    runs[i].c.task = task;
    runs[i].c.boat = "4dof";
    runs[i].c.seed = i + 1;
    runs[i].score.task = kind;
  }
  return runs;
}

// An unfinished race has no elapsed time: empty in missions.csv, not a perfect-looking 0.00
// that sorts first; a finished one has its time. The station figures are not a race's.
TEST(MissionStudy, AnUnfinishedRaceHasNoElapsedTime) {
  const std::string dir = ::testing::TempDir() + "/mission_race_tables";
  auto runs = made_up_runs(2, "fleet_race", mission::Task::kFleetRace);
  runs[0].score.status = "incomplete: 3 of 5 legs done";
  runs[1].score.completed = true;
  runs[1].score.status = "completed";
  runs[1].score.elapsed_s = 506.0;
  study::write_mission_study(runs, dir, false);
  const std::string csv = read(dir + "/missions.csv");
  EXPECT_NE(csv.find("\"incomplete: 3 of 5 legs done\",,,,,,0,0,0.0,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\"completed\",506.00,,,,,0,0,0.0,\n"), std::string::npos) << csv;
}

// A 4-DOF preset given to the study goes to the 4-DOF boat's runs only; anything else to all.
TEST(MissionStudy, APresetGoesToTheBoatItFits) {
  const std::vector<std::string> o = {"boat.preset=wille2017_dsyhs", "wind.speed_10m_mps=8"};
  EXPECT_EQ(study::overrides_for_boat(study::kMissionBoats[0], o), o);
  EXPECT_EQ(study::overrides_for_boat(study::kMissionBoats[1], o), std::vector<std::string>{"wind.speed_10m_mps=8"});
  const std::vector<std::string> three = {"boat.preset=\"viel2018\""};
  EXPECT_EQ(study::overrides_for_boat(study::kMissionBoats[1], three), three);
  EXPECT_TRUE(study::overrides_for_boat(study::kMissionBoats[0], three).empty());
  // Keys other than the preset are never dropped, even where they do not fit.
  const std::vector<std::string> key = {"boat.p1=0.03"};
  EXPECT_EQ(study::overrides_for_boat(study::kMissionBoats[0], key), key);
  // The runs take them: the 3-DOF boat's with its own preset, the 4-DOF boat's with the override.
  study::MissionStudyOptions opt;
  opt.tasks = {"upwind_beat"};
  opt.seeds = 1;
  auto cases = study::mission_cases(opt);
  for (auto& c : cases) c.overrides.push_back("run.duration_s=1");
  for (const auto& r : study::run_mission_study(cases, 0, o)) {
    const bool four = r.c.boat == "4dof";
    EXPECT_EQ(std::count(r.c.overrides.begin(), r.c.overrides.end(), o[0]), four ? 1 : 0) << r.c.boat;
    EXPECT_FALSE(r.failed) << r.failure;
  }
}

// A run the study cannot load says which one it is.
TEST(MissionStudy, ARunThatCannotBeLoadedIsNamed) {
  study::MissionStudyOptions opt;
  opt.tasks = {"upwind_beat"};
  opt.seeds = 1;
  try {
    study::run_mission_study(study::mission_cases(opt), 1, {"boat.p1=-1"});
    FAIL() << "boat.p1 = -1 was accepted";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("upwind_beat on the "), std::string::npos) << what;
    EXPECT_NE(what.find("seed 1"), std::string::npos) << what;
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

namespace leeway {
namespace {
// The station keeper's starts: the distance after settling is over the runs that settled; none
// settled is said so, not "max distance after settling 0.0 m" (which reads as a perfect score).
TEST(MissionStudy, KeeperStartsThatNeverSettledAreNotCountedAsZero) {
  const std::string dir = ::testing::TempDir() + "/mission_keeper_tables";
  auto runs = made_up_runs(3, "keeper_starts", mission::Task::kStationKeeping);
  std::string md = study::write_mission_study(runs, dir, false);
  EXPECT_NE(md.find("0 of 3 settled"), std::string::npos) << md;
  EXPECT_EQ(md.find("after settling 0.0 m"), std::string::npos) << md;
  runs[1].settled = true;
  runs[1].max_distance_settled_m = 12.0;
  md = study::write_mission_study(runs, dir, false);
  EXPECT_NE(md.find("1 of 3 settled; max distance after settling 12.0 m (mean of the settled runs' maxima 12.0 m)"),
            std::string::npos)
      << md;
}
}  // namespace
}  // namespace leeway

namespace leeway {
namespace {
// An override of a value the study varies makes some of its cases one run: each is run once
// (the wind's 5 and 8 m/s both become 7 m/s; the four current directions one).
TEST(MissionStudy, CasesMadeTheSameByTheOverridesAreRunOnce) {
  study::MissionStudyOptions opt;
  opt.tasks = {"upwind_beat", "wrsc_station_keeping"};
  opt.seeds = 2;
  const auto all = study::mission_cases(opt);
  EXPECT_EQ(study::distinct_cases(all, {}).size(), all.size());
  EXPECT_EQ(study::distinct_cases(all, {"run.duration_s=100"}).size(), all.size());
  // upwind_beat: 2 boats x 2 winds x 2 seeds -> 2 x 1 x 2; station: 2 x 4 currents x 2 unchanged
  const auto wind = study::distinct_cases(all, {"wind.speed_10m_mps=7"});
  EXPECT_EQ(wind.size(), all.size() - 4);
  // the station's four current directions become one: 2 boats x 2 seeds left of its 16
  const auto current = study::distinct_cases(all, {"current.toward_deg=45"});
  EXPECT_EQ(current.size(), all.size() - 12);
  for (const auto& c : current) EXPECT_TRUE(c.task != "wrsc_station_keeping" || c.current_toward_deg == 0.0) << c.current_toward_deg;
}
}  // namespace
}  // namespace leeway
