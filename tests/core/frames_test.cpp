// Tests for leeway/core/frames.hpp: J_2D, earth_to_body, polar_toward.

#include "leeway/core/frames.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/rng.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::earth_to_body;
using leeway::core::J_2D;
using leeway::core::kPi;
using leeway::core::polar_toward;
using leeway::core::Vec2;

// All values are O(10), so 1e-13 absolute is a few hundred ulps: rounding only.
constexpr double kTol = 1e-13;

TEST(Frames, EarthToBodyIsJ2DTransposed) {
  auto rng = leeway::core::make_rng(11, 0);
  for (int i = 0; i < 500; ++i) {
    const double psi = 4.0 * kPi * (leeway::core::uniform01(rng) - 0.5);
    const double phi = 1.4 * (leeway::core::uniform01(rng) - 0.5);
    const Vec2 v(20.0 * (leeway::core::uniform01(rng) - 0.5),
                 20.0 * (leeway::core::uniform01(rng) - 0.5));
    const Vec2 expected = J_2D(psi, phi).transpose() * v;  // paper 1, eq 25
    const Vec2 got = earth_to_body(psi, phi, v);
    EXPECT_NEAR(got.x(), expected.x(), kTol);
    EXPECT_NEAR(got.y(), expected.y(), kTol);
  }
}

TEST(Frames, J2DMapsBodyAxesToHeading) {
  // Body x (forward) at heading psi points to (cos psi, sin psi) in (north, east): psi clockwise
  // from north, so psi = 90 deg is east.
  const Vec2 fwd = J_2D(deg2rad(90.0), 0.0) * Vec2(1.0, 0.0);
  EXPECT_NEAR(fwd.x(), 0.0, kTol);
  EXPECT_NEAR(fwd.y(), 1.0, kTol);
  // Body y (starboard) at heading north points east; heel shortens it by cos(phi).
  const double phi = deg2rad(30.0);
  const Vec2 stbd = J_2D(0.0, phi) * Vec2(0.0, 1.0);
  EXPECT_NEAR(stbd.x(), 0.0, kTol);
  EXPECT_NEAR(stbd.y(), std::cos(phi), kTol);
  // Upright, J_2D is a rotation: orthogonal with determinant 1.
  const Eigen::Matrix2d J = J_2D(1.234, 0.0);
  EXPECT_NEAR((J.transpose() * J - Eigen::Matrix2d::Identity()).norm(), 0.0, kTol);
  EXPECT_NEAR(J.determinant(), 1.0, kTol);
  // Heeled, det = cos(phi): sway is projected onto the horizontal plane.
  EXPECT_NEAR(J_2D(0.3, phi).determinant(), std::cos(phi), kTol);
}

TEST(Frames, EarthToBodyPhysicalCases) {
  // Heading north, wind blowing toward south (from ahead): it blows aft along -x'.
  Vec2 b = earth_to_body(0.0, 0.0, Vec2(-5.0, 0.0));
  EXPECT_NEAR(b.x(), -5.0, kTol);
  EXPECT_NEAR(b.y(), 0.0, kTol);
  // Heading east, a current toward south sets the boat to starboard (+y').
  b = earth_to_body(deg2rad(90.0), 0.0, Vec2(-1.0, 0.0));
  EXPECT_NEAR(b.x(), 0.0, kTol);
  EXPECT_NEAR(b.y(), 1.0, kTol);
  // Upright, lengths are preserved (rotation) at any heading.
  const Vec2 v(3.0, -4.0);
  for (double psi = -7.0; psi < 7.0; psi += 0.3)
    EXPECT_NEAR(earth_to_body(psi, 0.0, v).norm(), 5.0, kTol);
  // Rotation invariance: turning the boat and the vector by the same angle changes nothing.
  const double d = 0.7;
  const Vec2 v_rot = J_2D(d, 0.0) * v;
  const Vec2 b1 = earth_to_body(0.2, 0.4, v), b2 = earth_to_body(0.2 + d, 0.4, v_rot);
  EXPECT_NEAR(b1.x(), b2.x(), kTol);
  EXPECT_NEAR(b1.y(), b2.y(), kTol);
}

TEST(Frames, PolarToward) {
  const Vec2 n = polar_toward(2.0, 0.0);
  EXPECT_NEAR(n.x(), 2.0, kTol);
  EXPECT_NEAR(n.y(), 0.0, kTol);
  const Vec2 e = polar_toward(2.0, deg2rad(90.0));
  EXPECT_NEAR(e.x(), 0.0, kTol);
  EXPECT_NEAR(e.y(), 2.0, kTol);
  // Length and direction come back for any direction.
  for (double dir = -kPi; dir < kPi; dir += 0.05) {
    const Vec2 v = polar_toward(3.5, dir);
    EXPECT_NEAR(v.norm(), 3.5, kTol);
    EXPECT_NEAR(std::atan2(v.y(), v.x()), dir, 1e-12) << dir;
  }
  // Wind from 310 deg blows toward 130 deg (paper 1's run): south-east.
  const Vec2 w = polar_toward(5.0, deg2rad(130.0));
  EXPECT_LT(w.x(), 0.0);
  EXPECT_GT(w.y(), 0.0);
}

}  // namespace
