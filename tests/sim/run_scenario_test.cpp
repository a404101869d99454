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

// The metrics computed as the run goes are those of the recording, to the bit, and a run asked
// not to keep its recording gives the same metrics, row count and final state without it
// (what `leeway run` uses so that a 24-hour run's memory does not grow with its rows).
TEST(RunScenario, OnlineMetricsEqualTheRecordingsAndNeedNoRecording) {
  const sim::Scenario sc = io::load_scenario("course_control", {"run.duration_s=40", "run.metrics_from_s=10"});
  const auto kept = sim::run_scenario(sc);
  const auto streamed = sim::run_scenario(sc, nullptr, nullptr, /*keep_recording=*/false);
  const auto m = sim::compute_metrics(kept.recording, sc.metrics_from_s);
  EXPECT_TRUE(streamed.recording.rows.empty());
  EXPECT_EQ(kept.rows, kept.recording.rows.size());
  EXPECT_EQ(streamed.rows, kept.rows);
  EXPECT_EQ(streamed.final_observation.north_m, kept.final_observation.north_m);
  for (const sim::RunMetrics* x : {&kept.metrics, &streamed.metrics}) {
    EXPECT_EQ(x->samples, m.samples);
    EXPECT_GT(x->samples, 0);
    EXPECT_LT(x->samples, static_cast<int>(kept.rows));  // the window excludes the first 10 s
    EXPECT_EQ(x->distance_north_m, m.distance_north_m);
    EXPECT_EQ(x->distance_east_m, m.distance_east_m);
    EXPECT_EQ(x->path_length_m, m.path_length_m);
    EXPECT_EQ(x->mean_speed_over_ground_mps, m.mean_speed_over_ground_mps);
    EXPECT_EQ(x->mean_speed_through_water_mps, m.mean_speed_through_water_mps);
    EXPECT_EQ(x->mean_heel_leeward_deg, m.mean_heel_leeward_deg);
    EXPECT_EQ(x->max_heel_deg, m.max_heel_deg);
    EXPECT_EQ(x->mean_drift_leeward_deg, m.mean_drift_leeward_deg);
    EXPECT_EQ(x->mean_abs_rudder_deg, m.mean_abs_rudder_deg);
    EXPECT_EQ(x->mean_true_wind_angle_deg, m.mean_true_wind_angle_deg);
  }
}

}  // namespace
}  // namespace leeway
