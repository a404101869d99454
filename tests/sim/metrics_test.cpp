#include "leeway/sim/metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"

namespace leeway {
namespace {

using core::deg2rad;

sim::Record row(double t, double north, double east, double heading_deg, double course_deg,
                double roll_deg, double awa_deg, double speed) {
  sim::Record r;
  r.obs.t_s = t;
  r.obs.north_m = north;
  r.obs.east_m = east;
  r.obs.heading_rad = deg2rad(heading_deg);
  r.obs.course_rad = deg2rad(course_deg);
  r.obs.roll_rad = deg2rad(roll_deg);
  r.obs.apparent_wind_angle_rad = deg2rad(awa_deg);
  r.obs.speed_over_ground_mps = speed;
  r.obs.surge_water_mps = speed;
  return r;
}

// Wind from port (awa < 0): leeward is starboard, so positive roll and positive drift count as
// leeward; from starboard the signs flip.
TEST(Metrics, LeewardSignsFollowTheWindSide) {
  sim::Recording port, starboard;
  for (int i = 0; i <= 10; ++i) {
    port.rows.push_back(row(i, 2.0 * i, 0.1 * i, 0.0, 3.0, 5.0, -35.0, 2.0));
    starboard.rows.push_back(row(i, 2.0 * i, -0.1 * i, 0.0, -3.0, -5.0, 35.0, 2.0));
  }
  for (const auto* rec : {&port, &starboard}) {
    const auto m = sim::compute_metrics(*rec, 0.0);
    EXPECT_NEAR(m.mean_heel_leeward_deg, 5.0, 1e-9);
    EXPECT_NEAR(m.mean_drift_leeward_deg, 3.0, 1e-9);
    EXPECT_NEAR(m.mean_speed_over_ground_mps, 2.0, 1e-12);
    EXPECT_EQ(m.samples, 11);
    EXPECT_NEAR(m.distance_north_m, 20.0, 1e-12);
    EXPECT_NEAR(m.path_length_m, 10.0 * std::hypot(2.0, 0.1), 1e-9);
  }
}

TEST(Metrics, StatisticsStartAtFromButDistancesCoverTheWholeRun) {
  sim::Recording rec;
  for (int i = 0; i <= 10; ++i) rec.rows.push_back(row(i, i, 0, 0, 0, i < 5 ? 20.0 : 4.0, -30, i < 5 ? 1.0 : 3.0));
  const auto m = sim::compute_metrics(rec, 5.0);
  EXPECT_EQ(m.samples, 6);
  EXPECT_NEAR(m.mean_heel_leeward_deg, 4.0, 1e-9);
  EXPECT_NEAR(m.mean_speed_over_ground_mps, 3.0, 1e-12);
  EXPECT_NEAR(m.distance_north_m, 10.0, 1e-12);
  EXPECT_NEAR(m.max_heel_deg, 4.0, 1e-9);
}

}  // namespace
}  // namespace leeway
