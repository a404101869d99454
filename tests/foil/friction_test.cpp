// Tests for leeway/foil/friction.hpp: the ITTC 1957 line (paper 1, eq 16).

#include "leeway/foil/friction.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using leeway::foil::ittc_friction;
using leeway::foil::ittc_friction_ln;
using leeway::foil::kMinFrictionReynolds;

TEST(IttcFriction, HandValues) {
  // C_F = 0.075 / (log10 Rn - 2)^2: at 1e6, 0.075 / 16; at 1e7, 0.075 / 25; at 1e9, 0.075 / 49.
  // log10 of a power of ten is exact, so only the division rounds: 1e-15 absolute.
  EXPECT_NEAR(ittc_friction(1e6), 0.0046875, 1e-15);
  EXPECT_NEAR(ittc_friction(1e7), 0.003, 1e-15);
  EXPECT_NEAR(ittc_friction(1e8), 0.075 / 36.0, 1e-15);
  EXPECT_NEAR(ittc_friction(1e9), 0.075 / 49.0, 1e-15);
  // Rn = 5e6: log10 = 6.69897, C_F = 0.075 / 4.69897^2 = 3.39669e-3.
  EXPECT_NEAR(ittc_friction(5e6), 3.3966900412411463e-3, 1e-15);
}

TEST(IttcFriction, ClampedBelowTurbulentRange) {
  EXPECT_EQ(kMinFrictionReynolds, 1e5);
  const double at_min = 0.075 / 9.0;  // log10 1e5 - 2 = 3
  EXPECT_NEAR(ittc_friction(1e5), at_min, 1e-15);
  for (double rn : {0.0, 1.0, 99.0, 100.0, 101.0, 1e3, 5e4, 99999.0, -10.0}) {
    const double cf = ittc_friction(rn);
    EXPECT_TRUE(std::isfinite(cf)) << rn;  // no pole at Rn = 100, no log of 0
    EXPECT_EQ(cf, ittc_friction(1e5)) << rn;
  }
}

TEST(IttcFriction, DecreasingAndContinuous) {
  double prev = ittc_friction(1e5);
  for (double rn = 1.01e5; rn < 1e10; rn *= 1.1) {
    const double cf = ittc_friction(rn);
    EXPECT_LT(cf, prev) << rn;
    prev = cf;
  }
  // Continuous at the clamp: d C_F / d Rn = -0.15 / (3^3 Rn ln 10) = -2.4e-8 per unit Rn at
  // 1e5, so 10 units above the clamp C_F has moved by 2.4e-7, not by a jump.
  EXPECT_NEAR(ittc_friction(1.0001e5), ittc_friction(1e5), 3e-7);
  EXPECT_LT(ittc_friction(1.0001e5), ittc_friction(1e5));
}

TEST(IttcFriction, LnFormAgrees) {
  // The ln entry point is the same line: equal to the rounding of one log and one division
  // (1e-17 absolute on C_F ~ 5e-3), and clamped at Rn = 1e5 the same way. Against the printed
  // log10 form, 0.075 / (log10 Rn - 2)^2, to the same rounding.
  for (double rn = 1e5; rn < 1e10; rn *= 1.7) {
    EXPECT_NEAR(ittc_friction_ln(std::log(rn)), ittc_friction(rn), 1e-17) << rn;
    const double d = std::log10(rn) - 2.0;
    EXPECT_NEAR(ittc_friction(rn), 0.075 / (d * d), 1e-17) << rn;
  }
  EXPECT_NEAR(ittc_friction_ln(std::log(1e6)), 0.0046875, 1e-15);
  for (double l : {-3.0, 0.0, 2.0, 11.5}) EXPECT_EQ(ittc_friction_ln(l), ittc_friction(1e5)) << l;
}

}  // namespace
