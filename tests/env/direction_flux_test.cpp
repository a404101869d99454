// Tests for leeway/env/direction_flux.hpp: the saturated random walk of the wind direction
// (paper 1, eq 43).

#include "leeway/env/direction_flux.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/rng.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::InputError;
using leeway::core::make_rng;
using leeway::env::DirectionFlux;
using leeway::env::DirectionFluxSynthesis;

const double kLimit = deg2rad(5.0);  // paper 1: saturated at 5 deg

DirectionFlux make_flux(double sigma, double limit, double duration, std::uint64_t seed,
                        double dt = 0.05) {
  auto rng = make_rng(seed, 2);
  return DirectionFlux(DirectionFluxSynthesis{sigma, limit, dt, duration}, rng);
}

TEST(DirectionFlux, NeverExceedsLimitUnderStrongNoise) {
  // sigma sqrt(dt) = 0.22 rad per step, 2.6 times the limit: saturation is hit all the time.
  const DirectionFlux f = make_flux(1.0, kLimit, 2000.0, 31);
  double max_abs = 0.0;
  for (double t = 0.0; t <= 2000.0; t += 0.0173) {
    const double v = f(t);
    ASSERT_LE(std::abs(v), kLimit) << t;
    max_abs = std::max(max_abs, std::abs(v));
  }
  // And it does reach the limit (the clamp is active, not just a small walk).
  EXPECT_EQ(max_abs, kLimit);
}

TEST(DirectionFlux, ZeroNoiseGivesZero) {
  const DirectionFlux f = make_flux(0.0, kLimit, 100.0, 5);
  EXPECT_FALSE(f.empty());
  for (double t = -1.0; t < 110.0; t += 0.77) EXPECT_EQ(f(t), 0.0);
}

TEST(DirectionFlux, StartsAtZero) {
  // flux(0) = 0: the mean direction is the scenario's at the start of every run.
  for (std::uint64_t seed = 0; seed < 20; ++seed) EXPECT_EQ(make_flux(0.1, kLimit, 10.0, seed)(0.0), 0.0);
}

TEST(DirectionFlux, SeededDeterminism) {
  const DirectionFlux a = make_flux(0.05, kLimit, 200.0, 8);
  const DirectionFlux b = make_flux(0.05, kLimit, 200.0, 8);
  const DirectionFlux c = make_flux(0.05, kLimit, 200.0, 9);
  int differ = 0;
  for (double t = 0.1; t <= 200.0; t += 0.1) {
    EXPECT_EQ(a(t), b(t));
    differ += a(t) != c(t);
  }
  EXPECT_GT(differ, 1900);
}

TEST(DirectionFlux, LinearBetweenGridPointsAndHeldBeyondEnds) {
  const DirectionFlux f = make_flux(0.05, kLimit, 10.0, 3);
  for (int k = 0; k < 200; ++k) {
    const double t0 = k * 0.05, v0 = f(t0), v1 = f((k + 1) * 0.05);
    // 1e-14: rounding of t / dt; the flux is O(1e-2) rad.
    EXPECT_NEAR(f(t0 + 0.3 * 0.05), v0 + 0.3 * (v1 - v0), 1e-14);
  }
  EXPECT_EQ(f(-3.0), 0.0);
  EXPECT_EQ(f(1e5), f(10.1));  // past the last grid point (10.05 s)
}

TEST(DirectionFlux, SpreadGrowsLikeSigmaSqrtT) {
  // Before saturation the flux is a Brownian motion: Var flux(t) = sigma^2 t. sigma is chosen
  // so that sigma sqrt(25 s) = limit / 5: a path touches the limit before 25 s with probability
  // 2 P(Z > 5) ~ 6e-7, so the clamp plays no part. Over M = 4000 seeds the sample variance has a
  // relative standard error sqrt(2 / M) = 2.2 %; the tolerance of 10 % is 4.5 of them. The seeds
  // are fixed, so the test is deterministic.
  const double sigma = kLimit / 5.0 / 5.0;
  const int M = 4000;
  const std::vector<double> times{1.0, 4.0, 9.0, 16.0, 25.0};
  std::vector<double> sum(times.size(), 0.0), sum2(times.size(), 0.0);
  for (int m = 0; m < M; ++m) {
    const DirectionFlux f = make_flux(sigma, kLimit, 25.0, 500 + m);
    for (std::size_t i = 0; i < times.size(); ++i) {
      const double v = f(times[i]);
      sum[i] += v;
      sum2[i] += v * v;
    }
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double mean = sum[i] / M, var = sum2[i] / M - mean * mean;
    const double expected = sigma * sigma * times[i];
    EXPECT_NEAR(var / expected, 1.0, 0.10) << "t = " << times[i];
    // Mean 0 with standard error sigma sqrt(t / M); 4.5 standard errors.
    EXPECT_LT(std::abs(mean), 4.5 * std::sqrt(expected / M)) << "t = " << times[i];
  }
}

TEST(DirectionFlux, SaturatesAtLongTimes) {
  // Long after L^2 / sigma^2 the clamped walk forgets its start and fills [-L, L] almost
  // uniformly (variance L^2 / 3), far below the free sigma^2 t. With a step sd of L / 20 the
  // discrete clamp adds small atoms at +-L; 20 % covers that and the sampling error of 2000
  // seeds (3.2 %).
  const double sigma = kLimit / 20.0 / std::sqrt(0.05);
  const int M = 2000;
  double sum2 = 0.0;
  for (int m = 0; m < M; ++m) {
    const double v = make_flux(sigma, kLimit, 400.0, 9000 + m)(400.0);
    sum2 += v * v;
  }
  const double var = sum2 / M;
  EXPECT_NEAR(var / (kLimit * kLimit / 3.0), 1.0, 0.20);
  EXPECT_LT(var, 0.1 * sigma * sigma * 400.0);
}

TEST(DirectionFlux, RejectsBadSynthesis) {
  auto rng = make_rng(1, 2);
  EXPECT_THROW(DirectionFlux(DirectionFluxSynthesis{0.1, kLimit, 0.0, 10.0}, rng), InputError);
  EXPECT_THROW(DirectionFlux(DirectionFluxSynthesis{0.1, kLimit, 0.05, -1.0}, rng), InputError);
  EXPECT_THROW(DirectionFlux(DirectionFluxSynthesis{-0.1, kLimit, 0.05, 10.0}, rng), InputError);
  EXPECT_THROW(DirectionFlux(DirectionFluxSynthesis{0.1, -kLimit, 0.05, 10.0}, rng), InputError);
  EXPECT_TRUE(DirectionFlux().empty());
}

}  // namespace
