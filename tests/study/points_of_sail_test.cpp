#include "leeway/study/points_of_sail.hpp"

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace leeway {
namespace {

// 44 runs of 200 s, run once for the suite: a few seconds.
const std::vector<study::PointOfSail>& points() {
  static const std::vector<study::PointOfSail> p = study::run_points_of_sail(50, 150, 10);
  return p;
}

// Issue 3: the course controller holds its course within 0.5 deg at every true wind angle from
// 50 to 150 deg off the bow, on both tacks, and sails on (at least 300 m along the course).
TEST(PointsOfSail, CourseControllerHoldsItsCourseWithinHalfADegreeAtEveryAngleOnBothTacks) {
  ASSERT_EQ(points().size(), 22u);
  for (const auto& p : points()) {
    SCOPED_TRACE(::testing::Message() << p.true_wind_angle_deg << " deg, " << p.tack);
    EXPECT_FALSE(p.course.failed || p.heading.failed);
    EXPECT_LE(p.course.drift_error_deg, 0.5);
    EXPECT_GT(p.course.along_m, 300.0);
  }
}

// The heading controller drifts to leeward, most close hauled, and less at every step as the wind
// frees, on each tack; on a broad reach (140-150 deg) the drift turns slightly to windward, where
// the rudder's side force, holding the heading against the sail's yawing moment, dominates.
TEST(PointsOfSail, HeadingControllerDriftFallsAsTheWindFreesAndTurnsToWindwardOnABroadReach) {
  ASSERT_EQ(points().size(), 22u);
  for (const std::string tack : {"port", "starboard"}) {
    double previous = 1e9;
    for (const auto& p : points()) {
      if (p.tack != tack) continue;
      SCOPED_TRACE(::testing::Message() << p.true_wind_angle_deg << " deg, " << p.tack);
      EXPECT_LT(p.heading.signed_drift_deg, previous);
      previous = p.heading.signed_drift_deg;
      if (p.true_wind_angle_deg == 50) {
        EXPECT_GT(p.heading.signed_drift_deg, 1.5);
      }
      if (p.true_wind_angle_deg >= 140) {
        EXPECT_LT(p.heading.signed_drift_deg, 0.0);
      }
    }
  }
}

// A regression of every figure of docs/reproductions.md's points-of-sail table against today's
// values (points_of_sail.csv of `leeway reproduce points-of-sail`, 4 decimals). As for Table 2
// (course_control_repro_test.cpp) the runs are deterministic and insensitive to rounding, so the
// bands are set against physics changes: drift within 0.02 deg, speed within 1 %. The 50 deg port
// row is Table 2's run.
struct Today {
  int angle;
  const char* tack;
  double heading_drift_deg, course_drift_deg, heading_speed_mps, course_speed_mps;
};
constexpr Today kToday[] = {
    {50, "port", 3.2971, -0.0420, 2.5199, 2.3575},
    {50, "starboard", 3.2125, -0.0200, 2.5723, 2.4248},
    {60, "port", 2.6799, -0.0495, 2.8706, 2.7754},
    {60, "starboard", 2.6409, -0.0367, 2.9070, 2.8157},
    {70, "port", 2.2636, -0.0320, 3.1456, 3.0881},
    {70, "starboard", 2.2105, -0.0245, 3.1721, 3.1196},
    {80, "port", 1.7796, -0.0181, 3.3116, 3.2885},
    {80, "starboard", 1.7375, -0.0142, 3.3248, 3.3048},
    {90, "port", 1.3855, -0.0083, 3.3666, 3.3653},
    {90, "starboard", 1.3512, -0.0059, 3.3665, 3.3670},
    {100, "port", 1.0424, -0.0000, 3.3146, 3.3250},
    {100, "starboard", 1.0118, 0.0017, 3.3019, 3.3131},
    {110, "port", 0.7232, 0.0052, 3.1689, 3.1824},
    {110, "starboard", 0.6937, 0.0070, 3.1458, 3.1593},
    {120, "port", 0.4078, 0.0071, 2.9538, 2.9637},
    {120, "starboard", 0.3770, 0.0094, 2.9240, 2.9331},
    {130, "port", 0.0772, 0.0026, 2.7016, 2.7037},
    {130, "starboard", 0.0428, 0.0059, 2.6696, 2.6704},
    {140, "port", -0.2239, -0.0055, 2.4473, 2.4418},
    {140, "starboard", -0.2534, -0.0014, 2.4174, 2.4110},
    {150, "port", -0.4593, -0.0060, 2.2179, 2.2082},
    {150, "starboard", -0.4499, -0.0094, 2.1929, 2.1842},
};
constexpr double kDriftBandDeg = 0.02, kSpeedBand = 0.01;

TEST(PointsOfSail, EachFigureWithinItsBandOfTodaysValue) {
  ASSERT_EQ(points().size(), std::size(kToday));
  for (std::size_t i = 0; i < std::size(kToday); ++i) {
    const auto& p = points()[i];
    const auto& t = kToday[i];
    SCOPED_TRACE(::testing::Message() << t.angle << " deg, " << t.tack);
    ASSERT_EQ(p.true_wind_angle_deg, t.angle);
    ASSERT_EQ(std::string(p.tack), t.tack);
    EXPECT_NEAR(p.heading.signed_drift_deg, t.heading_drift_deg, kDriftBandDeg);
    EXPECT_NEAR(p.course.signed_drift_deg, t.course_drift_deg, kDriftBandDeg);
    EXPECT_NEAR(p.heading.mean_speed_mps, t.heading_speed_mps, kSpeedBand * t.heading_speed_mps);
    EXPECT_NEAR(p.course.mean_speed_mps, t.course_speed_mps, kSpeedBand * t.course_speed_mps);
  }
}

}  // namespace
}  // namespace leeway
