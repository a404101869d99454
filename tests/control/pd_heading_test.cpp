#include "leeway/control/pd_heading.hpp"

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"

namespace leeway {
namespace {

using core::deg2rad;

TEST(PdHeading, RudderOpposesHeadingErrorAndYawRateAcrossNorth) {
  control::PdHeading pd({deg2rad(350.0), 2.0, 3.0, deg2rad(20.0)});
  boat::Observation o;
  o.heading_rad = deg2rad(5.0);  // 15 deg to starboard of 350, across north
  o.yaw_rate_rps = 0.0;
  EXPECT_NEAR(pd.update(o, 0.1).rudder_rad, 2.0 * deg2rad(15.0), 1e-12);  // + turns to port
  o.heading_rad = deg2rad(350.0);
  o.yaw_rate_rps = -0.1;
  EXPECT_NEAR(pd.update(o, 0.1).rudder_rad, -0.3, 1e-12);
}

TEST(PdHeading, SailGoesToLeeward) {
  control::PdHeading pd({0.0, 1.0, 1.0, deg2rad(20.0)});
  boat::Observation o;
  o.apparent_wind_angle_rad = deg2rad(-40.0);  // from port: boom to starboard (negative)
  EXPECT_NEAR(pd.update(o, 0.1).sail_rad, -deg2rad(20.0), 1e-12);
  o.apparent_wind_angle_rad = deg2rad(40.0);
  EXPECT_NEAR(pd.update(o, 0.1).sail_rad, deg2rad(20.0), 1e-12);
}

}  // namespace
}  // namespace leeway
