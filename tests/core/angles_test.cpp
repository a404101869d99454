// Tests for leeway/core/angles.hpp: wrap_pi, wrap_2pi, compass_deg, deg <-> rad, sign.

#include "leeway/core/angles.hpp"

#include <cmath>
#include <cstdio>
#include <ios>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using leeway::core::compass_deg;
using leeway::core::deg2rad;
using leeway::core::kPi;
using leeway::core::rad2deg;
using leeway::core::sign;
using leeway::core::wrap_2pi;
using leeway::core::wrap_pi;

// (a - w) / (2 pi) must be a whole number: wrapping only removes full turns. The tolerance is a
// few ulps of |a| / (2 pi), the rounding of a + pi inside fmod.
void expect_whole_turns(double a, double w) {
  const double turns = (a - w) / (2.0 * kPi);
  EXPECT_NEAR(turns, std::round(turns), 1e-12 * (1.0 + std::abs(a))) << "a = " << a;
}

TEST(WrapPi, IdentityInsideRange) {
  // Inside [-pi, pi) the value must come back bit for bit: no fmod round trip.
  for (double a : {-kPi, -3.0, -1.0, -1e-300, 0.0, 1e-300, 0.5, 2.0, 3.14159,
                   std::nextafter(kPi, 0.0)}) {
    EXPECT_EQ(wrap_pi(a), a) << a;
  }
}

TEST(WrapPi, PiMapsToMinusPi) {
  // The interval is half open: +pi is the same angle as -pi and must map onto it.
  EXPECT_EQ(wrap_pi(kPi), -kPi);
  EXPECT_EQ(wrap_pi(3.0 * kPi), -kPi);
  EXPECT_EQ(wrap_pi(-3.0 * kPi), -kPi);
}

TEST(WrapPi, RangeAndWholeTurnsOverSweep) {
  int n = 0;
  for (double a = -100.0; a <= 100.0; a += 0.0137, ++n) {
    const double w = wrap_pi(a);
    EXPECT_GE(w, -kPi) << a;
    EXPECT_LT(w, kPi) << a;
    expect_whole_turns(a, w);
  }
  EXPECT_GT(n, 10000);
}

TEST(WrapPi, KnownValues) {
  // Hand values: 270 deg is -90 deg, -270 deg is +90 deg, 370 deg is 10 deg.
  EXPECT_NEAR(wrap_pi(deg2rad(270.0)), deg2rad(-90.0), 1e-15);
  EXPECT_NEAR(wrap_pi(deg2rad(-270.0)), deg2rad(90.0), 1e-15);
  EXPECT_NEAR(wrap_pi(deg2rad(370.0)), deg2rad(10.0), 1e-14);
  EXPECT_NEAR(wrap_pi(2.0 * kPi), 0.0, 1e-15);
  // Heading difference across north: 350 deg to 10 deg is +20 deg, not -340 deg.
  EXPECT_NEAR(wrap_pi(deg2rad(10.0) - deg2rad(350.0)), deg2rad(20.0), 1e-14);
}

TEST(WrapPi, LargeMagnitudesStayInRange) {
  for (double a : {1e6, -1e6, 1e10, -1e10, 12345.678, -98765.4321}) {
    const double w = wrap_pi(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    expect_whole_turns(a, w);
  }
}

TEST(WrapPi, HalfOpenRangeAtTheEdgesOfEachTurn) {
  // A few ulps either side of every odd multiple of pi (where the result jumps from pi to -pi),
  // and of +-3 pi (where the one-turn shortcut hands over to fmod): the result must stay in
  // [-pi, pi) although a +- 2 pi rounds. Regression: the fmod-only version returned +pi for
  // a = nextafter(-pi, -inf) (-pi - 4e-16 + 2 pi rounded up to 2 pi before subtracting pi).
  std::vector<double> centres{3.0 * kPi, -3.0 * kPi};
  for (int k = -50; k <= 50; ++k) centres.push_back((2 * k + 1) * kPi);
  for (double c : centres) {
    double a = c;
    for (int i = 0; i < 20; ++i) a = std::nextafter(a, -1e9);
    for (int i = 0; i < 40; ++i, a = std::nextafter(a, 1e9)) {
      const double w = wrap_pi(a);
      ASSERT_GE(w, -kPi) << std::hexfloat << a;
      ASSERT_LT(w, kPi) << std::hexfloat << a;
      expect_whole_turns(a, w);
    }
  }
  EXPECT_LT(wrap_pi(std::nextafter(-kPi, -10.0)), kPi);
  EXPECT_NEAR(wrap_pi(std::nextafter(-kPi, -10.0)), kPi, 1e-15);  // just below +pi
}

TEST(Wrap2Pi, RangeAndWholeTurns) {
  for (double a = -50.0; a <= 50.0; a += 0.0173) {
    const double w = wrap_2pi(a);
    EXPECT_GE(w, 0.0) << a;
    EXPECT_LT(w, 2.0 * kPi) << a;
    expect_whole_turns(a, w);
  }
  EXPECT_NEAR(wrap_2pi(deg2rad(-90.0)), deg2rad(270.0), 1e-14);
  EXPECT_EQ(wrap_2pi(0.0), 0.0);
  EXPECT_NEAR(wrap_2pi(2.0 * kPi), 0.0, 1e-15);
}

// Whole negative turns land on +0, not -0 (which prints as -0.0000 in trajectory.csv); EXPECT_GE
// alone cannot tell them apart.
TEST(Wrap2Pi, WholeNegativeTurnsGivePositiveZero) {
  for (double a : {-2.0 * kPi, -4.0 * kPi, -0.0}) {
    EXPECT_EQ(wrap_2pi(a), 0.0) << a;
    EXPECT_FALSE(std::signbit(wrap_2pi(a))) << a;
  }
}

TEST(Wrap2Pi, TinyNegativeStaysInHalfOpenRange) {
  // Regression: for -4.4e-16 < a < 0, fmod returns a and a + 2 pi rounds to exactly 2 pi, so a
  // heading of -1e-17 rad came out as 2 pi (360 deg), outside [0, 2 pi).
  for (double a : {-1e-17, -1e-300, std::nextafter(0.0, -1.0), std::nextafter(2.0 * kPi, 0.0)}) {
    const double w = wrap_2pi(a);
    EXPECT_GE(w, 0.0) << a;
    EXPECT_LT(w, 2.0 * kPi) << a;
  }
  EXPECT_EQ(wrap_2pi(-1e-17), 0.0);  // the nearest angle in range
}

TEST(CompassDeg, NeverPrintsAs360) {
  // A bearing just below 360 deg must not print as "360.0..." at the requested decimals: it is
  // 0 instead. Checked by printing, at 0 to 6 decimals, bearings from 359.98 deg up to 360 deg
  // and from tiny negative angles.
  for (int decimals = 0; decimals <= 6; ++decimals) {
    std::vector<double> rads{-1e-17, -1e-9, std::nextafter(2.0 * kPi, 0.0)};
    for (double d = 359.98; d < 360.0; d += 1e-5) rads.push_back(deg2rad(d));
    for (double r : rads) {
      const double c = compass_deg(r, decimals);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*f", decimals, c);
      EXPECT_NE(std::string(buf).rfind("360", 0), 0u) << buf << " from " << r;
      EXPECT_GE(c, 0.0);
      EXPECT_LT(c, 360.0);
    }
  }
  // Ordinary bearings: degrees in [0, 360), "from" angles converted by wrapping.
  EXPECT_NEAR(compass_deg(deg2rad(-90.0), 1), 270.0, 1e-12);
  EXPECT_NEAR(compass_deg(deg2rad(310.0), 2), 310.0, 1e-12);
  EXPECT_NEAR(compass_deg(deg2rad(359.9994), 3), 359.9994, 1e-9);  // prints 359.999: kept
  EXPECT_EQ(compass_deg(deg2rad(359.9996), 3), 0.0);               // would print 360.000
}

TEST(DegRad, KnownValuesAndRoundTrip) {
  static_assert(deg2rad(180.0) == kPi);  // constexpr and exact: 180 * (pi / 180)
  EXPECT_DOUBLE_EQ(deg2rad(90.0), kPi / 2.0);
  EXPECT_DOUBLE_EQ(deg2rad(-45.0), -kPi / 4.0);
  EXPECT_DOUBLE_EQ(rad2deg(kPi), 180.0);
  EXPECT_DOUBLE_EQ(rad2deg(1.0), 57.295779513082323);
  // Round trip: two roundings, so agreement to a few ulps (1e-15 relative).
  for (double d = -720.0; d <= 720.0; d += 0.37) {
    EXPECT_NEAR(rad2deg(deg2rad(d)), d, 1e-15 * (1.0 + std::abs(d))) << d;
  }
  for (double r = -10.0; r <= 10.0; r += 0.011) {
    EXPECT_NEAR(deg2rad(rad2deg(r)), r, 1e-15 * (1.0 + std::abs(r))) << r;
  }
}

TEST(Sign, ThreeValued) {
  static_assert(sign(0.0) == 0.0);
  EXPECT_EQ(sign(3.5), 1.0);
  EXPECT_EQ(sign(-1e-300), -1.0);
  EXPECT_EQ(sign(0.0), 0.0);
  EXPECT_EQ(sign(-0.0), 0.0);
  EXPECT_EQ(sign(std::numeric_limits<double>::infinity()), 1.0);
}

}  // namespace
