// Tests for leeway/core/rng.hpp: seeded streams, uniform01, standard_normal.

#include "leeway/core/rng.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace {

using leeway::core::make_rng;
using leeway::core::Rng;
using leeway::core::standard_normal;
using leeway::core::uniform01;

std::vector<std::uint64_t> draws(Rng rng, int n) {
  std::vector<std::uint64_t> v(n);
  for (auto& x : v) x = rng();
  return v;
}

TEST(MakeRng, DeterministicForSeedAndStream) {
  EXPECT_EQ(draws(make_rng(42, 1), 1000), draws(make_rng(42, 1), 1000));
  Rng a = make_rng(7, 3), b = make_rng(7, 3);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
}

TEST(MakeRng, StreamsAndSeedsDiffer) {
  const auto base = draws(make_rng(42, 1), 100);
  EXPECT_NE(base, draws(make_rng(42, 2), 100));              // other stream
  EXPECT_NE(base, draws(make_rng(43, 1), 100));              // other seed
  EXPECT_NE(base, draws(make_rng(42 + (1ull << 32), 1), 100));  // high half of the seed counts
  EXPECT_NE(base, draws(make_rng(42, 1 + (1ull << 32)), 100));  // high half of the stream too
  EXPECT_NE(draws(make_rng(1, 2), 100), draws(make_rng(2, 1), 100));  // seed/stream not swappable
}

TEST(Uniform01, BitExactDefinitionAndRange) {
  // uniform01 is the top 53 bits of one draw scaled by 2^-53: check against a copy.
  Rng a = make_rng(5, 0), b = make_rng(5, 0);
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform01(a);
    EXPECT_EQ(u, static_cast<double>(b() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Uniform01, MomentsOver1e5Draws) {
  // Mean 1/2 and variance 1/12; standard errors are sqrt(1/12 / n) = 9.1e-4 and
  // sqrt(1/180 / n) = 2.4e-4 for n = 1e5. Tolerances are ~5 standard errors (the seed is fixed,
  // so the test cannot flake; a wrong scaling would miss by far more).
  Rng rng = make_rng(2024, 0);
  const int n = 100000;
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    s += u;
    s2 += u * u;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5e-3);
  EXPECT_NEAR(var, 1.0 / 12.0, 1.2e-3);
}

TEST(StandardNormal, MomentsOver1e5Draws) {
  // n = 1e5: standard error of the mean 1/sqrt(n) = 3.2e-3, of the variance sqrt(2/n) = 4.5e-3,
  // of the 4th moment sqrt(96/n) = 3.1e-2, of P(|x| < 1) sqrt(p (1-p) / n) = 1.5e-3.
  // Tolerances are 5 standard errors.
  Rng rng = make_rng(99, 4);
  const int n = 100000;
  double s = 0.0, s2 = 0.0, s4 = 0.0;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    ASSERT_TRUE(std::isfinite(x));
    s += x;
    s2 += x * x;
    s4 += x * x * x * x;
    inside += std::abs(x) < 1.0;
  }
  const double mean = s / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.016);
  EXPECT_NEAR(var, 1.0, 0.023);
  EXPECT_NEAR(s4 / n, 3.0, 0.16);
  EXPECT_NEAR(static_cast<double>(inside) / n, 0.682689492, 0.0075);
}

}  // namespace
