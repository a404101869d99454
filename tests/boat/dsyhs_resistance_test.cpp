#include "leeway/boat/dsyhs_resistance.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "test_boat.hpp"

namespace leeway {
namespace {

using boat::dsyhs::Hull;

// The realistic preset's canoe body (data/boats/wille2017_dsyhs.toml).
const Hull kHull{8.8, 2.0, 0.25, 1.51, 0.535, 0.56, 0.524, 0.655, 12.3};
constexpr double kRho = 1025.0, kG = 9.81;
const char* kUpright = "data/dsyhs/keuning_katgert_2008_upright.csv";
const char* kHeel = "data/dsyhs/keuning_sonnenberg_1998_heel.csv";

// Keuning and Katgert's formula worked by hand with one row of their table written out here,
// independent of the file and of the code's loops.
double by_hand_upright(const std::array<double, 8>& a) {
  const Hull& h = kHull;
  const double c = std::cbrt(h.V_c);
  const double ratio = a[0] + (a[1] * 0.535 + a[2] * 0.524 + a[3] * c * c / 12.3 + a[4] * 2.0 / 8.8 +
                               a[5] * 0.535 / 0.56 + a[6] * 2.0 / 0.25 + a[7] * 0.655) * c / 8.8;
  return ratio * h.V_c * kRho * kG;  // N
}

double speed_at(double fn) { return fn * std::sqrt(kG * kHull.L_WL); }

TEST(DsyhsResistance, UprightMatchesTheTableWorkedByHandAtThreeFroudeNumbers) {
  const boat::dsyhs::Resistance r(kHull, boat::dsyhs::read_upright_table(kUpright),
                                  boat::dsyhs::read_heel_table(kHeel), kRho, kG);
  // Rows Fn = 0.30, 0.45 and 0.60 of Keuning and Katgert (2008).
  const double at030 = by_hand_upright({-0.0009, 0.0016, 0.0337, -0.0285, -0.0367, 0.0218, 0.0015, -0.0172});
  const double at045 = by_hand_upright({-0.0218, -0.5261, -0.2945, 0.2485, -0.2428, 0.6293, 0.0081, 0.2086});
  const double at060 = by_hand_upright({-0.0361, 0.0037, -0.2960, 0.9661, 0.6123, 0.7534, 0.0100, -0.3352});
  // The same figures from a calculator: 43.1 N, 338.6 N, 777.4 N.
  EXPECT_NEAR(at030, 43.12, 0.05);
  EXPECT_NEAR(at045, 338.59, 0.05);
  EXPECT_NEAR(at060, 777.37, 0.05);
  EXPECT_NEAR(r.upright(speed_at(0.30)), at030, 1e-6 * at030);
  EXPECT_NEAR(r.upright(speed_at(0.45)), at045, 1e-6 * at045);
  EXPECT_NEAR(r.upright(speed_at(0.60)), at060, 1e-6 * at060);
  // Linear between nodes; astern the same resistance, against the motion.
  const double at050 = by_hand_upright({-0.0388, -0.5986, -0.3038, 0.6033, -0.0430, 0.8332, 0.0106, 0.1336});
  EXPECT_NEAR(r.upright(speed_at(0.475)), 0.5 * (at045 + at050), 1e-6 * at050);
  EXPECT_NEAR(r.surge_force(-speed_at(0.45), 0.0), at045, 1e-6 * at045);
  EXPECT_NEAR(r.surge_force(speed_at(0.45), 0.0), -at045, 1e-6 * at045);
}

TEST(DsyhsResistance, NegativeRegressionValuesAreZeroAndRestHasNone) {
  const auto table = boat::dsyhs::read_upright_table(kUpright);
  // At Fn 0.15 the regression dips below zero for this hull: the curve holds zero there.
  EXPECT_LT(boat::dsyhs::upright_coefficient_at_node(table, kHull, 1), 0.0);
  const boat::dsyhs::Resistance r(kHull, table, boat::dsyhs::read_heel_table(kHeel), kRho, kG);
  EXPECT_EQ(r.upright(speed_at(0.15)), 0.0);
  EXPECT_EQ(r.upright(0.0), 0.0);
  EXPECT_EQ(r.surge_force(0.0, 0.3), 0.0);
}

TEST(DsyhsResistance, HeelCorrectionMatchesKeuningSonnenbergByHand) {
  const boat::dsyhs::Resistance r(kHull, boat::dsyhs::read_upright_table(kUpright),
                                  boat::dsyhs::read_heel_table(kHeel), kRho, kG);
  // Fn 0.50 row: 1e-3 (u0 + u1 L/B + u2 B/T + u3 (B/T)^2 + u4 LCB + u5 LCB^2), LCB = -3.5 %.
  const double lcb = -3.5, bt = 8.0;
  const double d20 = 1e-3 * (-0.1976 - 0.1480 * 4.4 - 0.6593 * bt + 0.1862 * bt * bt - 0.7489 * lcb - 0.1648 * lcb * lcb) *
                     kHull.V_c * kRho * kG;
  EXPECT_NEAR(d20, 97.11, 0.05);
  const double phi20 = 20.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(boat::dsyhs::heel_factor(phi20), 1.0, 0.01);  // the form is normalised at 20 deg
  EXPECT_NEAR(r.heel_delta(speed_at(0.50), phi20), d20 * 6.0 * std::pow(phi20, 1.7), 1e-6 * d20);
  EXPECT_NEAR(r.heel_delta(speed_at(0.50), -phi20), r.heel_delta(speed_at(0.50), phi20), 1e-12);
  // Above the heel table (Fn 0.55) the correction is held at its last value.
  EXPECT_NEAR(r.heel_delta(speed_at(0.70), phi20), r.heel_delta(speed_at(0.55), phi20), 1e-9);
  EXPECT_EQ(r.heel_delta(speed_at(0.50), 0.0), 0.0);
}

TEST(DsyhsResistance, AHullOutsideTheSeriesIsRefusedNamingEveryRatio) {
  Hull narrow = kHull;
  narrow.B_WL = 1.2;  // L/B = 7.3 > 5.88, B/T = 4.8 inside
  narrow.C_p = 0.65;  // > 0.60
  const std::string out = boat::dsyhs::outside_series(narrow);
  EXPECT_NE(out.find("L_WL/B_WL = 7.333 outside [2.73, 5.88]"), std::string::npos) << out;
  EXPECT_NE(out.find("C_p = 0.65 outside [0.52, 0.6]"), std::string::npos) << out;
  EXPECT_EQ(out.find("B_WL/T_c"), std::string::npos) << out;
  EXPECT_TRUE(boat::dsyhs::outside_series(kHull).empty()) << boat::dsyhs::outside_series(kHull);
  try {
    boat::dsyhs::Resistance(narrow, boat::dsyhs::read_upright_table(kUpright), boat::dsyhs::read_heel_table(kHeel), kRho, kG);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the Delft series"), std::string::npos) << e.what();
  }
}

TEST(DsyhsResistance, TheBoatStopsARunBeyondTheTableAndOnlyThen) {
  const boat::wille4dof::Model m(io::load_boat_preset("wille2017_dsyhs").get<boat::wille4dof::Params>());
  ASSERT_NE(m.residuary(), nullptr);
  auto s = testing::rest_state();
  s.u = speed_at(0.74);
  EXPECT_EQ(boat::wille4dof::check(m, s), "");
  s.u = speed_at(0.76);
  EXPECT_NE(boat::wille4dof::check(m, s).find("beyond the residuary-resistance table"), std::string::npos);
  // Paper 1's preset has none, and no such limit.
  EXPECT_EQ(testing::paper1_boat().residuary(), nullptr);
  EXPECT_EQ(boat::wille4dof::check(testing::paper1_boat(), s), "");
}

TEST(DsyhsResistance, EntersTheSurgeDampingOfTheBoatWithHeel) {
  const auto p_on = io::load_boat_preset("wille2017_dsyhs").get<boat::wille4dof::Params>();
  auto p_off = p_on;
  p_off.residuary.on = false;
  const boat::wille4dof::Model on(p_on), off(p_off);
  auto s = testing::rest_state();
  s.u = speed_at(0.45);
  s.phi = 0.3;
  const env::EnvSample e{{0.0, 0.0}, {0.0, 0.0}};
  const auto f_on = boat::wille4dof::forces(on, s, {}, e), f_off = boat::wille4dof::forces(off, s, {}, e);
  const double expected = on.residuary()->upright(s.u) + on.residuary()->heel_delta(s.u, s.phi);
  EXPECT_GT(expected, 300.0);
  EXPECT_NEAR(f_on.D[0] - f_off.D[0], expected, 1e-9 * expected);
  for (int i = 1; i < 4; ++i) EXPECT_EQ(f_on.D[i], f_off.D[i]);
}

TEST(DsyhsResistance, ABadResiduarySectionIsReportedWithItsKey) {
  try {
    io::load_scenario("fresh_breeze_dsyhs", {"boat.residuary.C_p=1.5"});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("C_p"), std::string::npos) << e.what();
  }
  try {
    io::load_scenario("fresh_breeze_dsyhs", {"boat.residuary.Cp=0.55"});
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

// A reviewer's check against a hull worked elsewhere: the YD-40 of Larsson and Eliasson,
// "Principles of Yacht Design" (Appendix 1, half-loaded), at Fn 0.35 (3.47 m/s). The same 2008
// regression, in the independent implementation ydeos_hydrodynamics (tests/test_delft.py,
// rho 1025, g 9.80665), gives 521.815 N; the book's Series-3 method gives 611 N for this hull.
// A digit mistyped in the table's rows 0.35/0.40, a ratio taken upside down (B/L for L/B), the
// LCB fraction as a percentage or the weight without g would all move it far beyond 0.01 %.
TEST(DsyhsResistance, TheYd40HullMatchesAnIndependentImplementationAndTheBook) {
  const Hull yd40{10.02, 3.17, 0.57, 7.63, 0.535, 0.550, 0.56, 0.75, 22.0};
  constexpr double g0 = 9.80665;
  const boat::dsyhs::Resistance r(yd40, boat::dsyhs::read_upright_table(kUpright),
                                  boat::dsyhs::read_heel_table(kHeel), 1025.0, g0);
  const double R = r.upright(3.47);
  EXPECT_NEAR(R, 521.8152569777417, 1e-4 * 521.8);
  // The 2008 refit over the extended series sits 15 % under the book's older regression here.
  EXPECT_NEAR(R / 611.0, 0.85, 0.05);
  // Rr / (rho g V_c) is of the order of 0.7 % at Fn 0.35 for a moderate cruiser.
  EXPECT_NEAR(R / (1025.0 * g0 * 7.63), 0.0068, 0.0003);
}

}  // namespace
}  // namespace leeway
