#include "leeway/env/environment.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/env/wind_profile.hpp"

namespace leeway {
namespace {

using core::deg2rad;

TEST(Environment, SamplesTheWindAtTheAskedHeightAndAConstantCurrent) {
  env::NorsokWindParams w;
  w.U_m10 = 6.0;
  w.from_rad = deg2rad(45.0);
  w.gusts = false;
  const env::Environment e(w, {0.5, deg2rad(180.0)}, 10.0, {5.0}, 1);
  const auto low = e.sample(3.0, 2.0), high = e.sample(3.0, 8.0);
  EXPECT_NEAR(low.wind_n.norm(), env::mean_wind_speed(6.0, 2.0), 1e-12);
  EXPECT_NEAR(high.wind_n.norm(), env::mean_wind_speed(6.0, 8.0), 1e-12);
  // from 45 deg (north-east) toward the south-west: both components negative
  EXPECT_LT(low.wind_n.x(), 0.0);
  EXPECT_LT(low.wind_n.y(), 0.0);
  // current toward 180 deg: southward
  EXPECT_NEAR(low.current_n.x(), -0.5, 1e-12);
  EXPECT_NEAR(low.current_n.y(), 0.0, 1e-12);
  EXPECT_EQ(low.current_n, e.current_n());
}

}  // namespace
}  // namespace leeway
