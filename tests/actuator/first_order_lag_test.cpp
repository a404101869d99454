#include "leeway/actuator/first_order_lag.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace leeway {
namespace {

// x' = (x_d - x) / T from 0 toward x_d = 0.3: integrated exactly, x(t) = 0.3 (1 - exp(-t/T)).
TEST(FirstOrderLag, ApproachesTheSetpointWithItsTimeConstant) {
  const actuator::FirstOrderLag lag{0.2, 0.6};
  double x = 0.0;
  const double dt = 1e-4;
  for (int k = 0; k < 2000; ++k) x += dt * lag.rate(x, 0.3);  // 0.2 s: one time constant
  EXPECT_NEAR(x, 0.3 * (1.0 - std::exp(-1.0)), 1e-4);  // Euler at dt = T/2000: error ~ 1e-5
}

TEST(FirstOrderLag, SaturatesTheSetpointNotTheRate) {
  const actuator::FirstOrderLag lag{0.5, 0.6};
  EXPECT_DOUBLE_EQ(lag.rate(0.0, 2.0), 0.6 / 0.5);   // aims at the limit
  EXPECT_DOUBLE_EQ(lag.rate(0.0, -2.0), -0.6 / 0.5);
  EXPECT_DOUBLE_EQ(lag.rate(0.6, 5.0), 0.0);          // held at the limit
  EXPECT_DOUBLE_EQ(lag.rate(0.1, 0.1), 0.0);          // at rest on its setpoint
}

}  // namespace
}  // namespace leeway
