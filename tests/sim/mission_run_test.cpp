// A mission run end to end: the referee inside run_scenario, the mission follower's memory in a
// snapshot, and a scenario that needs a mission without one.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/mission/referee.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"

namespace {

using namespace leeway;

const std::vector<std::string> k3Dof = {"boat.model=\"melin3dof\"", "boat.preset=\"viel2018\""};

void expect_same_score(const mission::Score& a, const mission::Score& b, const std::string& what) {
  EXPECT_EQ(a.completed, b.completed) << what;
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.leg_times_s, b.leg_times_s) << what;
  EXPECT_EQ(a.start_s, b.start_s) << what;
  EXPECT_EQ(a.elapsed_s, b.elapsed_s) << what;
  EXPECT_EQ(a.mean_vmg_mps, b.mean_vmg_mps) << what;
  EXPECT_EQ(a.mean_distance_m, b.mean_distance_m) << what;
  EXPECT_EQ(a.outside_share, b.outside_share) << what;
  EXPECT_EQ(a.cells_visited, b.cells_visited) << what;
  EXPECT_EQ(a.tacks, b.tacks) << what;
  EXPECT_EQ(a.gybes, b.gybes) << what;
  EXPECT_EQ(a.longest_no_go_s, b.longest_no_go_s) << what;
}

bool same_score(const mission::Score& a, const mission::Score& b) {
  return a.leg_times_s == b.leg_times_s && a.tacks == b.tacks && a.gybes == b.gybes &&
         a.longest_no_go_s == b.longest_no_go_s && a.mean_distance_m == b.mean_distance_m;
}

// The referee judges every control instant, not the recorded rows: the score is the same at any
// record period, to the bit (the control instants are the same, and observers do not change a
// run's bits), so no tolerance is needed. Scored from the rows a 10 s recording keeps, as it was
// before, the same runs give another score (the case that must fail; measured): no stretch in the
// no-go zone for upwind_beat (6.0 s) and area_scanning (6.3 s), 17 tacks and 4 gybes for
// station keeping (12 and 9). Judging the recorded rows in run_scenario fails this test.
TEST(MissionRun, TheScoreDoesNotDependOnTheRecordPeriod) {
  for (const std::string task : {"upwind_beat", "wrsc_station_keeping", "area_scanning"}) {
    const auto fine = sim::run_scenario(io::load_scenario(task, {"run.record_dt_s=0.1"}));
    const sim::Scenario coarse_sc = io::load_scenario(task, {"run.record_dt_s=10"});
    const auto coarse = sim::run_scenario(coarse_sc);
    ASSERT_FALSE(fine.failed || coarse.failed) << task;
    EXPECT_TRUE(fine.score.completed) << task << ": " << fine.score.status;
    expect_same_score(fine.score, coarse.score, task);
    mission::Referee rows(coarse_sc.mission);
    for (const auto& row : coarse.recording.rows) rows.add(row.obs);
    EXPECT_FALSE(same_score(rows.score(), coarse.score)) << task << ": the recorded rows score the same";
  }
}

// A task done ends the run on the control instant that finished it, and that instant is the last
// row of the recording and of what a writer of trajectory.csv is shown, even off the record grid,
// and the summary's final state.
TEST(MissionRun, ACompletedRunEndsOnTheRowThatFinishedIt) {
  for (const std::string dt : {"0.1", "10"}) {
    sim::Recorder stream;
    const sim::ScenarioResult r = sim::run_scenario(io::load_scenario("upwind_beat", {"run.record_dt_s=" + dt}), &stream);
    ASSERT_TRUE(r.score.completed) << r.score.status;
    const auto& rows = r.recording.rows;
    ASSERT_GE(rows.size(), 2u);
    const boat::Observation& last = rows.back().obs;
    EXPECT_EQ(last.t_s, r.score.leg_times_s.back()) << dt;  // the waypoint is reached at a control instant
    EXPECT_EQ(last.t_s, r.final_observation.t_s) << dt;
    EXPECT_EQ(last.north_m, r.final_observation.north_m) << dt;
    EXPECT_EQ(last.east_m, r.final_observation.east_m) << dt;
    EXPECT_EQ(last.heading_rad, r.final_observation.heading_rad) << dt;
    const auto& streamed = stream.recording().rows;
    ASSERT_EQ(streamed.size(), rows.size()) << dt;
    EXPECT_EQ(streamed.back().obs.t_s, last.t_s) << dt;
    EXPECT_EQ(r.rows, rows.size()) << dt;
    if (dt == "10") {
      // Off the grid: the row before is on it, the finish is not, so it was added for the finish.
      EXPECT_EQ(std::fmod(rows[rows.size() - 2].obs.t_s, 10.0), 0.0);
      EXPECT_NE(std::fmod(last.t_s, 10.0), 0.0) << last.t_s;
    }
  }
}

// With the record period the control period, the recorded rows are the instants the referee judged.
TEST(MissionRun, TheScoreIsTheRefereesOfTheControlInstants) {
  auto o = k3Dof;
  o.push_back("run.duration_s=600");
  const sim::Scenario sc = io::load_scenario("fleet_race", o);
  const sim::ScenarioResult r = sim::run_scenario(sc);
  ASSERT_FALSE(r.failed) << r.failure;
  mission::Referee again(sc.mission);
  for (const auto& row : r.recording.rows) again.add(row.obs);
  const mission::Score s = again.score();
  EXPECT_EQ(r.score.legs_done, s.legs_done);
  EXPECT_EQ(r.score.tacks, s.tacks);
  EXPECT_EQ(r.score.leg_times_s, s.leg_times_s);
  // 600 s is enough for the start line and the beat to the windward mark, not for the race.
  EXPECT_GE(r.score.legs_done, 2) << r.score.status;
  EXPECT_FALSE(r.score.completed);
  EXPECT_GT(r.score.tacks, 0);
}

// With the wind from 225 deg the leg from the windward mark to the wing mark is a beat; paper
// 1's boat tacking round the wing mark at 8 m/s went once round it the wrong way, and the
// follower, its plan used up, sailed on for 5 km (2 of 5 legs done). It now sails the leg again
// until the referee credits it (measured: done in 332 s, 10 tacks, 4 gybes).
TEST(MissionRun, AMarkRoundedTheWrongWayIsRoundedAgain) {
  const sim::Scenario sc = io::load_scenario("fleet_race", {"wind.from_deg=225", "wind.speed_10m_mps=8"});
  const sim::ScenarioResult r = sim::run_scenario(sc);
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_TRUE(r.score.completed) << r.score.status;
  EXPECT_LT(r.score.elapsed_s, 600.0);
}

TEST(MissionRun, AScenarioWithoutAMissionScoresNothing) {
  const sim::ScenarioResult r = sim::run_scenario(io::load_scenario("course_control", {"run.duration_s=5"}));
  EXPECT_EQ(r.score.task, mission::Task::kNone);
  EXPECT_TRUE(r.score.manoeuvres.empty());
}

TEST(MissionRun, TheMissionFollowerNeedsAMission) {
  try {
    sim::make_simulator(io::parse_scenario("[run]\nduration_s = 5\n[boat]\nmodel = \"melin3dof\"\n[wind]\nmodel = \"scripted\"\n"
                                           "speed_mps = 5\nfrom_deg = 0\n[controller]\ntype = \"mission_follower\"\n",
                                           "test"));
    FAIL() << "a mission follower without [mission] was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[mission]"), std::string::npos) << e.what();
  }
}

TEST(MissionRun, ASnapshotHoldsTheRouteProgress) {
  // Restored mid-race (after the start, partway up the beat), the run goes on with the same bits:
  // the follower's leg, line and tack are in the snapshot, its plan rebuilt from the mission.
  for (const char* boat : {"3dof", "4dof"}) {
    std::vector<std::string> o = {"run.duration_s=300"};
    if (std::string(boat) == "3dof") o.insert(o.end(), k3Dof.begin(), k3Dof.end());
    const sim::Scenario sc = io::load_scenario("fleet_race", o);
    auto sim = sim::make_simulator(sc);
    ASSERT_EQ(sim->advance_to(150.0), sim::Status::kRunning) << sim->failure();
    const sim::Snapshot snap = sim->snapshot();
    EXPECT_FALSE(snap.controller.empty());
    sim->run();
    const boat::Observation a = sim->observation();
    // Another simulator of the same scenario, restored from the snapshot.
    auto other = sim::make_simulator(sc);
    other->advance_to(20.0);  // somewhere else on the route first
    other->restore(snap);
    other->run();
    const boat::Observation b = other->observation();
    EXPECT_EQ(a.north_m, b.north_m) << boat;
    EXPECT_EQ(a.east_m, b.east_m) << boat;
    EXPECT_EQ(a.heading_rad, b.heading_rad) << boat;
  }
}

}  // namespace
