#include "leeway/core/atan2.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "leeway/core/rng.hpp"

namespace leeway {
namespace {

using core::fast_atan2;

// Distance in units in the last place of the reference.
double ulps(double got, double want) {
  const double ulp = std::nextafter(std::fabs(want), INFINITY) - std::fabs(want);
  return std::fabs(got - want) / ulp;
}

// Against glibc's correctly rounded atan2 over every quadrant and octant, ratios from 1e-9 to
// 1e9, and the boundaries of the sixteenths the reduction splits at: never more than 2 ulp.
TEST(FastAtan2, WithinTwoUlpEverywhere) {
  auto rng = core::make_rng(11, 0);
  double worst = 0.0;
  for (int i = 0; i < 2000000; ++i) {
    const double r = std::pow(10.0, -9.0 + 18.0 * core::uniform01(rng));
    const double a = 2.0 * M_PI * core::uniform01(rng);
    const double y = r * std::sin(a) * (i % 7 == 0 ? 1e-9 : 1.0), x = r * std::cos(a);
    worst = std::max(worst, ulps(fast_atan2(y, x), std::atan2(y, x)));
  }
  for (int j = 0; j <= 16; ++j)
    for (double eps : {-1e-15, 0.0, 1e-15})
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
          const double t = j / 16.0 + (j / 16.0 + 1.0 / 32.0) * eps + (j < 16 ? 1.0 / 32.0 : 0.0);
          for (double tt : {j / 16.0 + eps, t}) {
            worst = std::max(worst, ulps(fast_atan2(sy * tt, sx), std::atan2(sy * tt, sx)));
            worst = std::max(worst, ulps(fast_atan2(sy, sx * tt), std::atan2(sy, sx * tt)));
          }
        }
  RecordProperty("worst_ulp", std::to_string(worst));
  EXPECT_LE(worst, 2.0);
}

// The table of atan(j / 16) the reduction adds back is the library's, to the last bit.
TEST(FastAtan2, SixteenthsTableIsCorrectlyRounded) {
  for (int j = 0; j <= 16; ++j) EXPECT_EQ(core::detail::kAtanSixteenths[j], std::atan(j / 16.0)) << j;
}

// The library's conventions where the reduction does not apply: signed zeros, infinities, NaN.
TEST(FastAtan2, SpecialValuesAsTheLibrary) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (double y : {0.0, -0.0, 1.0, -1.0, inf, -inf})
    for (double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      const double want = std::atan2(y, x), got = fast_atan2(y, x);
      EXPECT_EQ(got, want) << y << " " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << " " << x;
    }
  EXPECT_TRUE(std::isnan(fast_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fast_atan2(1.0, nan)));
  EXPECT_TRUE(std::isnan(fast_atan2(nan, nan)));
  // Exact quadrant values to the last bit, as the inflow angles' wrap_pi relies on.
  EXPECT_EQ(fast_atan2(1.0, -1.0), std::atan2(1.0, -1.0));
  EXPECT_EQ(fast_atan2(-1e-300, -1.0), std::atan2(-1e-300, -1.0));
}

}  // namespace
}  // namespace leeway
