#include "leeway/study/course_control_repro.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"

namespace leeway {
namespace {

using core::deg2rad;

sim::Recording straight(double north, double east) {
  sim::Recording rec;
  for (int i = 0; i <= 10; ++i) {
    sim::Record r;
    r.obs.t_s = i;
    r.obs.north_m = 0.1 * i * north;
    r.obs.east_m = 0.1 * i * east;
    r.obs.speed_over_ground_mps = 2.0;
    rec.rows.push_back(r);
  }
  return rec;
}

// Table 2's error is |atan(east / north)| for a northward course; the signed figure is positive
// to leeward, which is east with the wind from port (310 deg) and west with it from starboard.
TEST(CourseRunFigures, ErrorAndLeewardSignFollowThePaperAndTheWind) {
  const auto port = study::course_run_figures("h", straight(583.1, 32.9), 0.0, deg2rad(310.0));
  EXPECT_NEAR(port.drift_error_deg, 3.23, 0.005);  // the paper's heading-controller row
  EXPECT_NEAR(port.signed_drift_deg, 3.23, 0.005);
  const auto stbd = study::course_run_figures("h", straight(583.1, 32.9), 0.0, deg2rad(50.0));
  EXPECT_NEAR(stbd.signed_drift_deg, -3.23, 0.005);  // drifting to windward
  EXPECT_NEAR(port.mean_speed_mps, 2.0, 1e-12);
}

// For another desired course the track is split along and across it (cross positive to starboard).
TEST(CourseRunFigures, AlongAndCrossTrackForAnyCourse) {
  const double chi = deg2rad(90.0);
  const auto f = study::course_run_figures("c", straight(-10.0, 200.0), chi, deg2rad(10.0));
  EXPECT_NEAR(f.along_m, 200.0, 1e-9);
  EXPECT_NEAR(f.cross_m, 10.0, 1e-9);  // 10 m south of an eastward track is to starboard
  EXPECT_NEAR(f.drift_error_deg, core::rad2deg(std::atan2(10.0, 200.0)), 1e-9);
  // wind from 10 deg is on the port side of an eastward course: starboard is leeward
  EXPECT_GT(f.signed_drift_deg, 0.0);
}

}  // namespace
}  // namespace leeway
