#include "leeway/boat/hull_crossflow.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace leeway {
namespace {

const boat::HullCrossFlow kHull{8.8, 0.25, 0.56};

// Brute-force midpoint integration of eqs 17-18, for comparison.
boat::CrossFlowForces brute_force(double rho, double v, double r, int n = 200000) {
  boat::CrossFlowForces out{0, 0};
  const double L = kHull.length_m, dx = L / n;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * L + (i + 0.5) * dx;
    const double w = v + x * r;
    const double f = 0.5 * rho * kHull.cd_2d * kHull.draft(x) * std::abs(w) * w * dx;
    out.Y += f;
    out.N += f * x;
  }
  return out;
}

TEST(HullCrossFlow, MatchesBruteForceIntegrationIncludingASignChangeAlongTheHull) {
  for (const auto& [v, r] : {std::pair{0.3, 0.0}, {0.0, 0.2}, {0.2, 0.1}, {-0.1, 0.3}, {0.5, -0.05}}) {
    const auto exact = boat::cross_flow(kHull, 1025.0, v, r);
    const auto brute = brute_force(1025.0, v, r);
    EXPECT_NEAR(exact.Y, brute.Y, 1e-6 * (1 + std::abs(brute.Y))) << v << " " << r;
    EXPECT_NEAR(exact.N, brute.N, 1e-6 * (1 + std::abs(brute.N))) << v << " " << r;
  }
}

// Pure sway: Y = 1/2 rho C_D v|v| * integral of T = 1/2 rho C_D v|v| (2/3) T0 L, and no yaw
// moment on the fore-aft symmetric hull.
TEST(HullCrossFlow, PureSwayHasTheClosedForm) {
  const auto f = boat::cross_flow(kHull, 1025.0, 0.4, 0.0);
  EXPECT_NEAR(f.Y, 0.5 * 1025.0 * 0.56 * 0.16 * (2.0 / 3.0) * 0.25 * 8.8, 1e-9);
  EXPECT_NEAR(f.N, 0.0, 1e-12);
}

TEST(HullCrossFlow, ResistsMotionAndIsOddInVelocity) {
  const auto a = boat::cross_flow(kHull, 1025.0, 0.2, 0.1);
  const auto b = boat::cross_flow(kHull, 1025.0, -0.2, -0.1);
  EXPECT_GT(a.Y, 0.0);
  EXPECT_GT(a.N, 0.0);
  EXPECT_DOUBLE_EQ(a.Y, -b.Y);
  EXPECT_DOUBLE_EQ(a.N, -b.N);
}

}  // namespace
}  // namespace leeway
