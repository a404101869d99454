// Tests for leeway/foil/foil.hpp: aspect-ratio correction (paper 1, eq 23), viscous drag
// (eq 24) and lift/drag forces (eqs 21-22).

#include "leeway/foil/foil.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/foil/friction.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::kPi;
using leeway::foil::Coefficients;
using leeway::foil::Foil;
using leeway::foil::FoilGeometry;
using leeway::foil::FoilTable;
using leeway::foil::ittc_friction;
using leeway::foil::kSeaWaterKinematicViscosity;
using leeway::foil::lift_drag;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNu = kSeaWaterKinematicViscosity;

// Paper 1's keel: A_k = 0.93 m^2, Asp_k = 1.75, 2-D section data (Asp_0 infinite).
Foil keel(bool viscous, double table_aspect_ratio = kInf) {
  FoilGeometry g;
  g.area = 0.93;
  g.aspect_ratio = 1.75;
  g.table_aspect_ratio = table_aspect_ratio;
  g.thickness_ratio = 0.09;
  g.viscous_drag = viscous;
  return {FoilTable::from_embedded("data/foils/naca0015_sheldahl_klimas.csv"), g};
}

TEST(FoilGeometry, ChordFromAreaAndAspectRatio) {
  FoilGeometry g;
  g.area = 0.93;
  g.aspect_ratio = 1.75;
  EXPECT_NEAR(g.chord(), 0.7289914755527471, 1e-15);  // sqrt(0.93 / 1.75): NOTES' 0.729 m
  g.area = 0.30;
  g.aspect_ratio = 2.97;
  EXPECT_NEAR(g.chord(), 0.318, 5e-4);  // the rudder's 0.318 m
  g.aspect_ratio = kInf;
  EXPECT_EQ(g.chord(), 0.0);
}

TEST(Foil, Eq23WithInfiniteTableAspectRatio) {
  // C_L = C_l0 / (1 + 2 / Asp) when Asp_0 = infinity; drag is not scaled by eq 23. The table
  // is looked up at Re = V c / nu; both sides do the same arithmetic up to one division, so
  // 1e-14 relative.
  const Foil f = keel(false);
  const double c = std::sqrt(0.93 / 1.75);
  for (double V : {0.05, 0.5, 2.0, 4.0}) {
    const double re = V * c / kNu;
    for (double a = -kPi; a < kPi; a += 0.0371) {
      const Coefficients tab = f.table().at(a, re);
      const Coefficients got = f.coefficients(a, V, kNu);
      EXPECT_NEAR(got.cl, tab.cl / (1.0 + 2.0 / 1.75), 1e-14) << a << " " << V;
      EXPECT_EQ(got.cd, tab.cd) << a << " " << V;
    }
  }
  // Hand value: at 10 deg and V = 2 m/s (Re = 1.225e6), the factor 1 / (1 + 2 / 1.75) = 0.4667
  // cuts the 2-D lift by more than half.
  const double cl2d = f.table().at(deg2rad(10.0), 2.0 * c / kNu).cl;
  EXPECT_GT(cl2d, 0.5);
  EXPECT_NEAR(f.coefficients(deg2rad(10.0), 2.0, kNu).cl, cl2d * 1.75 / 3.75, 1e-14);
}

TEST(Foil, Eq23FiniteAspectRatios) {
  const Foil f = keel(false, 6.0);
  const double V = 1.5, re = V * f.geometry().chord() / kNu;
  const double a = deg2rad(8.0);
  EXPECT_NEAR(f.coefficients(a, V, kNu).cl,
              f.table().at(a, re).cl * (1.0 + 2.0 / 6.0) / (1.0 + 2.0 / 1.75), 1e-14);
  // Scaling to the table's own aspect ratio changes nothing.
  const Foil same = keel(false, 1.75);
  EXPECT_NEAR(same.coefficients(a, V, kNu).cl, same.table().at(a, re).cl, 1e-15);
}

TEST(Foil, IdentityWhenBothAspectRatiosInfinite) {
  // The sail: table used as it is. Chord is 0, so Re = 0 (irrelevant for a one-block table).
  FoilGeometry g;
  g.area = 22.8;
  const Foil f(FoilTable::from_embedded("data/foils/sail_xiao_jouffroy.csv"), g);
  for (double a = -kPi; a < kPi; a += 0.0177) {
    const Coefficients tab = f.table().at(a, 0.0);
    const Coefficients got = f.coefficients(a, 5.0, 1.5e-5);
    EXPECT_EQ(got.cl, tab.cl);
    EXPECT_EQ(got.cd, tab.cd);
  }
}

TEST(Foil, Eq24AddsViscousDragExactly) {
  const Foil plain = keel(false), visc = keel(true);
  const double c = std::sqrt(0.93 / 1.75);
  for (double V : {0.01, 0.3, 1.0, 2.0, 3.5, 6.0}) {
    const double re = V * c / kNu;
    const double extra = 2.0 * (1.0 + 2.0 * 0.09) * ittc_friction(re);
    for (double a = -kPi; a < kPi; a += 0.0431) {
      const Coefficients p = plain.coefficients(a, V, kNu), q = visc.coefficients(a, V, kNu);
      EXPECT_NEAR(q.cd - p.cd, extra, 1e-15) << a << " " << V;  // one addition's rounding
      EXPECT_EQ(q.cl, p.cl);                                     // lift untouched
    }
  }
  // Hand value at V = 2 m/s: c = 0.728991 m, Re = 2 c / 1.19e-6 = 1.225196e6,
  // C_F = 0.075 / (6.088205 - 2)^2 = 4.487411e-3, term = 2 * 1.18 * C_F = 1.059029e-2.
  const double a = deg2rad(5.0);
  EXPECT_NEAR(visc.coefficients(a, 2.0, kNu).cd - plain.coefficients(a, 2.0, kNu).cd,
              2.0 * 1.18 * 0.004487410816367344, 1e-12);
}

TEST(Foil, ReynoldsNumberFromSpeedChordAndViscosity) {
  // Changing nu and V together at fixed V / nu leaves Re, hence the coefficients, unchanged;
  // changing V alone moves Re across the table's blocks and changes cd(0) (0.0360 at Re 1e4 vs
  // about 0.0074 at Re 1e6).
  const Foil f = keel(true);
  const Coefficients a = f.coefficients(0.0, 1.0, kNu), b = f.coefficients(0.0, 2.0, 2.0 * kNu);
  EXPECT_NEAR(a.cd, b.cd, 1e-15);
  const double c = f.geometry().chord();
  const Coefficients slow = keel(false).coefficients(0.0, 1e4 * kNu / c, kNu);  // Re = 1e4
  EXPECT_NEAR(slow.cd, 0.0360, 1e-12);
  const Coefficients fast = keel(false).coefficients(0.0, 1e6 * kNu / c, kNu);  // Re = 1e6
  EXPECT_NEAR(fast.cd, 0.0074, 1e-12);
}

TEST(Foil, MirrorSymmetry) {
  // Port/starboard: lift odd, drag (viscous term included) even in alpha.
  const Foil f = keel(true);
  for (double a = 0.01; a < kPi; a += 0.05) {
    const Coefficients p = f.coefficients(a, 2.0, kNu), m = f.coefficients(-a, 2.0, kNu);
    EXPECT_EQ(m.cl, -p.cl);
    EXPECT_EQ(m.cd, p.cd);
  }
}

TEST(LiftDrag, DynamicPressureTimesAreaTimesCoefficient) {
  // Eqs 21-22: F = 0.5 rho A C V^2. Hand values: rho 1025, A 0.93, V 2 -> q A = 1906.5 N.
  const auto f = lift_drag({0.5, 0.1}, 1025.0, 0.93, 2.0);
  EXPECT_NEAR(f.lift, 953.25, 1e-10);
  EXPECT_NEAR(f.drag, 190.65, 1e-10);
  // Quadratic in V, linear in rho, A and C; sign of V irrelevant.
  const auto g = lift_drag({0.5, 0.1}, 1025.0, 0.93, 4.0);
  EXPECT_NEAR(g.lift, 4.0 * f.lift, 1e-9);
  EXPECT_NEAR(lift_drag({0.5, 0.1}, 1.23, 0.93, 2.0).lift, f.lift * 1.23 / 1025.0, 1e-12);
  EXPECT_NEAR(lift_drag({-1.0, 0.2}, 1025.0, 0.93, -2.0).lift, -2.0 * f.lift, 1e-10);
  EXPECT_EQ(lift_drag({1.0, 1.0}, 1025.0, 0.93, 0.0).drag, 0.0);
}

}  // namespace

TEST(Foil, RejectsAGeometryItCannotUse) {
  // A zero aspect ratio would divide eq 23 by zero; the error names the table and the value.
  FoilGeometry g;
  g.area = 0.93;
  g.aspect_ratio = 0.0;
  try {
    const Foil f(FoilTable::from_embedded("data/foils/naca0015_sheldahl_klimas.csv"), g);
    FAIL() << "accepted Asp = 0";
  } catch (const leeway::core::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("naca0015_sheldahl_klimas.csv"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Asp 0"));
  }
}
