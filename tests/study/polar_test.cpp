#include "leeway/study/polar.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"

namespace leeway {
namespace {

constexpr double kKnotsPer_mps = 3600.0 / 1852.0;

study::PolarSettings settings(std::vector<double> tws_kn, std::vector<double> twa_deg, unsigned jobs) {
  study::PolarSettings s;
  s.tws_kn = std::move(tws_kn);
  s.twa_deg = std::move(twa_deg);
  s.jobs = jobs;
  return s;
}

TEST(Polar, TheResultDoesNotDependOnTheNumberOfThreads) {
  const auto sc = io::load_scenario("fresh_breeze_dsyhs");
  const auto one = study::compute_polar(sc, settings({6, 12}, {50, 90, 150}, 1));
  const auto three = study::compute_polar(sc, settings({6, 12}, {50, 90, 150}, 3));
  ASSERT_EQ(one.points.size(), 6u);
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    EXPECT_EQ(one.points[i].speed_mps, three.points[i].speed_mps) << i;
    EXPECT_EQ(one.points[i].boom_deg, three.points[i].boom_deg) << i;
    EXPECT_EQ(one.points[i].heel_deg, three.points[i].heel_deg) << i;
  }
  // The layout: twa-major, tws across.
  EXPECT_EQ(one.at(1, 1).twa_deg, 90);
  EXPECT_EQ(one.at(1, 1).tws_kn, 12);
  // Speed rises with the wind on a beam reach, and the boat heels more.
  EXPECT_GT(one.at(1, 1).speed_mps, one.at(1, 0).speed_mps);
  EXPECT_GT(one.at(1, 1).heel_deg, one.at(1, 0).heel_deg);
}

// The routing table's axes increase and hold each value once, whatever order they were given in.
TEST(Polar, AxesAreSortedAndEachValueOnce) {
  const auto sc = io::load_scenario("fresh_breeze_dsyhs");
  const auto p = study::compute_polar(sc, settings({12, 6, 12}, {90, 90}, 2));
  EXPECT_EQ(p.tws_kn, (std::vector<double>{6, 12}));
  EXPECT_EQ(p.twa_deg, (std::vector<double>{90}));
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.at(0, 0).tws_kn, 6);
  EXPECT_EQ(p.at(0, 1).tws_kn, 12);
}

TEST(Polar, CsvIsTheTabSeparatedRoutingFormatInKnots) {
  study::Polar p;
  p.tws_kn = {6, 12};
  p.twa_deg = {45, 90};
  p.points.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    p.points[i].ok = i != 1;
    p.points[i].speed_mps = (1.0 + i) / kKnotsPer_mps;  // 1, 2, 3, 4 kn
  }
  EXPECT_EQ(study::polar_csv(p), "twa/tws\t6\t12\n45\t1.00\t0.00\n90\t3.00\t4.00\n");
}

TEST(Polar, ResiduaryResistanceHoldsTheBoatNearHullSpeedInStrongWind) {
  // 12 m/s and 5 m/s of true wind, from a close reach to a run, both presets. Measured
  // (docs/model-notes.md): with the residuary resistance the boat stays under Fn 0.64 at
  // 12 m/s where the friction-only hull reaches Fn 0.90.
  const double tws12 = 12.0 * kKnotsPer_mps, tws5 = 5.0 * kKnotsPer_mps;
  const std::vector<double> angles{60, 90, 135, 180};
  const auto real = study::compute_polar(io::load_scenario("fresh_breeze_dsyhs"), settings({tws5, tws12}, angles, 0));
  const auto paper = study::compute_polar(io::load_scenario("fresh_breeze_dsyhs", {"boat.preset=wille2017"}),
                                          settings({tws5, tws12}, angles, 0));
  double paper_max_fn = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const auto &r12 = real.at(i, 1), &p12 = paper.at(i, 1), &r5 = real.at(i, 0), &p5 = paper.at(i, 0);
    ASSERT_TRUE(r12.ok && p12.ok && r5.ok && p5.ok) << angles[i] << ": " << r12.note << p12.note;
    EXPECT_LT(r12.froude, 0.65) << angles[i];
    EXPECT_GT(r12.froude, 0.40) << angles[i];  // still a boat that sails fast in a breeze
    paper_max_fn = std::max(paper_max_fn, p12.froude);
    // The resistance is a wave-making one: it costs more speed at 12 m/s than at 5 m/s.
    EXPECT_LT(r12.speed_mps / p12.speed_mps, r5.speed_mps / p5.speed_mps) << angles[i];
    EXPECT_LT(r12.speed_mps, 0.85 * p12.speed_mps) << angles[i];
  }
  EXPECT_GT(paper_max_fn, 0.8);  // what the issue reported: the friction-only hull sails through hull speed
}

TEST(Polar, ABoatWithoutRollIsRefused) {
  EXPECT_THROW(study::compute_polar(io::load_scenario("position_keeping"), settings({6}, {90}, 1)), core::InputError);
}

// Near the no-go zone the speed rises as the boat bears away (issue 13 item 4). Sheeted in from
// 2 m/s at 16 kn and 40 deg the boat stalls (0.4 m/s) where from 4 m/s it makes 2.9 m/s: the
// search used to keep an eased boom on the slow branch there, 4.3 kn between 4.7 at 35 deg
// and 6.5 at 45. Measured now 5.2, 5.9, 6.5 kn.
TEST(Polar, CloseHauledSpeedRisesAsTheBoatBearsAway) {
  const auto p = study::compute_polar(io::load_scenario("fresh_breeze_dsyhs"), settings({16}, {35, 40, 45}, 0));
  for (std::size_t i = 0; i < 3; ++i) ASSERT_TRUE(p.at(i, 0).ok) << p.at(i, 0).twa_deg << ": " << p.at(i, 0).note;
  EXPECT_GT(p.at(1, 0).speed_mps, p.at(0, 0).speed_mps + 0.1);
  EXPECT_GT(p.at(2, 0).speed_mps, p.at(1, 0).speed_mps + 0.1);
}

}  // namespace
}  // namespace leeway

namespace leeway {
namespace {

// NaN fails every comparison, so a range check written the usual way let --tws nan through and
// wrote "nan" into polar.csv; out-of-range and empty requests are refused before any point.
TEST(PolarRequest, NaNAndOutOfRangeValuesAreRefusedNamingTheOption) {
  const auto sc = io::load_scenario("fresh_breeze_dsyhs");
  const auto message = [&](std::vector<double> tws, std::vector<double> twa) {
    try {
      study::check_polar_request(sc, settings(std::move(tws), std::move(twa), 1));
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({std::nan("")}, {90}), "polar: --tws = nan is outside the allowed range [0.5, 60] kn");
  EXPECT_EQ(message({8}, {std::nan("")}), "polar: --twa = nan is outside the allowed range [0, 180] deg");
  EXPECT_EQ(message({8}, {181}), "polar: --twa = 181 is outside the allowed range [0, 180] deg");
  EXPECT_EQ(message({0.4}, {90}), "polar: --tws = 0.4 is outside the allowed range [0.5, 60] kn");
  EXPECT_NE(message({}, {90}).find("at least one true wind speed"), std::string::npos);
  EXPECT_EQ(message({8}, {90}), "accepted");
  EXPECT_THROW(study::compute_polar(sc, settings({std::nan("")}, {90}, 1)), core::InputError);
}

// A wind speed with no point to draw: gnuplot's `index` skips blocks without data, so the
// figure must not number the curves by wind speed. The curve drawn is 12 kn's, titled so.
TEST(PolarFigure, AWindSpeedWithoutPointsDoesNotShiftTheOtherCurvesLabels) {
  study::Polar p;
  p.scenario = "test";
  p.tws_kn = {1, 12};
  p.twa_deg = {90, 120};
  p.points.resize(4);
  for (std::size_t i = 0; i < 2; ++i) {
    p.points[i * 2 + 1].ok = true;  // 12 kn only
    p.points[i * 2 + 1].speed_mps = 3.0;
  }
  const std::string dir = ::testing::TempDir() + "/leeway_polar_figure";
  study::write_polar(dir, p, settings({1, 12}, {90, 120}, 1));
  std::ifstream in(dir + "/figures/polar.gp");
  const std::string gp((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(gp.find("index 0 using 1:2 with linespoints pt 7 ps 0.5 lw 2 title '12 kn'"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("index 1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("keyentry with lines lc rgb 'gray' title '1 kn: no steady point'"), std::string::npos) << gp;
}

// Past its hull speed in 40 kn the boat leaves the resistance table with the fastest trims; the
// trim held back inside the table is not its speed, and lying across the wind at 80-110 deg
// of leeway is drifting: neither is a point a routing program may plan with.
TEST(Polar, PointsBeyondTheResistanceTableOrDriftingAreNotSailed) {
  const auto p = study::compute_polar(io::load_scenario("fresh_breeze_dsyhs"), settings({40}, {45, 120}, 0));
  EXPECT_FALSE(p.at(0, 0).ok);
  EXPECT_NE(p.at(0, 0).note.find("drifting, not sailing"), std::string::npos) << p.at(0, 0).note;
  EXPECT_FALSE(p.at(1, 0).ok);
  EXPECT_NE(p.at(1, 0).note.find("past the residuary-resistance table"), std::string::npos) << p.at(1, 0).note;
  EXPECT_EQ(study::polar_csv(p), "twa/tws\t40\n45\t0.00\n120\t0.00\n");
}

}  // namespace
}  // namespace leeway
