// Tests for leeway/env/wind_profile.hpp: the log profile of paper 1, eq 40.

#include "leeway/env/wind_profile.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using leeway::env::kSurfaceDragCoefficient;
using leeway::env::mean_wind_speed;
using leeway::env::roughness_length;

TEST(WindProfile, ExactAtTenMetres) {
  // z0 is defined so that (5/2) sqrt(k) ln(10 / z0) = 1: U_m(10 m) = U_m10. Only rounding
  // of exp and log remains (1e-12 relative is ~5000 ulps, generous).
  for (double U : {0.5, 5.0, 12.0, 30.0})
    EXPECT_NEAR(mean_wind_speed(U, 10.0), U, 1e-12 * U) << U;
  for (double k : {0.001, 0.0026, 0.005})
    EXPECT_NEAR(mean_wind_speed(7.0, 10.0, k), 7.0, 1e-12 * 7.0) << k;
}

TEST(WindProfile, RoughnessLength) {
  EXPECT_EQ(kSurfaceDragCoefficient, 0.0026);
  // 10 exp(-2 / (5 sqrt 0.0026)) = 10 exp(-7.8446) = 3.918445e-3 m (hand value): ~3.9 mm.
  EXPECT_NEAR(roughness_length(), 3.918445293960586e-3, 1e-15);
  EXPECT_NEAR(roughness_length(), 3.9e-3, 0.05e-3);
  // Rougher sea (larger k), longer roughness length.
  EXPECT_GT(roughness_length(0.005), roughness_length(0.0026));
}

TEST(WindProfile, LogLawShape) {
  const double U = 5.0, k = kSurfaceDragCoefficient;
  // Equal height ratios give equal speed steps: U (5/2) sqrt(k) ln 2 per doubling.
  const double step = U * 2.5 * std::sqrt(k) * std::log(2.0);
  for (double h : {0.1, 1.0, 2.6, 10.0, 40.0})
    EXPECT_NEAR(mean_wind_speed(U, 2.0 * h) - mean_wind_speed(U, h), step, 1e-12) << h;
  // Linear in U_m10.
  EXPECT_NEAR(mean_wind_speed(10.0, 5.2), 2.0 * mean_wind_speed(5.0, 5.2), 1e-12);
  // Hand value at the sail's centre of effort of paper 1 (h1 = 5.2 m, U = 5 m/s):
  // 5 (1 + 0.12748 ln 0.52) = 4.5832 m/s.
  EXPECT_NEAR(mean_wind_speed(5.0, 5.2), 5.0 * (1.0 + 2.5 * std::sqrt(k) * std::log(0.52)), 1e-12);
  EXPECT_NEAR(mean_wind_speed(5.0, 5.2), 4.5832, 1e-4);
}

TEST(WindProfile, MonotoneInHeight) {
  double prev = mean_wind_speed(5.0, roughness_length());
  for (double h = 0.004; h < 100.0; h *= 1.05) {
    const double u = mean_wind_speed(5.0, h);
    EXPECT_GT(u, prev) << h;
    prev = u;
  }
}

TEST(WindProfile, ZeroAtAndBelowRoughnessLength) {
  const double z0 = roughness_length();
  EXPECT_EQ(mean_wind_speed(5.0, z0), 0.0);
  EXPECT_EQ(mean_wind_speed(5.0, 0.5 * z0), 0.0);
  EXPECT_EQ(mean_wind_speed(5.0, 0.0), 0.0);
  EXPECT_EQ(mean_wind_speed(5.0, -2.0), 0.0);  // below the sea surface (a capsized mast)
  // Just above z0 it starts from zero, continuously (no jump): ln(1 + 1e-6) ~ 1e-6.
  EXPECT_GT(mean_wind_speed(5.0, z0 * (1.0 + 1e-6)), 0.0);
  EXPECT_LT(mean_wind_speed(5.0, z0 * (1.0 + 1e-6)), 1e-5);
}

}  // namespace
