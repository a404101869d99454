// Tests for leeway/foil/foil_table.hpp: lookup over the full circle and across Reynolds numbers.

#include "leeway/foil/foil_table.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/csv_table.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::InputError;
using leeway::core::kPi;
using leeway::foil::Coefficients;
using leeway::foil::FoilTable;

const std::string kNaca = "data/foils/naca0015_sheldahl_klimas.csv";
const std::string kSail = "data/foils/sail_xiao_jouffroy.csv";
const std::vector<std::string> kTables{kNaca, kSail};

// One row of a foil CSV, read independently of FoilTable.
struct Row {
  double re, alpha_deg, cl, cd;
};
std::vector<Row> read_rows(const std::string& path) {
  const auto csv = leeway::core::parse_csv(leeway::core::embedded_file(path), path);
  const bool has_re = std::find(csv.names.begin(), csv.names.end(), "Re") != csv.names.end();
  std::vector<Row> rows;
  for (std::size_t i = 0; i < csv.rows(); ++i)
    rows.push_back({has_re ? csv.column("Re")[i] : 0.0, csv.column("alpha_deg")[i],
                    csv.column("cl")[i], csv.column("cd")[i]});
  return rows;
}

// Largest |d cl/d alpha| and |d cd/d alpha| of the table's segments (per rad): bounds how far
// the interpolant can move over a small angle.
double max_slope(const std::vector<Row>& rows) {
  double m = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].re != rows[i - 1].re) continue;
    const double da = deg2rad(rows[i].alpha_deg - rows[i - 1].alpha_deg);
    m = std::max({m, std::abs(rows[i].cl - rows[i - 1].cl) / da,
                  std::abs(rows[i].cd - rows[i - 1].cd) / da});
  }
  return m;
}

// An InputError's message, or empty (with a failure) when none is thrown.
std::string error_of(const std::string& text, const std::string& source) {
  try {
    (void)FoilTable::from_csv(leeway::core::parse_csv(text, source));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << source;
  return {};
}

TEST(FoilTable, LoadsEmbeddedTables) {
  const FoilTable naca = FoilTable::from_embedded(kNaca);
  EXPECT_TRUE(naca.symmetric());
  EXPECT_EQ(naca.source(), kNaca);
  EXPECT_EQ(naca.reynolds_numbers(),
            (std::vector<double>{1e4, 2e4, 4e4, 8e4, 1.6e5, 3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7}));
  const FoilTable sail = FoilTable::from_embedded(kSail);
  EXPECT_TRUE(sail.symmetric());
  EXPECT_EQ(sail.reynolds_numbers().size(), 1u);  // Reynolds-independent
}

TEST(FoilTable, ExactAtEveryNodeOfEveryBlock) {
  // Interior nodes return the CSV value bit for bit (interpolation weight 0); the 180 deg node
  // and the top Reynolds block go through y0 + 1 * (y1 - y0), exact up to one rounding: 1e-12
  // absolute on O(1) coefficients.
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    const auto rows = read_rows(path);
    ASSERT_FALSE(rows.empty());
    for (const Row& r : rows) {
      const Coefficients c = t.at(deg2rad(r.alpha_deg), r.re);
      EXPECT_NEAR(c.cl, r.cl, 1e-12) << path << " Re " << r.re << " alpha " << r.alpha_deg;
      EXPECT_NEAR(c.cd, r.cd, 1e-12) << path << " Re " << r.re << " alpha " << r.alpha_deg;
      // The mirrored node: cl odd, cd even.
      const Coefficients m = t.at(-deg2rad(r.alpha_deg), r.re);
      EXPECT_NEAR(m.cl, -r.cl, 1e-12) << path << " Re " << r.re << " alpha -" << r.alpha_deg;
      EXPECT_NEAR(m.cd, r.cd, 1e-12) << path << " Re " << r.re << " alpha -" << r.alpha_deg;
    }
    if (path == kNaca) {
      EXPECT_EQ(rows.size(), 11u * 59u);
    }
  }
}

TEST(FoilTable, LiftOddDragEven) {
  // Off the nodes too, and between Reynolds blocks: a -> -a is exact in floating point, so the
  // symmetry must hold exactly.
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    for (double re : {0.0, 1e4, 3e4, 5e5, 1.5e6, 1e7, 1e9}) {
      for (double a = 0.0013; a < kPi; a += 0.0101) {
        const Coefficients p = t.at(a, re), m = t.at(-a, re);
        EXPECT_EQ(m.cl, -p.cl) << path << " " << a << " " << re;
        EXPECT_EQ(m.cd, p.cd) << path << " " << a << " " << re;
      }
      EXPECT_EQ(t.at(0.0, re).cl, 0.0);
    }
  }
  // And lift is not trivially zero: the sail at 30 deg gives 1.15 (table node).
  EXPECT_NEAR(FoilTable::from_embedded(kSail).at(deg2rad(30.0), 0.0).cl, 1.15, 1e-12);
}

TEST(FoilTable, ContinuousAcross180) {
  // Values just either side of +-180 deg must agree to O(eps): the interpolant moves at most
  // max_slope * eps on each side, so |difference| <= 2 max_slope eps (plus rounding).
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    const double slope = max_slope(read_rows(path));
    for (double re : {1e4, 4.2e5, 1e7}) {
      for (double eps : {1e-3, 1e-6, 1e-9}) {
        const Coefficients a = t.at(kPi - eps, re), b = t.at(-kPi + eps, re);
        EXPECT_NEAR(a.cl, b.cl, 2.0 * slope * eps + 1e-14) << path << " eps " << eps;
        EXPECT_NEAR(a.cd, b.cd, 2.0 * slope * eps + 1e-14) << path << " eps " << eps;
        const Coefficients at_pi = t.at(kPi, re);
        EXPECT_NEAR(a.cl, at_pi.cl, slope * eps + 1e-14);
        EXPECT_NEAR(b.cd, at_pi.cd, slope * eps + 1e-14);
      }
      // +180 and -180 deg are the same angle.
      EXPECT_EQ(t.at(kPi, re).cl, t.at(-kPi, re).cl);
      EXPECT_EQ(t.at(kPi, re).cd, t.at(-kPi, re).cd);
    }
  }
}

TEST(FoilTable, WrapsFullTurns) {
  // alpha + 2 pi k differs from alpha by the rounding of the sum (k * 1e-15 rad), which moves
  // the coefficient by at most max_slope times that: 1e-12 is ample.
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    for (double a = -kPi + 0.01; a < kPi; a += 0.0377) {
      const Coefficients c = t.at(a, 6e5);
      for (int k : {-3, -1, 1, 2, 5}) {
        const Coefficients w = t.at(a + 2.0 * kPi * k, 6e5);
        EXPECT_NEAR(w.cl, c.cl, 1e-12) << path << " " << a << " k " << k;
        EXPECT_NEAR(w.cd, c.cd, 1e-12) << path << " " << a << " k " << k;
      }
    }
  }
}

TEST(FoilTable, ReynoldsInterpolationLiesBetweenNeighbouringBlocks) {
  const FoilTable t = FoilTable::from_embedded(kNaca);
  const auto& re = t.reynolds_numbers();
  for (std::size_t b = 0; b + 1 < re.size(); ++b) {
    for (double frac : {0.1, 0.5, 0.77}) {
      // Re at fraction frac of the way in log10 Re.
      const double r = std::pow(10.0, std::log10(re[b]) + frac * std::log10(re[b + 1] / re[b]));
      for (double a = 0.0; a <= kPi; a += 0.0213) {
        const Coefficients lo = t.at(a, re[b]), hi = t.at(a, re[b + 1]), mid = t.at(a, r);
        // Bounds up to rounding (1e-12).
        EXPECT_GE(mid.cl, std::min(lo.cl, hi.cl) - 1e-12) << b << " " << a;
        EXPECT_LE(mid.cl, std::max(lo.cl, hi.cl) + 1e-12) << b << " " << a;
        EXPECT_GE(mid.cd, std::min(lo.cd, hi.cd) - 1e-12) << b << " " << a;
        EXPECT_LE(mid.cd, std::max(lo.cd, hi.cd) + 1e-12) << b << " " << a;
        // Linear in log10 Re, as documented.
        EXPECT_NEAR(mid.cl, lo.cl + frac * (hi.cl - lo.cl), 1e-9) << b << " " << a;
        EXPECT_NEAR(mid.cd, lo.cd + frac * (hi.cd - lo.cd), 1e-9) << b << " " << a;
      }
    }
  }
  // A point where neighbouring blocks really differ: cd(0) is 0.0360 at Re 1e4, 0.0265 at 2e4;
  // the geometric mean sqrt(2) 1e4 is halfway in log10 Re.
  EXPECT_NEAR(t.at(0.0, std::sqrt(2.0) * 1e4).cd, 0.5 * (0.0360 + 0.0265), 1e-12);
}

TEST(FoilTable, ReynoldsClampedOutsideTabulatedRange) {
  const FoilTable t = FoilTable::from_embedded(kNaca);
  for (double a = -kPi; a < kPi; a += 0.05) {
    const Coefficients lo = t.at(a, 1e4), hi = t.at(a, 1e7);
    for (double r : {-5.0, 0.0, 1.0, 5e3, 9999.0}) {
      EXPECT_EQ(t.at(a, r).cl, lo.cl) << r;
      EXPECT_EQ(t.at(a, r).cd, lo.cd) << r;
    }
    for (double r : {1.0000001e7, 5e7, 1e12}) {
      EXPECT_EQ(t.at(a, r).cl, hi.cl) << r;
      EXPECT_EQ(t.at(a, r).cd, hi.cd) << r;
    }
  }
  // The sail table has one block: Reynolds number plays no part.
  const FoilTable s = FoilTable::from_embedded(kSail);
  EXPECT_EQ(s.at(0.7, 0.0).cl, s.at(0.7, 1e8).cl);
}

TEST(FoilTable, LinearInAngleBetweenNodes) {
  // Sail table: cl 1.15 at 30 deg, 1.3 at 35 deg; at 32.5 deg the average.
  const FoilTable s = FoilTable::from_embedded(kSail);
  EXPECT_NEAR(s.at(deg2rad(32.5), 0.0).cl, 0.5 * (1.15 + 1.3), 1e-12);
  EXPECT_NEAR(s.at(deg2rad(-32.5), 0.0).cl, -0.5 * (1.15 + 1.3), 1e-12);
  EXPECT_NEAR(s.at(deg2rad(31.0), 0.0).cd, 0.35 + 0.2 * (0.46 - 0.35), 1e-12);
}

// Small inline tables for validation.
const std::string kGoodSym = "alpha_deg,cl,cd\n0,0,0.1\n90,1,1.2\n180,0,0.1\n";

TEST(FoilTable, AcceptsMinimalSymmetricTable) {
  const FoilTable t = FoilTable::from_csv(leeway::core::parse_csv(kGoodSym, "min.csv"));
  EXPECT_TRUE(t.symmetric());
  EXPECT_NEAR(t.at(deg2rad(45.0), 0.0).cl, 0.5, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-135.0), 0.0).cl, -0.5, 1e-12);
}

TEST(FoilTable, AcceptsAsymmetricFullCircleTable) {
  // A cambered section: cl(0) != 0, covers -180..180, no mirroring.
  const FoilTable t = FoilTable::from_csv(leeway::core::parse_csv(
      "alpha_deg,cl,cd\n-180,0,0.1\n-90,-0.8,1.2\n0,0.3,0.02\n90,1.0,1.2\n180,0,0.1\n",
      "camber.csv"));
  EXPECT_FALSE(t.symmetric());
  EXPECT_NEAR(t.at(0.0, 0.0).cl, 0.3, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-90.0), 0.0).cl, -0.8, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(45.0), 0.0).cl, 0.65, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-45.0), 0.0).cl, -0.25, 1e-12);
}

TEST(FoilTable, RejectsNonIncreasingAlpha) {
  std::string msg = error_of("alpha_deg,cl,cd\n0,0,0.1\n10,0.5,0.2\n10,0.6,0.3\n180,0,0.1\n",
                             "repeat.csv");
  EXPECT_NE(msg.find("repeat.csv"), std::string::npos) << msg;
  msg = error_of("alpha_deg,cl,cd\n0,0,0.1\n20,0.5,0.2\n10,0.6,0.3\n180,0,0.1\n", "down.csv");
  EXPECT_NE(msg.find("down.csv"), std::string::npos) << msg;
  // In the second Reynolds block of a long-format table.
  msg = error_of("Re,alpha_deg,cl,cd\n1e5,0,0,0.1\n1e5,180,0,0.1\n"
                 "2e5,0,0,0.1\n2e5,90,1,1\n2e5,80,1,1\n2e5,180,0,0.1\n",
                 "block2.csv");
  EXPECT_NE(msg.find("block2.csv"), std::string::npos) << msg;
}

TEST(FoilTable, RejectsBlockNotReaching180) {
  std::string msg = error_of("alpha_deg,cl,cd\n0,0,0.1\n90,1,1.2\n170,0,0.1\n", "short.csv");
  EXPECT_NE(msg.find("short.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("180"), std::string::npos) << msg;
  // Only the second block is short.
  msg = error_of("Re,alpha_deg,cl,cd\n1e5,0,0,0.1\n1e5,180,0,0.1\n2e5,0,0,0.1\n2e5,90,1,1\n",
                 "short2.csv");
  EXPECT_NE(msg.find("short2.csv"), std::string::npos) << msg;
  // An asymmetric table not starting at -180.
  msg = error_of("alpha_deg,cl,cd\n-170,0,0.1\n0,0.3,0.02\n180,0,0.1\n", "start.csv");
  EXPECT_NE(msg.find("start.csv"), std::string::npos) << msg;
  // A symmetric first block with a second block starting elsewhere.
  msg = error_of("Re,alpha_deg,cl,cd\n1e5,0,0,0.1\n1e5,180,0,0.1\n2e5,10,0,0.1\n2e5,180,0,0.1\n",
                 "start2.csv");
  EXPECT_NE(msg.find("start2.csv"), std::string::npos) << msg;
}

TEST(FoilTable, RejectsNonZeroLiftAtZeroForSymmetricTable) {
  std::string msg = error_of("alpha_deg,cl,cd\n0,0.1,0.1\n90,1,1.2\n180,0,0.1\n", "cl0.csv");
  EXPECT_NE(msg.find("cl0.csv"), std::string::npos) << msg;
  msg = error_of("alpha_deg,cl,cd\n0,0,0.1\n90,1,1.2\n180,-0.2,0.1\n", "cl180.csv");
  EXPECT_NE(msg.find("cl180.csv"), std::string::npos) << msg;
}

TEST(FoilTable, RejectsDecreasingReynoldsAndMissingColumns) {
  std::string msg = error_of("Re,alpha_deg,cl,cd\n2e5,0,0,0.1\n2e5,180,0,0.1\n"
                             "1e5,0,0,0.1\n1e5,180,0,0.1\n",
                             "re.csv");
  EXPECT_NE(msg.find("re.csv"), std::string::npos) << msg;
  msg = error_of("alpha_deg,cl\n0,0\n180,0\n", "nocd.csv");
  EXPECT_NE(msg.find("nocd.csv"), std::string::npos) << msg;
  msg = error_of("alpha_deg,cl,cd\n", "empty.csv");
  EXPECT_NE(msg.find("empty.csv"), std::string::npos) << msg;
}

TEST(FoilTable, RejectsAsymmetricTableWhoseEndsDisagree) {
  error_of("alpha_deg,cl,cd\n-180,0.3,0.1\n0,0.3,0.02\n180,-0.3,0.1\n", "ends.csv");
}

TEST(FoilTable, LnEntryPointAgrees) {
  // at_ln(a, ln Re) is at(a, Re) without the logarithm: identical up to the rounding of ln
  // (1e-15 relative in the weight, times O(1) coefficient steps).
  const FoilTable t = FoilTable::from_embedded(kNaca);
  for (double re : {1e3, 1e4, 3.3e4, 2.5e5, 8e5, 3e6, 1e7, 4e7}) {
    for (double a = -kPi; a < kPi; a += 0.0511) {
      const Coefficients x = t.at(a, re), y = t.at_ln(a, std::log(re));
      EXPECT_NEAR(x.cl, y.cl, 1e-13);
      EXPECT_NEAR(x.cd, y.cd, 1e-13);
    }
  }
}

TEST(FoilTable, BlocksWithDifferentAngleGrids) {
  // Reynolds blocks need not share their angles: each block is located on its own grid, then
  // blended in log10 Re. Block 1 (Re 1e5): cl 0, 1, 0 at 0, 90, 180 deg. Block 2 (Re 1e6): cl 0,
  // 0.6, 0.8, 0 at 0, 30, 60, 180 deg.
  const FoilTable t = FoilTable::from_csv(leeway::core::parse_csv(
      "Re,alpha_deg,cl,cd\n"
      "1e5,0,0,0.1\n1e5,90,1,1.0\n1e5,180,0,0.1\n"
      "1e6,0,0,0.02\n1e6,30,0.6,0.3\n1e6,60,0.8,0.6\n1e6,180,0,0.04\n",
      "two_grids.csv"));
  // Exact at each block's own nodes.
  EXPECT_NEAR(t.at(deg2rad(90.0), 1e5).cl, 1.0, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(30.0), 1e6).cl, 0.6, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(60.0), 1e6).cd, 0.6, 1e-12);
  // At 30 deg: block 1 gives 1/3 (linear 0..90), block 2 gives 0.6; sqrt(10) 1e5 is halfway.
  EXPECT_NEAR(t.at(deg2rad(30.0), std::sqrt(10.0) * 1e5).cl, 0.5 * (1.0 / 3.0 + 0.6), 1e-12);
  // At 120 deg: block 1 gives 2/3, block 2 gives 0.8 * 60 / 120 = 0.4; mirrored at -120 deg.
  EXPECT_NEAR(t.at(deg2rad(120.0), 1e6).cl, 0.4, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-120.0), std::sqrt(10.0) * 1e5).cl, -0.5 * (2.0 / 3.0 + 0.4), 1e-12);
}

// The embedded tables sit on lattices (whole degrees, 5 deg); a lookup there must give the
// piecewise-linear function of the rows themselves, here interpolated independently: the
// segment in degrees, then log10 Re.
TEST(FoilTable, LatticeLookupIsTheTabulatedPiecewiseLinearFunction) {
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    EXPECT_TRUE(t.on_lattice()) << path;
    const auto rows = read_rows(path);
    const auto block = [&](double re) {
      std::vector<Row> b;
      for (const Row& r : rows)
        if (r.re == re) b.push_back(r);
      return b;
    };
    const auto in_block = [](const std::vector<Row>& b, double deg) {
      std::size_t i = 0;
      while (i + 2 < b.size() && deg >= b[i + 1].alpha_deg) ++i;
      const double w = (deg - b[i].alpha_deg) / (b[i + 1].alpha_deg - b[i].alpha_deg);
      return Coefficients{b[i].cl + w * (b[i + 1].cl - b[i].cl), b[i].cd + w * (b[i + 1].cd - b[i].cd)};
    };
    const auto& re = t.reynolds_numbers();
    for (std::size_t k = 0; k < re.size(); ++k) {
      const auto lo = block(re[k]), hi = block(re[std::min(k + 1, re.size() - 1)]);
      for (double deg = 0.0; deg <= 180.0; deg += 0.37) {
        for (double frac : {0.0, 0.3}) {
          const double r = k + 1 < re.size() ? re[k] * std::pow(re[k + 1] / re[k], frac) : re[k];
          const Coefficients a = in_block(lo, deg), b = in_block(hi, deg);
          const double f = k + 1 < re.size() ? frac : 0.0;
          const Coefficients got = t.at(deg2rad(deg), r);
          EXPECT_NEAR(got.cl, a.cl + f * (b.cl - a.cl), 1e-12) << path << " " << deg << " " << r;
          EXPECT_NEAR(got.cd, a.cd + f * (b.cd - a.cd), 1e-12) << path << " " << deg << " " << r;
        }
      }
    }
  }
}

// Angles on no lattice (here 7.3 deg among whole tens) are searched for instead, with the same
// result: the line through the neighbouring rows.
TEST(FoilTable, AnglesOffAnyLatticeAreSearched) {
  const FoilTable t = FoilTable::from_csv(leeway::core::parse_csv(
      "alpha_deg,cl,cd\n0,0,0.1\n7.3,0.73,0.2\n90,1,1.2\n180,0,0.1\n", "irregular.csv"));
  EXPECT_FALSE(t.on_lattice());
  EXPECT_NEAR(t.at(deg2rad(3.65), 0.0).cl, 0.365, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-7.3), 0.0).cl, -0.73, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(48.65), 0.0).cd, 0.7, 1e-12);
  EXPECT_NEAR(t.at(deg2rad(135.0), 0.0).cl, 0.5, 1e-12);
  // Blocks on different angles are never on one lattice.
  EXPECT_FALSE(FoilTable::from_csv(leeway::core::parse_csv(
                   "Re,alpha_deg,cl,cd\n1e5,0,0,0.1\n1e5,90,1,1.0\n1e5,180,0,0.1\n"
                   "1e6,0,0,0.02\n1e6,30,0.6,0.3\n1e6,180,0,0.04\n",
                   "two_grids.csv"))
                   .on_lattice());
}

// Angles shared by several Reynolds blocks but on no lattice: searched once, then blended in
// log10 Re.
TEST(FoilTable, SharedAnglesOffAnyLatticeAreSearchedAcrossBlocks) {
  const FoilTable t = FoilTable::from_csv(leeway::core::parse_csv(
      "Re,alpha_deg,cl,cd\n"
      "1e5,0,0,0.1\n1e5,7.3,0.73,0.2\n1e5,90,1,1.2\n1e5,180,0,0.1\n"
      "1e6,0,0,0.02\n1e6,7.3,0.93,0.04\n1e6,90,1.2,1.0\n1e6,180,0,0.06\n",
      "shared_irregular.csv"));
  EXPECT_FALSE(t.on_lattice());
  const double mid = std::sqrt(10.0) * 1e5;  // halfway in log10 Re
  EXPECT_NEAR(t.at(deg2rad(3.65), mid).cl, 0.5 * (0.365 + 0.465), 1e-12);
  EXPECT_NEAR(t.at(deg2rad(48.65), mid).cd, 0.5 * (0.7 + 0.52), 1e-12);
  EXPECT_NEAR(t.at(deg2rad(-135.0), 1e6).cl, -0.6, 1e-12);
}

// Lattices whose step is not a whole degree (2.5 deg) or that cover the full circle (an
// asymmetric table, -180..180 deg every degree): the same lines through the rows.
TEST(FoilTable, LatticeOfNonIntegerStepAndFullCircle) {
  std::string sym = "alpha_deg,cl,cd\n", asym = "alpha_deg,cl,cd\n";
  const auto cl = [](double d) { return std::sin(deg2rad(2.0 * d)); };
  const auto cd = [](double d) { return 1.05 - std::cos(deg2rad(2.0 * d)); };
  for (int i = 0; i <= 72; ++i) sym += fmt::format("{},{},{}\n", 2.5 * i, i == 72 ? 0.0 : cl(2.5 * i), cd(2.5 * i));
  for (int i = -180; i <= 180; ++i) asym += fmt::format("{},{},{}\n", i, cl(i) + 0.1, cd(i));
  const FoilTable s = FoilTable::from_csv(leeway::core::parse_csv(sym, "2.5deg.csv"));
  const FoilTable a = FoilTable::from_csv(leeway::core::parse_csv(asym, "full.csv"));
  ASSERT_TRUE(s.on_lattice());
  ASSERT_TRUE(a.on_lattice());
  for (double d = -180.0; d < 180.0; d += 0.37) {
    const double fs = std::abs(d) / 2.5, ws = fs - std::floor(fs);
    const double lo = 2.5 * std::floor(fs), hi = lo + 2.5;
    const double want = (1 - ws) * cl(lo) + ws * (hi >= 180.0 ? 0.0 : cl(hi));
    EXPECT_NEAR(s.at(deg2rad(d), 0.0).cl, d < 0 ? -want : want, 1e-12) << d;
    const double fa = d - std::floor(d);
    EXPECT_NEAR(a.at(deg2rad(d), 0.0).cl, (1 - fa) * cl(std::floor(d)) + fa * cl(std::floor(d) + 1) + 0.1, 1e-12) << d;
  }
}

// A NaN angle gives the first node's values (as the search always did), without converting NaN
// to an integer.
TEST(FoilTable, NanAngleGivesTheFirstNode) {
  for (const auto& path : kTables) {
    const FoilTable t = FoilTable::from_embedded(path);
    for (double re : {1e4, 4.2e5, 1e7}) {
      EXPECT_EQ(t.at(std::nan(""), re).cl, t.at(0.0, re).cl) << path;
      EXPECT_EQ(t.at(std::nan(""), re).cd, t.at(0.0, re).cd) << path;
    }
  }
}

}  // namespace
