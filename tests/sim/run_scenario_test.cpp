#include "leeway/sim/run_scenario.hpp"

#include <gtest/gtest.h>

#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/metrics.hpp"

namespace leeway {
namespace {

// Issue 2's physical sanity check: paper 1's boat with U_m10 = 5 m/s 50 deg off the bow, sail
// sheeted in, under the PD autopilot. Bounds are the (a real 9 m boat's plausible range):
// speed through the water 2-3.5 m/s, heel 3-25 deg and drift 1-8 deg, both to leeward.
TEST(RunScenario, CloseHauledPdSettlesAtAPlausibleSpeedHeelAndDrift) {
  const sim::Scenario sc = io::load_scenario("close_hauled_pd");
  const auto r = sim::run_scenario(sc);
  ASSERT_FALSE(r.failed) << r.failure;
  const auto m = sim::compute_metrics(r.recording, sc.metrics_from_s);
  EXPECT_GE(m.mean_speed_through_water_mps, 2.0);
  EXPECT_LE(m.mean_speed_through_water_mps, 3.5);
  EXPECT_GE(m.mean_heel_leeward_deg, 3.0);
  EXPECT_LE(m.mean_heel_leeward_deg, 25.0);
  EXPECT_GE(m.mean_drift_leeward_deg, 1.0);
  EXPECT_LE(m.mean_drift_leeward_deg, 8.0);
  EXPECT_NEAR(m.mean_true_wind_angle_deg, 50.0, 3.0);  // the autopilot held the heading
}

// Determinism: the same scenario and seed give the same recording, to the bit.
TEST(RunScenario, SameSeedSameRecordingDifferentSeedDifferentGusts) {
  const auto a = sim::run_scenario(io::load_scenario("course_control", {"run.duration_s=30"}));
  const auto b = sim::run_scenario(io::load_scenario("course_control", {"run.duration_s=30"}));
  const auto c = sim::run_scenario(io::load_scenario("course_control", {"run.duration_s=30", "run.seed=2"}));
  ASSERT_EQ(a.recording.rows.size(), b.recording.rows.size());
  for (std::size_t i = 0; i < a.recording.rows.size(); ++i) {
    ASSERT_EQ(a.recording.rows[i].obs.north_m, b.recording.rows[i].obs.north_m);
    ASSERT_EQ(a.recording.rows[i].obs.true_wind_speed_mps, b.recording.rows[i].obs.true_wind_speed_mps);
  }
  EXPECT_NE(a.recording.rows.back().obs.true_wind_speed_mps, c.recording.rows.back().obs.true_wind_speed_mps);
}

}  // namespace
}  // namespace leeway
