// Tests for leeway/core/interp.hpp: locate and Table1D.

#include "leeway/core/interp.hpp"

#include <algorithm>
#include <cmath>
#include <ios>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/rng.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::Grid;
using leeway::core::InputError;
using leeway::core::locate;
using leeway::core::Table1D;

const std::vector<double> kGrid{-2.0, -0.5, 0.0, 1.0, 4.0, 10.0};

TEST(Locate, ExactAtNodes) {
  // An interior node is the left end of its interval with weight exactly 0.
  for (std::size_t i = 0; i + 1 < kGrid.size(); ++i) {
    const auto p = locate(kGrid, kGrid[i]);
    EXPECT_EQ(p.index, i);
    EXPECT_EQ(p.weight, 0.0);
  }
  // The last node is the right end of the last interval.
  const auto last = locate(kGrid, kGrid.back());
  EXPECT_EQ(last.index, kGrid.size() - 2);
  EXPECT_EQ(last.weight, 1.0);
}

TEST(Locate, WeightsInsideIntervals) {
  // 2.5 lies halfway between 1 and 4; -1.25 halfway between -2 and -0.5.
  const auto a = locate(kGrid, 2.5);
  EXPECT_EQ(a.index, 3u);
  EXPECT_DOUBLE_EQ(a.weight, 0.5);
  const auto b = locate(kGrid, -1.25);
  EXPECT_EQ(b.index, 0u);
  EXPECT_DOUBLE_EQ(b.weight, 0.5);
  // Every point: the reconstruction x = g[i] + w (g[i+1] - g[i]) holds, w in [0, 1].
  for (double x = -1.99; x < 10.0; x += 0.013) {
    const auto p = locate(kGrid, x);
    ASSERT_LE(p.index, kGrid.size() - 2);
    EXPECT_GE(p.weight, 0.0);
    EXPECT_LT(p.weight, 1.0);
    EXPECT_LE(kGrid[p.index], x);
    EXPECT_GT(kGrid[p.index + 1], x);
    EXPECT_NEAR(kGrid[p.index] + p.weight * (kGrid[p.index + 1] - kGrid[p.index]), x, 1e-13);
  }
}

TEST(Locate, ClampedBeyondEnds) {
  const auto lo = locate(kGrid, -100.0);
  EXPECT_EQ(lo.index, 0u);
  EXPECT_EQ(lo.weight, 0.0);
  const auto hi = locate(kGrid, 1e9);
  EXPECT_EQ(hi.index, kGrid.size() - 2);
  EXPECT_EQ(hi.weight, 1.0);
}

TEST(Locate, TwoPointGrid) {
  const std::vector<double> g{1.0, 3.0};
  EXPECT_EQ(locate(g, 2.0).index, 0u);
  EXPECT_DOUBLE_EQ(locate(g, 2.0).weight, 0.5);
  EXPECT_EQ(locate(g, 5.0).weight, 1.0);
  EXPECT_EQ(locate(g, 0.0).weight, 0.0);
}

TEST(Table1D, ExactAtNodes) {
  const std::vector<double> y{3.0, -1.0, 0.25, 7.5, 2.0, -4.0};
  const Table1D t(kGrid, y);
  for (std::size_t i = 0; i < kGrid.size(); ++i) {
    // Interior nodes have weight 0 and return y[i] bit for bit; the last node is
    // y[n-2] + 1 * (y[n-1] - y[n-2]), exact up to one rounding (1e-15 here).
    EXPECT_NEAR(t(kGrid[i]), y[i], 1e-15) << i;
  }
}

TEST(Table1D, LinearBetweenNodes) {
  const std::vector<double> y{3.0, -1.0, 0.25, 7.5, 2.0, -4.0};
  const Table1D t(kGrid, y);
  EXPECT_DOUBLE_EQ(t(2.5), 0.5 * (7.5 + 2.0));
  EXPECT_DOUBLE_EQ(t(-1.25), 0.5 * (3.0 - 1.0));
  // A linear function is reproduced everywhere inside the grid.
  std::vector<double> lin;
  for (double x : kGrid) lin.push_back(2.0 * x - 3.0);
  const Table1D tl(kGrid, lin);
  for (double x = -2.0; x <= 10.0; x += 0.0731) EXPECT_NEAR(tl(x), 2.0 * x - 3.0, 1e-13) << x;
}

TEST(Table1D, HeldConstantBeyondEnds) {
  const Table1D t({0.0, 1.0, 2.0}, {5.0, 6.0, -1.0});
  EXPECT_EQ(t(-1e6), 5.0);
  EXPECT_EQ(t(-0.1), 5.0);
  EXPECT_EQ(t(2.1), -1.0);
  EXPECT_EQ(t(1e300), -1.0);
  EXPECT_EQ(t.x().size(), 3u);
  EXPECT_EQ(t.y()[2], -1.0);
}

TEST(Table1D, RejectsNonIncreasingX) {
  EXPECT_THROW(Table1D({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), InputError);  // repeated
  EXPECT_THROW(Table1D({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), InputError);  // decreasing
  EXPECT_THROW(Table1D({0.0, std::nan(""), 1.0}, {1.0, 2.0, 3.0}), InputError);
  EXPECT_THROW(Table1D({0.0}, {1.0}), InputError);                       // one point
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0, 2.0, 3.0}), InputError);       // sizes differ
  EXPECT_NO_THROW(Table1D({0.0, 1.0}, {1.0, 2.0}));
}

TEST(Table1D, ErrorNamesTheTable) {
  try {
    Table1D({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}, "hull drag table");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("hull drag table"), std::string::npos) << msg;
    EXPECT_NE(msg.find("x[2]"), std::string::npos) << msg;
  }
}

// Grids of the kinds Leeway uses: foil angles (1 deg then 5 deg steps), log10 Reynolds numbers,
// geometric heights, and an uneven one with tiny and large gaps.
std::vector<std::vector<double>> test_grids() {
  std::vector<double> naca, re, heights;
  for (int a = 0; a <= 27; ++a) naca.push_back(deg2rad(a));
  for (int a = 30; a <= 180; a += 5) naca.push_back(deg2rad(a));
  for (double r : {1e4, 2e4, 4e4, 8e4, 1.6e5, 3.6e5, 7e5, 1e6, 2e6, 5e6, 1e7})
    re.push_back(std::log10(r));
  for (double z = 0.1; z < 100.0; z *= 1.37) heights.push_back(z);
  return {kGrid, naca, re, heights, {0.0, 1e-9, 1e-8, 1.0, 1.0000001, 2.0, 1000.0}, {1.0, 3.0}};
}

TEST(Grid, AgreesWithBinarySearchLocate) {
  // The bucketed lookup must give the same segment as the binary search, at random points,
  // beyond the ends, and at every node; the weight too, up to the rounding of multiplying by the
  // segment's stored reciprocal width instead of dividing by it (a few ulps of a number in
  // [0, 1]), and exactly at the nodes.
  auto rng = leeway::core::make_rng(3, 0);
  for (const auto& nodes : test_grids()) {
    const Grid g(nodes);
    EXPECT_EQ(g.nodes(), nodes);
    const double lo = nodes.front() - 1.0, span = nodes.back() - nodes.front() + 2.0;
    for (int i = 0; i < 20000; ++i) {
      const double x = lo + span * leeway::core::uniform01(rng);
      const auto p = g.locate(x), q = locate(nodes, x);
      ASSERT_EQ(p.index, q.index) << x;
      ASSERT_NEAR(p.weight, q.weight, 1e-15) << x;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto p = g.locate(nodes[i]), q = locate(nodes, nodes[i]);
      EXPECT_EQ(p.index, q.index) << i;
      EXPECT_EQ(p.weight, q.weight) << i;
    }
  }
}

TEST(Grid, InterpolantMatchesNearNodesAndBucketEdges) {
  // A few ulps around every node and every bucket edge (4 buckets per segment): whatever
  // segment is picked, the interpolated x = g[i] + w (g[i+1] - g[i]) must reproduce x, i.e. the
  // interpolant of any table on the grid is continuous there (1e-15 relative).
  for (const auto& nodes : test_grids()) {
    const Grid g(nodes);
    std::vector<double> probes = nodes;
    const double width = (nodes.back() - nodes.front()) / (4.0 * (nodes.size() - 1));
    for (std::size_t k = 0; k <= 4 * (nodes.size() - 1); ++k)
      probes.push_back(nodes.front() + k * width);
    for (double c : probes) {
      double x = c;
      for (int i = 0; i < 8; ++i) x = std::nextafter(x, -1e300);
      for (int i = 0; i < 16; ++i, x = std::nextafter(x, 1e300)) {
        const auto p = g.locate(x);
        ASSERT_LE(p.index, nodes.size() - 2);
        const double back = nodes[p.index] + p.weight * (nodes[p.index + 1] - nodes[p.index]);
        const double xc = std::clamp(x, nodes.front(), nodes.back());
        EXPECT_NEAR(back, xc, 1e-15 * (1.0 + std::abs(xc))) << std::hexfloat << x;
      }
    }
  }
}

TEST(Grid, ClampedAndNaNSafe) {
  const Grid g(kGrid);
  EXPECT_EQ(g.locate(-1e9).index, 0u);
  EXPECT_EQ(g.locate(-1e9).weight, 0.0);
  EXPECT_EQ(g.locate(1e9).index, kGrid.size() - 2);
  EXPECT_EQ(g.locate(1e9).weight, 1.0);
  // NaN must not index out of range: it lands on the first node.
  const auto p = g.locate(std::nan(""));
  EXPECT_EQ(p.index, 0u);
  EXPECT_EQ(p.weight, 0.0);
}

TEST(Grid, RejectsBadNodesAndNamesTheGrid) {
  EXPECT_THROW(Grid({1.0}), InputError);
  EXPECT_THROW(Grid({0.0, 1.0, 1.0}), InputError);
  EXPECT_THROW(Grid({0.0, 2.0, 1.0}), InputError);
  try {
    Grid({0.0, 2.0, 1.0}, "alpha grid");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha grid"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(Grid({0.0, 1.0}) == Grid({0.0, 1.0}));
  EXPECT_FALSE(Grid({0.0, 1.0}) == Grid({0.0, 2.0}));
}

TEST(Grid, WeightStaysInUnitIntervalJustBelowABucketEdgeNode) {
  std::vector<double> sail;
  for (int a = 0; a <= 180; a += 5) sail.push_back(deg2rad(a));
  const Grid g(sail);
  const double x = std::nextafter(deg2rad(105.0), 0.0);
  const auto p = g.locate(x), q = locate(sail, x);
  EXPECT_GE(p.weight, 0.0);
  EXPECT_LE(p.weight, 1.0);
  EXPECT_EQ(p.index, q.index);
}

}  // namespace

namespace {
// A NaN (a diverging step's height, say) must not read past the grid.
TEST(InterpNaN, LocateOfNaNStaysInsideTheGrid) {
  const std::vector<double> g = {0.0, 1.0, 2.0, 3.0};
  const auto p = leeway::core::locate(g, std::nan(""));
  EXPECT_LE(p.index, g.size() - 2);
  const leeway::core::Grid grid({0.0, 1.0, 2.0, 3.0});
  EXPECT_LE(grid.locate(std::nan("")).index, 2u);
}
}  // namespace
