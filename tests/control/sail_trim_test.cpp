#include "leeway/control/sail_trim.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"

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

}  // namespace
}  // namespace leeway
