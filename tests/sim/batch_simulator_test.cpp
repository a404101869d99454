// The batch simulator (sim/batch_simulator.hpp): boat k of a batch is, bit for bit, the single
// simulator of its seed, start and wind; bad commands are refused before anything steps; a boat
// reset alone leaves the others as they were.

#include "leeway/sim/batch_simulator.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/boat_simulator.hpp"
#include "support/gusty_3dof.hpp"

namespace leeway::sim {
namespace {

using testing::same_bits;

// A short scenario with gusts on either boat, so the seed matters.
Scenario short_run(const char* name) {
  if (std::string(name) == "gusty3dof") return testing::gusty_3dof(5.0, 0.01);
  return io::load_scenario(name, {"run.duration_s=5"});
}

// Boat k's commands at step i: varied by boat and time, so a mix-up of boats shows.
boat::Command command_of(std::size_t k, int i) {
  return {0.1 * std::sin(0.3 * i + static_cast<double>(k)), 0.4 + 0.2 * std::cos(0.1 * i * static_cast<double>(k + 1))};
}

void expect_batch_equals_singles(const char* scenario) {
  const Scenario sc = short_run(scenario);
  std::vector<BatchBoat> boats(4);
  for (std::size_t k = 0; k < boats.size(); ++k) boats[k].seed = 11 + 7 * k;
  boats[2].wind_speed_mps = 4.0;
  boats[2].wind_from_rad = 300.0 * std::numbers::pi / 180.0;
  BatchSimulator batch(sc, boats);
  const auto start = batch.boat(3).state();
  boats[3].initial_state.assign(start.begin(), start.end());
  boats[3].initial_state[0] += 3.0;  // 3 m further north (north_m comes first on both boats)
  batch.reset(3, boats[3]);

  std::vector<std::unique_ptr<Simulator>> singles;
  for (std::size_t k = 0; k < boats.size(); ++k) {
    Scenario one = sc;
    one.seed = boats[k].seed;
    if (k == 2) {
      auto& w = std::get<env::NorsokWindParams>(one.wind);
      w.U_m10 = 4.0;
      w.from_rad = 300.0 * std::numbers::pi / 180.0;
    }
    singles.push_back(make_simulator(one));
    if (k == 3) singles.back()->reset(boats[3].seed, boats[3].initial_state);
  }
  const std::size_t n = boats.size(), ns = batch.state_size();
  std::vector<double> cmd(2 * n), obs(n * kObservationSize), st(n * ns);
  int steps = 0;
  while (!batch.all_done()) {
    for (std::size_t k = 0; k < n; ++k) {
      const auto c = command_of(k, steps);
      cmd[2 * k] = c.rudder_rad;
      cmd[2 * k + 1] = c.sail_rad;
      singles[k]->step(c);
    }
    batch.step(cmd);
    ++steps;
    batch.observations(obs);
    batch.states(st);
    for (std::size_t k = 0; k < n; ++k) {
      double one[kObservationSize];
      observation_to_values(singles[k]->observation(), one);
      ASSERT_TRUE(same_bits(one, &obs[k * kObservationSize], kObservationSize)) << "boat " << k << " step " << steps;
      ASSERT_TRUE(same_bits(singles[k]->state().data(), &st[k * ns], ns)) << "boat " << k << " step " << steps;
      ASSERT_EQ(singles[k]->status(), batch.status(k));
    }
  }
  // 5 s at the scenario's control period, plus the last step that finishes.
  EXPECT_EQ(steps, std::lround(5.0 / sc.run.control_dt_s) + 1);
  // The seeds and winds differ, so the boats do too (the comparison above is not of equals).
  EXPECT_NE(obs[0 * kObservationSize + 1], obs[1 * kObservationSize + 1]);
  EXPECT_NE(obs[1 * kObservationSize + 16], obs[2 * kObservationSize + 16]);
}

TEST(BatchSimulator, BoatKIsTheSingleRunOfItsSeed4Dof) { expect_batch_equals_singles("course_control"); }
TEST(BatchSimulator, BoatKIsTheSingleRunOfItsSeed3Dof) { expect_batch_equals_singles("gusty3dof"); }

TEST(BatchSimulator, BuiltInControllerMatchesSingleRun) {
  const Scenario sc = short_run("course_control");
  std::vector<BatchBoat> boats(2);
  boats[0].seed = 3;
  boats[1].seed = 5;
  BatchSimulator batch(sc, boats);
  Scenario one = sc;
  one.seed = 5;
  auto single = make_simulator(one);
  single->run();
  while (!batch.all_done()) batch.step();
  double a[kObservationSize], b[kObservationSize];
  observation_to_values(single->observation(), a);
  observation_to_values(batch.boat(1).observation(), b);
  EXPECT_TRUE(same_bits(a, b, kObservationSize));
  EXPECT_EQ(batch.status(1), Status::kFinished);
}

TEST(BatchSimulator, RefusesBadCommandsBeforeSteppingAnyBoat) {
  BatchSimulator batch(short_run("course_control"), std::vector<BatchBoat>(3));
  std::vector<double> cmd(6, 0.0);
  cmd[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(batch.step(cmd), std::invalid_argument);
  std::vector<double> t(3);
  batch.times(t);
  for (double v : t) EXPECT_EQ(v, 0.0);  // no boat moved
  EXPECT_THROW(batch.step(std::vector<double>(5, 0.0)), std::invalid_argument);
  std::vector<double> small(4);
  EXPECT_THROW(batch.observations(small), std::invalid_argument);
  EXPECT_THROW(BatchSimulator(short_run("course_control"), {}), std::invalid_argument);
  BatchBoat windy;
  windy.wind_speed_mps = 100.0;
  EXPECT_THROW(BatchSimulator(short_run("course_control"), {windy}), core::InputError);
}

TEST(BatchSimulator, ResettingOneBoatLeavesTheOthers) {
  BatchSimulator batch(short_run("position_keeping"), std::vector<BatchBoat>(2));
  std::vector<double> cmd(4, 0.1);
  for (int i = 0; i < 10; ++i) batch.step(cmd);
  std::vector<double> before(2), after(2);
  batch.times(before);
  batch.reset(0, 99);
  batch.times(after);
  EXPECT_EQ(after[0], 0.0);
  EXPECT_EQ(after[1], before[1]);
  EXPECT_GT(before[1], 0.0);
  EXPECT_EQ(batch.setup(0).seed, 99u);
}

// One read-only model for the whole batch (what keeps N boats' tables in the caches), also for
// a boat made anew by reset(k, boat); a model of another boat type is refused.
TEST(BatchSimulator, BoatsShareOneModel) {
  using M = boat::wille4dof::Model;
  const Scenario sc = io::load_scenario("course_control", {"run.duration_s=2"});
  BatchSimulator batch(sc, std::vector<BatchBoat>(3));
  BatchBoat other;
  other.wind_speed_mps = 7.0;
  batch.reset(2, other);
  const auto& first = dynamic_cast<const BoatSimulator<M>&>(batch.boat(0)).shared_model();
  for (std::size_t k = 1; k < 3; ++k)
    EXPECT_EQ(dynamic_cast<const BoatSimulator<M>&>(batch.boat(k)).shared_model(), first) << k;
  const auto alone = make_simulator(sc);
  EXPECT_NE(dynamic_cast<const BoatSimulator<M>&>(*alone).shared_model(), first);
  EXPECT_THROW(make_simulator(io::load_scenario("position_keeping"), batch.boat(0)), std::invalid_argument);
}

}  // namespace
}  // namespace leeway::sim
