// A mission run end to end: the referee inside run_scenario, the mission follower's memory in a
// snapshot, and a scenario that needs a mission without one.
#include <gtest/gtest.h>

#include <string>

#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/mission/referee.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"

namespace {

using namespace leeway;

const std::vector<std::string> k3Dof = {"boat.model=\"melin3dof\"", "boat.preset=\"viel2018\""};

TEST(MissionRun, TheScoreIsTheRefereesOfTheRecordedRows) {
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
