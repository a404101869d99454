// The local tangent plane against the ellipsoid's radii of curvature, and UTC times as NMEA
// writes them.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "leeway/geo/local_frame.hpp"
#include "leeway/geo/utc_time.hpp"

namespace {

using leeway::geo::LocalFrame;

// WGS84 radii of curvature at latitude phi: meridional M and prime vertical N (m).
constexpr double kA = 6378137.0, kF = 1.0 / 298.257223563;
double meridian_radius(double phi) {
  const double e2 = kF * (2 - kF), s = std::sin(phi);
  return kA * (1 - e2) / std::pow(1 - e2 * s * s, 1.5);
}
double normal_radius(double phi) {
  const double e2 = kF * (2 - kF), s = std::sin(phi);
  return kA / std::sqrt(1 - e2 * s * s);
}
constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(LocalFrame, OriginIsZero) {
  const LocalFrame f(54.38, 10.19);
  const auto p = f.to_geodetic(0.0, 0.0);
  EXPECT_NEAR(p.lat_deg, 54.38, 1e-12);
  EXPECT_NEAR(p.lon_deg, 10.19, 1e-12);
}

TEST(LocalFrame, SmallStepsFollowTheRadiiOfCurvature) {
  // 100 m along north and east: the plane and the ellipsoid differ by d^3 / (3 R^2), well under
  // a millimetre, so the angles are d / M and d / (N cos phi).
  for (double lat : {-60.0, 0.0, 54.38}) {
    const LocalFrame f(lat, -3.0);
    const double phi = lat * kDeg;
    const auto n = f.to_geodetic(100.0, 0.0);
    EXPECT_NEAR((n.lat_deg - lat) * kDeg * meridian_radius(phi), 100.0, 2e-3) << lat;
    EXPECT_NEAR(n.lon_deg, -3.0, 1e-12);
    const auto e = f.to_geodetic(0.0, 100.0);
    EXPECT_NEAR((e.lon_deg + 3.0) * kDeg * normal_radius(phi) * std::cos(phi), 100.0, 2e-3) << lat;
  }
}

TEST(LocalFrame, RoundTripsToAMillimetreOver20km) {
  const LocalFrame f(54.38, 10.19);
  for (double n : {-20000.0, -150.0, 0.0, 3000.0, 20000.0})
    for (double e : {-20000.0, 17.0, 20000.0}) {
      const auto p = f.to_geodetic(n, e);
      const auto back = f.to_local(p.lat_deg, p.lon_deg);
      EXPECT_NEAR(back.north_m, n, 1e-3);
      EXPECT_NEAR(back.east_m, e, 1e-3);
    }
}

TEST(LocalFrame, CrossesTheAntimeridian) {
  const LocalFrame f(-17.0, 179.9995);
  const auto p = f.to_geodetic(0.0, 200.0);
  EXPECT_LT(p.lon_deg, -179.99);  // wrapped, not 180.0014
}

TEST(LocalFrame, RefusesAnOriginOffTheEarth) {
  EXPECT_THROW(LocalFrame(91.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(0.0, 181.0), std::invalid_argument);
  EXPECT_THROW(LocalFrame(std::nan(""), 0.0), std::invalid_argument);
}

TEST(UtcTime, ParsesAndSplits) {
  const auto t = leeway::geo::parse_utc("2026-06-21T10:00:00Z");
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(*t, 1782036000.0);  // date -u -d 2026-06-21T10:00:00Z +%s
  EXPECT_DOUBLE_EQ(*leeway::geo::parse_utc("1970-01-01 00:00:01.25Z"), 1.25);
  const auto c = leeway::geo::civil_from_epoch(*t + 3723.456);
  EXPECT_EQ(c.year, 2026);
  EXPECT_EQ(c.month, 6);
  EXPECT_EQ(c.day, 21);
  EXPECT_EQ(c.hour, 11);
  EXPECT_EQ(c.minute, 2);
  EXPECT_EQ(c.second, 3);
  EXPECT_EQ(c.centisecond, 46);  // rounded, not cut
}

TEST(UtcTime, RoundingCarriesIntoTheDate) {
  const double new_year = *leeway::geo::parse_utc("2027-01-01T00:00:00Z");
  const auto c = leeway::geo::civil_from_epoch(new_year - 0.004);
  EXPECT_EQ(c.year, 2027);
  EXPECT_EQ(c.month, 1);
  EXPECT_EQ(c.day, 1);
  EXPECT_EQ(c.hour + c.minute + c.second + c.centisecond, 0);
  EXPECT_EQ(leeway::geo::iso_utc(new_year - 0.006), "2026-12-31T23:59:59.99Z");
}

TEST(UtcTime, LeapDaysAndBadText) {
  EXPECT_TRUE(leeway::geo::parse_utc("2028-02-29T12:00:00Z"));
  EXPECT_FALSE(leeway::geo::parse_utc("2027-02-29T12:00:00Z"));
  EXPECT_FALSE(leeway::geo::parse_utc("2100-01-01T00:00:00Z"));
  EXPECT_FALSE(leeway::geo::parse_utc("2026-06-21T24:00:00Z"));
  EXPECT_FALSE(leeway::geo::parse_utc("2026-06-21T10:00:00"));  // no Z: not UTC
  EXPECT_FALSE(leeway::geo::parse_utc("2026-06-21T10:00:00.Z"));
  EXPECT_FALSE(leeway::geo::parse_utc("2026-6-21T10:00:00Z"));
  EXPECT_FALSE(leeway::geo::parse_utc(""));
}

}  // namespace
