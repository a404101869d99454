#include "leeway/study/points_of_sail.hpp"

#include <gtest/gtest.h>

namespace leeway {
namespace {

// Issue 3: the course controller holds its course within 0.5 deg at every true wind angle from
// 50 to 150 deg off the bow, on both tacks; the heading controller drifts to leeward close
// hauled, by less as the wind frees. (44 runs of 200 s: a few seconds.)
TEST(PointsOfSail, CourseControllerHoldsItsCourseAtEveryAngleOnBothTacks) {
  const auto points = study::run_points_of_sail(50, 150, 10);
  ASSERT_EQ(points.size(), 22u);
  for (const auto& p : points) {
    EXPECT_FALSE(p.course.failed || p.heading.failed) << p.true_wind_angle_deg << " " << p.tack;
    EXPECT_LE(p.course.drift_error_deg, 0.5) << p.true_wind_angle_deg << " " << p.tack;
    EXPECT_GT(p.course.along_m, 300.0) << p.true_wind_angle_deg << " " << p.tack;  // it sailed
  }
  // close hauled the heading controller drifts to leeward, more than at a broad reach
  EXPECT_GT(points.front().heading.signed_drift_deg, 1.5);
  EXPECT_GT(points.front().heading.signed_drift_deg, points.back().heading.signed_drift_deg + 2.0);
}

}  // namespace
}  // namespace leeway
