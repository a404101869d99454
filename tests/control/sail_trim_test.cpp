#include "leeway/control/sail_trim.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/csv_table.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/foil/foil.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;
using core::deg2rad;
using core::rad2deg;

control::SailTrim paper_trim(const control::SailTrimParams& p = {}) {
  const auto& m = testing::paper1_boat();
  return control::SailTrim(m.sail(), m.params().lambda_sat, p);
}

boat::Observation vane(double awa_deg, double roll_deg = 0.0) {
  boat::Observation o;
  o.apparent_wind_angle_rad = deg2rad(awa_deg);
  o.apparent_wind_speed_mps = 6.0;
  o.roll_rad = deg2rad(roll_deg);
  return o;
}

// Apparent wind angles from dead ahead to dead astern, both sides, zero excluded.
std::vector<double> awa_sweep_deg() {
  std::vector<double> a;
  for (double d = 2.0; d <= 180.0; d += 2.0) {
    a.push_back(d);
    a.push_back(-d);
  }
  return a;
}

// ---------------------------------------------------------------------------------------------

// C_X = C_L sin(awa) - C_D cos(awa) is the sail's forward force per unit of dynamic pressure and
// area: checked against the plant's own sail force (eq 29's x row) on a boat at rest, where the
// apparent wind is the true wind and no rotation terms enter eq 26.
TEST(SailTrim, DriveCoefficientIsThePlantsForwardSailForce) {
  const auto& m = testing::paper1_boat();
  const auto& P = m.params();
  const auto trim = paper_trim();
  for (double awa_deg : {-150.0, -90.0, -45.0, 30.0, 60.0, 120.0, 175.0})
    for (double lambda_deg : {-80.0, -20.0, 0.0, 5.0, 40.0}) {
      w4::State s = testing::rest_state();
      s.lambda = deg2rad(lambda_deg);
      env::EnvSample e;
      const double V = 5.0;
      e.wind_n = core::polar_toward(V, deg2rad(awa_deg) + core::kPi);  // heading 0: from awa
      const double X = w4::sail_load(m, s, 0.0, e).F[0];
      const double alpha = core::wrap_pi(deg2rad(awa_deg - lambda_deg));  // eq 28
      const double q = 0.5 * P.rho_a * P.A_s * V * V;
      // 1e-9 relative (+ 1e-9 N for near-zero forces): same table, different operation order
      EXPECT_NEAR(q * trim.drive_coefficient(alpha, deg2rad(awa_deg)), X, 1e-9 * std::abs(X) + 1e-9)
          << "awa " << awa_deg << " lambda " << lambda_deg;
    }
}

// The boom goes to leeward: wind from starboard (awa > 0) puts it to port (positive), from port
// to starboard, at every wind angle and heel.
TEST(SailTrim, BoomIsAlwaysOnTheLeewardSide) {
  const auto trim = paper_trim();
  for (double roll : {0.0, 10.0, 30.0, -30.0, 60.0})
    for (double awa : awa_sweep_deg()) {
      const double boom = trim.boom_angle(vane(awa, roll));
      ASSERT_TRUE(std::isfinite(boom));
      // sheeted hard in (boom on the centreline) is allowed at small angles; never to windward
      EXPECT_GE(boom * awa, 0.0) << "awa " << awa << " roll " << roll;
      if (std::abs(awa) >= 30.0) {
        EXPECT_EQ(core::sign(boom), core::sign(awa)) << awa;
      }
    }
}

// Port/starboard mirror: the law is odd in the apparent wind angle.
TEST(SailTrim, MirrorsBetweenTacks) {
  const auto trim = paper_trim();
  for (double roll : {0.0, 25.0})
    for (double awa = 2.0; awa <= 178.0; awa += 4.0)
      EXPECT_DOUBLE_EQ(trim.boom_angle(vane(-awa, -roll)), -trim.boom_angle(vane(awa, roll))) << awa;
}

// Upright (no easing) the chosen angle of attack alpha = awa - lambda (eq 28) is the best forward
// drive a fine (0.01 deg) brute-force search finds, to within one 0.5 deg search step.
TEST(SailTrim, ChosenAngleOfAttackMaximisesDrive) {
  const auto& P = testing::paper1_boat().params();
  const control::SailTrimParams params;
  const auto trim = paper_trim(params);
  for (double awa_deg : awa_sweep_deg()) {
    const double awa = deg2rad(awa_deg);
    const double boom = trim.boom_angle(vane(awa_deg));
    const double chosen = awa - boom;
    double best_alpha = 0.0, best = -1e300;
    const double side = awa > 0 ? 1.0 : -1.0;
    for (double a_deg = 0.0; a_deg <= std::abs(awa_deg) + 1e-9; a_deg += 0.01) {
      const double alpha = side * deg2rad(a_deg);
      if (std::abs(awa - alpha) > P.lambda_sat) continue;  // the boom cannot go there
      const double d = trim.drive_coefficient(alpha, awa);
      if (d > best) best = d, best_alpha = alpha;
    }
    EXPECT_NEAR(chosen, best_alpha, params.search_step_rad + 1e-9) << "awa " << awa_deg;
    // and the drive lost to the coarse step is small: the polar's slope (< 4 per rad) times
    // half a degree of angle
    EXPECT_GE(trim.drive_coefficient(chosen, awa), best - 4.0 * params.search_step_rad)
        << "awa " << awa_deg;
    // from 45 deg off the wind on, the chosen trim drives the boat forward
    if (std::abs(awa_deg) >= 45.0) {
      EXPECT_GT(trim.drive_coefficient(chosen, awa), 0.0) << awa_deg;
    }
  }
}

// Beyond the heel limit the sheet is eased: |boom| grows with heel, strictly until it reaches
// |awa| (sail luffing) or lambda_sat, and never passes either. Below the limit heel changes
// nothing, and heel to port eases the same as heel to starboard.
TEST(SailTrim, EasesMonotonicallyWithHeelBeyondTheLimitWithinAwaAndLambdaSat) {
  const auto& P = testing::paper1_boat().params();
  const control::SailTrimParams params;  // limit 20 deg, gain 2
  const auto trim = paper_trim(params);
  for (double awa : {-160.0, -90.0, -40.0, 25.0, 50.0, 100.0, 130.0, 178.0}) {
    const double cap = std::min(std::abs(deg2rad(awa)), P.lambda_sat);
    const double upright = std::abs(trim.boom_angle(vane(awa, 0.0)));
    double prev = upright;
    bool reached_cap = false;
    for (double roll = 0.0; roll <= 80.0; roll += 0.5) {
      const double boom = trim.boom_angle(vane(awa, roll));
      const double b = std::abs(boom);
      EXPECT_EQ(trim.boom_angle(vane(awa, -roll)), boom) << "heel to port eases alike";
      EXPECT_LE(b, cap + 1e-12) << "awa " << awa << " roll " << roll;
      EXPECT_GE(b, prev) << "awa " << awa << " roll " << roll;  // monotone
      if (roll <= rad2deg(params.heel_limit_rad)) {
        EXPECT_EQ(b, upright) << "no easing below the heel limit, roll " << roll;
      } else if (!reached_cap) {
        // strictly more, by the gain times the extra heel, until the cap
        const double want = std::min(upright + params.ease_gain * (deg2rad(roll) - params.heel_limit_rad), cap);
        EXPECT_NEAR(b, want, 1e-12) << "awa " << awa << " roll " << roll;
        if (b < cap) {
          EXPECT_GT(b, prev);
        }
      }
      reached_cap = reached_cap || b >= cap - 1e-12;
      prev = b;
    }
    // 60 deg of heel eases 80 deg of boom: every case ends at the cap
    EXPECT_TRUE(reached_cap) << awa;
  }
}

TEST(SailTrim, NeverPassesLambdaSatOrTheApparentWind) {
  for (double lambda_sat_deg : {110.0, 60.0, 15.0}) {
    const auto& m = testing::paper1_boat();
    const control::SailTrim trim(m.sail(), deg2rad(lambda_sat_deg), {});
    for (double roll : {0.0, 35.0, 70.0})
      for (double awa : awa_sweep_deg()) {
        const double b = std::abs(trim.boom_angle(vane(awa, roll)));
        EXPECT_LE(b, deg2rad(lambda_sat_deg) + 1e-12) << awa;
        EXPECT_LE(b, std::abs(deg2rad(awa)) + 1e-12) << awa;
      }
  }
}

// Head to wind (awa = 0) and dead downwind (awa = +-180 deg) the law must still give a finite,
// admissible boom angle.
TEST(SailTrim, HeadToWindAndDeadDownwindGiveFiniteAnswers) {
  const auto& P = testing::paper1_boat().params();
  const auto trim = paper_trim();
  for (double roll : {0.0, 40.0}) {
    const double b0 = trim.boom_angle(vane(0.0, roll));
    ASSERT_TRUE(std::isfinite(b0));
    EXPECT_EQ(b0, 0.0);  // nothing to trim to: the boom stays on the centreline
    for (double awa : {180.0, -180.0}) {
      const double b = trim.boom_angle(vane(awa, roll));
      ASSERT_TRUE(std::isfinite(b));
      EXPECT_LE(std::abs(b), P.lambda_sat);
      // running: the boom well out, where the sail's drag pushes the boat
      EXPECT_GT(std::abs(b), deg2rad(60.0));
    }
  }
}

TEST(SailTrim, SameInputsGiveTheSameBoom) {
  const auto a = paper_trim(), b = paper_trim();
  for (double awa : awa_sweep_deg()) {
    const auto o = vane(awa, 12.0);
    EXPECT_EQ(a.boom_angle(o), b.boom_angle(o));
    EXPECT_EQ(a.boom_angle(o), a.boom_angle(o));
  }
}

// ---------------------------------------------------------------------------------------------
// boom_angle() skips runs of candidates whose bound cannot beat the best drive found (issue 10);
// it must choose what the plain scan of every candidate chooses, to the bit, ties included.

// The plain scan: every candidate a = 0, step, 2 step, ... in order (accumulated as the table
// is), by drive_coefficient(); the first of equal drives kept, or with keep_last the last.
double scanned_boom(const control::SailTrim& trim, double lambda_sat, const control::SailTrimParams& p,
                    const boat::Observation& o, bool keep_last = false) {
  const double awa = o.apparent_wind_angle_rad;
  const double side = awa < 0.0 ? -1.0 : 1.0;
  const double max_alpha = std::abs(awa);
  double best_alpha = 0.0, best = -1e300;
  for (double a = 0.0; a <= core::kPi + 1e-12; a += p.search_step_rad) {
    if (!(a <= max_alpha + 1e-12)) break;
    const double alpha = side * a;
    if (std::abs(awa - alpha) > lambda_sat) continue;
    const double d = trim.drive_coefficient(alpha, awa);
    if (d > best || (keep_last && d == best)) best = d, best_alpha = alpha;
  }
  double boom = std::abs(awa - best_alpha);
  const double excess = std::abs(o.roll_rad) - p.heel_limit_rad;
  if (excess > 0.0) boom += p.ease_gain * excess;
  return side * std::min({boom, max_alpha, lambda_sat});
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Apparent wind angles every 0.05 deg over a full turn, with the edges a search meets: head to
// wind, dead downwind and the boom's limit, each also one ulp either side.
std::vector<double> dense_awa_rad(double lambda_sat) {
  std::vector<double> a;
  for (int i = -3600; i <= 3600; ++i) a.push_back(deg2rad(0.05 * i));
  for (double e : {0.0, core::kPi, lambda_sat})
    for (double x : {e, -e}) {
      a.push_back(x);
      a.push_back(std::nextafter(x, 10.0));
      a.push_back(std::nextafter(x, -10.0));
    }
  return a;
}

// Counts the wind angles where boom_angle() and the scan differ in any bit; with keep_last, how
// many where it differs from the scan that keeps the last of equal drives.
int disagreements(const foil::Foil& sail, double lambda_sat, const control::SailTrimParams& p,
                  bool keep_last = false) {
  const control::SailTrim trim(sail, lambda_sat, p);
  int n = 0;
  for (double awa : dense_awa_rad(lambda_sat))
    for (double roll : {0.0, 35.0}) {
      boat::Observation o = vane(0.0, roll);
      o.apparent_wind_angle_rad = awa;
      n += bits(trim.boom_angle(o)) != bits(scanned_boom(trim, lambda_sat, p, o, keep_last));
    }
  return n;
}

// A symmetric polar from rows (alpha_deg, cl, cd) on [0, 180] deg, used as it is.
foil::Foil polar(const std::vector<std::array<double, 3>>& rows) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "alpha_deg,cl,cd\n";
  for (const auto& r : rows) csv << r[0] << ',' << r[1] << ',' << r[2] << '\n';
  return foil::Foil(foil::FoilTable::from_csv(core::parse_csv(csv.str(), "test polar")), {});
}

TEST(SailTrim, SkippingCandidatesChoosesWhatTheFullScanChooses) {
  const auto& m = testing::paper1_boat();
  for (double lambda_sat : {m.params().lambda_sat, deg2rad(110.0), deg2rad(60.0), deg2rad(15.0)})
    for (double step_deg : {0.5, 0.37, 0.1, 5.0}) {
      control::SailTrimParams p;
      p.search_step_rad = deg2rad(step_deg);
      EXPECT_EQ(disagreements(m.sail(), lambda_sat, p), 0)
          << "lambda_sat " << rad2deg(lambda_sat) << " step " << step_deg;
    }
}

// A polar of many local maxima, where a bound that is not one would skip the best run.
TEST(SailTrim, SkippingCandidatesChoosesWhatTheFullScanChoosesOnABumpyPolar) {
  std::vector<std::array<double, 3>> rows;
  for (int d = 0; d <= 180; ++d) {
    const double a = deg2rad(d);
    rows.push_back({double(d), 1.3 * std::sin(2 * a) + 0.25 * std::sin(11 * a),
                    0.08 + 1.2 * std::sin(a) * std::sin(a) + 0.04 * std::cos(7 * a)});
  }
  const foil::Foil sail = polar(rows);
  for (double step_deg : {0.5, 0.23, 2.0}) {
    control::SailTrimParams p;
    p.search_step_rad = deg2rad(step_deg);
    EXPECT_EQ(disagreements(sail, deg2rad(85.0), p), 0) << "step " << step_deg;
  }
}

// A polar flat from 20 to 40 deg: the candidates there drive exactly alike, and the first of
// them must be chosen. The scan that keeps the last (the case that must fail) differs from it.
TEST(SailTrim, EqualDrivesGoToTheFirstCandidateAsInTheFullScan) {
  const foil::Foil sail = polar({{0, 0.0, 0.1}, {10, 0.6, 0.1}, {20, 1.0, 0.1}, {40, 1.0, 0.1},
                                 {50, 0.7, 0.3}, {90, 0.0, 1.2}, {180, 0.0, 0.1}});
  const control::SailTrimParams p;
  EXPECT_EQ(disagreements(sail, deg2rad(85.0), p), 0);
  EXPECT_GT(disagreements(sail, deg2rad(85.0), p, /*keep_last=*/true), 1000);
}

}  // namespace
}  // namespace leeway
