#include "leeway/control/course_correction.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/control/sail_trim.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/io/scenario_loader.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;
using control::CourseCorrectionParams;
using control::UnwantedForce;
using core::deg2rad;
using core::rad2deg;
using core::Vec2;
using core::Vec4;

CourseCorrectionParams params(UnwantedForce f) {
  CourseCorrectionParams c;
  c.force = f;
  return c;
}

env::EnvSample wind_from(double from_deg, double speed, Vec2 current_n = {0.0, 0.0}) {
  env::EnvSample e;
  e.wind_n = core::polar_toward(speed, deg2rad(from_deg) + core::kPi);
  e.current_n = current_n;
  return e;
}

// Sailing north at 2.6 m/s, upright, no rates, rudder amidships, boom as given.
w4::State ahead(double lambda_deg, double u = 2.6) {
  w4::State s = testing::rest_state();
  s.u = u;
  s.lambda = deg2rad(lambda_deg);
  return s;
}

double correction(const control::HeadingFl& fl, const w4::State& s, const env::EnvSample& e,
                  const CourseCorrectionParams& c, double lambda_dot = 0.0) {
  const auto view = control::model_view(w4::observe(fl.model(), 0.0, s, {s.sigma, s.lambda}, e));
  return control::drift_correction(fl, view, lambda_dot, c);
}

control::HeadingFl paper_fl() { return {testing::paper1_boat().params(), {}}; }

// The preset with every hull damping term switched off (D(nu_r) = 0 in eqs 12-19).
control::HeadingFl undamped_fl() {
  w4::Params p = testing::paper1_boat().params();
  p.d_l11 = p.d_l22 = p.d_l66 = 0.0;
  p.S_H = 0.0;     // eq 15
  p.T_hull = 0.0;  // eqs 17-18: no draft, no cross flow
  p.B_F0 = p.B_L = 0.0;
  return {p, {}};
}

// Eq 58 linearises the keel's lift with the secant slope from 0 to 5 deg. The NACA 0015 table is
// straight there, so at the 2-3 deg of drift below the keel's real lift is the linear one; what
// separates the balance of eq 57 (body y) from exact is the keel's drag, of which sin(beta)
// acts across the hull, and the cos(beta) of its lift: measured 0.44 %, held to 1 %. Across the
// track (eq 56) drag has no component and lift all of it: measured 1e-14, held to 1e-6.
constexpr double kBodyYBalance = 0.01;
constexpr double kAcrossTrackBalance = 1e-6;

// Eq 58's C_L0, recomputed from the keel's polar: the secant from 0 to 5 deg at speed V.
double keel_slope(const w4::Model& m, double V) {
  const double a = deg2rad(5.0);
  return m.keel().coefficients(a, V, m.params().nu_w).cl / a;
}

// ---------------------------------------------------------------------------------------------

TEST(CourseCorrection, IsZeroWithoutSideForce) {
  const auto fl = paper_fl();
  const env::EnvSample calm;  // no wind, no current
  for (double psi_deg : {0.0, 37.0, 250.0}) {
    w4::State s = ahead(0.0);  // boom and rudder amidships: the sail meets the breeze head on
    s.psi = deg2rad(psi_deg);
    // the model agrees there is no side force on sail or rudder
    const auto& m = fl.model();
    ASSERT_EQ(w4::sail_load(m, s, 0.0, calm).F[1], 0.0);
    ASSERT_EQ(w4::rudder_load(m, s, w4::relative_velocity(s, calm)).F[1], 0.0);
    EXPECT_EQ(correction(fl, s, calm, params(UnwantedForce::kPaper)), 0.0) << psi_deg;
    // eq 56 multiplies the sail's drag S_x' by cos(beta - pi/2), which is 6e-17 rather than 0 at
    // beta = 0: a residue of ~1e-18 rad
    EXPECT_NEAR(correction(fl, s, calm, params(UnwantedForce::kWithDrag)), 0.0, 1e-15) << psi_deg;
  }
}

// Wind from port pushes the boat to starboard (S_y' > 0, F_U < 0): beta_b > 0, so that
// psi_d = chi_d - beta_b turns the bow to port, to windward (eq 52). Wind from starboard the
// other way; and the two are mirror images.
TEST(CourseCorrection, TurnsTheBowToWindward) {
  const auto fl = paper_fl();
  const auto& m = fl.model();
  const control::SailTrim trim(m.sail(), m.params().lambda_sat, {});
  int checked = 0;
  // true wind from 40 to 140 deg off the bow, each side: close hauled to broad reach
  for (double off : {40.0, 50.0, 70.0, 90.0, 110.0, 140.0}) {
    double from_port = 0.0;
    for (double side : {-1.0, 1.0}) {  // -1: from port (360 - off), +1: from starboard
      const auto e = wind_from(side * off, 4.6);
      w4::State s = ahead(0.0);
      s.lambda = trim.boom_angle(w4::observe(m, 0.0, s, {s.sigma, s.lambda}, e));  // boom to leeward, trimmed
      const double S_y = w4::sail_load(m, s, 0.0, e).F[1];
      EXPECT_EQ(core::sign(S_y), -side) << off;  // the sail pushes the boat to leeward
      for (auto f : {UnwantedForce::kPaper, UnwantedForce::kWithDrag}) {
        const double b = correction(fl, s, e, params(f));
        EXPECT_EQ(core::sign(b), -side) << "wind " << off << " deg off the bow, side " << side;
        ++checked;
        if (f == UnwantedForce::kPaper) {
          if (side < 0) {
            from_port = b;
          } else {
            // Port/starboard mirror: the same boat on the other tack. Mirrored doubles, up to
            // the rounding of sin/cos of mirrored angles.
            EXPECT_NEAR(b, -from_port, 1e-12) << off;
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 24);
}

TEST(CourseCorrection, NeverExceedsItsClamp) {
  const auto fl = paper_fl();
  for (double limit_deg : {10.0, 2.0, 30.0}) {
    CourseCorrectionParams c = params(UnwantedForce::kPaper);
    c.limit_rad = deg2rad(limit_deg);
    for (auto f : {UnwantedForce::kPaper, UnwantedForce::kWithDrag}) {
      c.force = f;
      // gale abeam and a boat barely moving: eq 58 asks for far more than the clamp
      for (double u : {0.0, 0.01, 0.05, 0.3, 1.0}) {
        EXPECT_EQ(correction(fl, ahead(-60.0, u), wind_from(270.0, 25.0), c), c.limit_rad) << u;
        EXPECT_EQ(correction(fl, ahead(60.0, u), wind_from(90.0, 25.0), c), -c.limit_rad) << u;
      }
      // and never more than the clamp over a spread of conditions
      for (double from : {0.0, 45.0, 120.0, 200.0, 300.0})
        for (double U : {0.5, 5.0, 15.0, 40.0})
          for (double u : {-1.0, 0.0, 0.02, 0.5, 3.0})
            for (double v : {-0.5, 0.0, 0.3}) {
              w4::State s = ahead(from < 180.0 ? 40.0 : -40.0, u);
              s.v = v;
              s.phi = deg2rad(15.0);
              s.sigma = deg2rad(20.0);
              const double b = correction(fl, s, wind_from(from, U), c);
              ASSERT_TRUE(std::isfinite(b));
              EXPECT_LE(std::abs(b), c.limit_rad);
            }
    }
  }
}

// Eq 58 divides by u^2 + v^2. The guard must give a finite answer at rest and must not jump as
// the speed crosses the guard's threshold and goes on to zero. Clamp opened (60 deg) and a
// light wind so that the raw value itself is seen.
TEST(CourseCorrection, ZeroSpeedGuardIsFiniteAndContinuous) {
  const auto fl = paper_fl();
  const auto& m = fl.model();
  const auto& P = m.params();
  CourseCorrectionParams c = params(UnwantedForce::kPaper);
  c.limit_rad = deg2rad(60.0);
  const auto e = wind_from(270.0, 0.3);  // a breath from port
  auto beta_at = [&](double u) { return correction(fl, ahead(-20.0, u), e, c); };

  const double at_rest = beta_at(0.0);
  ASSERT_TRUE(std::isfinite(at_rest));
  ASSERT_GT(at_rest, 0.0);
  ASSERT_LT(at_rest, c.limit_rad);  // not clamped: the guard itself is under test
  // at rest eq 58 runs with the speed held at min_speed
  const w4::State rest = ahead(-20.0, 0.0);
  const double F_U = -w4::sail_load(m, rest, 0.0, e).F[1];  // no flow, no rudder force
  const double v2 = c.min_speed_mps * c.min_speed_mps;
  // 1e-9 relative: the observation round trip of the wind direction and the order of operations
  EXPECT_NEAR(at_rest, -2.0 * F_U / (P.rho_w * P.A_k * keel_slope(m, c.min_speed_mps) * v2),
              1e-9 * at_rest);

  // no jump across the threshold: a 1e-7 relative change of speed changes beta_b by about
  // 2e-7 relative (1/u^2 above, F_U's smooth dependence below)
  const double th = c.min_speed_mps;
  EXPECT_NEAR(beta_at(th * (1 + 1e-7)), beta_at(th * (1 - 1e-7)), 1e-5 * at_rest);
  // and none on the way down to zero: neighbouring speeds 0.1 mm/s apart differ by well under
  // 1 % (above the threshold 1/u^2 changes 0.4 % per step at u = 0.05 m/s)
  double prev = beta_at(0.2), worst = 0.0;
  for (int i = 1999; i >= 0; --i) {
    const double u = 1e-4 * i;
    const double b = beta_at(u);
    ASSERT_TRUE(std::isfinite(b)) << u;
    worst = std::max(worst, std::abs(b - prev) / std::abs(prev));
    prev = b;
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(beta_at(1e-9), at_rest, 1e-6 * at_rest);
}

// What beta_b means: the drift angle (course minus heading) at which the keel, meeting the water
// at it, lifts against the side force. Fed back (the boat's sway set to the drift beta_b
// predicts, v = u tan(beta_b) / cos(phi), eq 59 backwards) until the two agree, the keel's own
// force from its polar must balance the sail's and rudder's side force of eq 57:
// K_y' + S_y' + R_y' = 0, up to the keel's drag across the hull (kBodyYBalance). Upright and
// heeled; the clamp opened so the raw value is seen.
struct Settled {
  w4::State s;
  double beta_b;
};

Settled settle_on_predicted_drift(const control::HeadingFl& fl, w4::State s, const env::EnvSample& e,
                                  const CourseCorrectionParams& c) {
  double beta_b = 0.0;
  for (int i = 0; i < 200; ++i) {
    beta_b = correction(fl, s, e, c);
    s.v = s.u * std::tan(beta_b) / std::cos(s.phi);
  }
  return {s, correction(fl, s, e, c)};
}

w4::State close_hauled(const control::HeadingFl& fl, const env::EnvSample& e, double phi_deg) {
  const auto& m = fl.model();
  const control::SailTrim trim(m.sail(), m.params().lambda_sat, {});
  w4::State s = ahead(0.0, 2.6);
  s.phi = deg2rad(phi_deg);
  s.sigma = deg2rad(1.5);
  s.lambda = trim.boom_angle(w4::observe(m, 0.0, s, {s.sigma, s.lambda}, e));
  return s;
}

TEST(CourseCorrection, PredictedDriftIsWhereTheKeelBalancesTheSideForce) {
  const auto fl = paper_fl();
  const auto& m = fl.model();
  CourseCorrectionParams c = params(UnwantedForce::kPaper);
  c.limit_rad = deg2rad(45.0);
  const auto e = wind_from(310.0, 4.6);
  for (double phi_deg : {0.0, 15.0}) {
    const Settled st = settle_on_predicted_drift(fl, close_hauled(fl, e, phi_deg), e, c);
    const auto& s = st.s;
    // converged: the boat drifts at the beta_b computed for it (eq 45's drift over ground)
    ASSERT_NEAR(std::atan2(s.v * std::cos(s.phi), s.u), st.beta_b, 1e-12);
    EXPECT_GT(rad2deg(st.beta_b), 1.0) << phi_deg;  // a few degrees, bow to windward
    EXPECT_LT(rad2deg(st.beta_b), 6.0) << phi_deg;
    const Vec2 nu_r = w4::relative_velocity(s, e);
    const double S_y = w4::sail_load(m, s, 0.0, e).F[1];
    const double R_y = w4::rudder_load(m, s, nu_r).F[1];
    const double K_y = w4::keel_load(m, s, nu_r).F[1];
    EXPECT_GT(S_y + R_y, 100.0);  // pushed to leeward (starboard) by some hundreds of newtons
    EXPECT_LT(K_y, 0.0);          // the keel lifts to windward
    const double imbalance = (K_y + S_y + R_y) / (S_y + R_y);
    RecordProperty("keel_imbalance_phi" + std::to_string(int(phi_deg)), std::to_string(imbalance));
    EXPECT_NEAR(imbalance, 0.0, kBodyYBalance) << "phi " << phi_deg << ": K_y " << K_y
                                                << ", S_y + R_y " << S_y + R_y;
  }
}

// Eq 56's F_U is the side force across the track, hull damping included: settled on its own
// predicted drift (upright, so the track is at atan2(v, u) in the hull's frame), the keel must
// balance the component of S + R - D across the track (kAcrossTrackBalance). On the preset the
// hull's sway damping is a few per cent of the side force, so the hull here damps sway fifty
// times harder (d_l22 = 800 kg/s) to make the difference plain: eq 56 balances it, and eq 57,
// which leaves the damping out, leaves measured 32 % of it unbalanced and drifts 0.45 deg more.
TEST(CourseCorrection, DragVariantIsWhereTheKeelBalancesTheForceAcrossTheTrack) {
  w4::Params p = testing::paper1_boat().params();
  p.d_l22 *= 50.0;
  const control::HeadingFl fl(p, {});
  const auto& m = fl.model();
  const auto e = wind_from(310.0, 4.6);
  double beta[2] = {0, 0}, across[2] = {0, 0};
  for (auto f : {UnwantedForce::kWithDrag, UnwantedForce::kPaper}) {
    CourseCorrectionParams c = params(f);
    c.limit_rad = deg2rad(45.0);
    const Settled st = settle_on_predicted_drift(fl, close_hauled(fl, e, 0.0), e, c);
    const auto& s = st.s;
    const Vec2 nu_r = w4::relative_velocity(s, e);
    const double b = std::atan2(s.v, s.u);
    const Vec2 across_track{-std::sin(b), std::cos(b)};  // to starboard of the track
    const Vec4 SRD = w4::sail_load(m, s, 0.0, e).F + w4::rudder_load(m, s, nu_r).F -
                     w4::hull_damping(m, nu_r, s.p, s.r);
    const Vec4 K = w4::keel_load(m, s, nu_r).F;
    const double F_across = SRD[0] * across_track.x() + SRD[1] * across_track.y();
    const double K_across = K[0] * across_track.x() + K[1] * across_track.y();
    const int i = f == UnwantedForce::kWithDrag ? 0 : 1;
    beta[i] = st.beta_b;
    across[i] = (K_across + F_across) / F_across;
    EXPECT_GT(F_across, 100.0);
  }
  EXPECT_NEAR(across[0], 0.0, kAcrossTrackBalance) << "eq 56";
  EXPECT_GT(std::abs(across[1]), 0.1) << "eq 57 should not balance it";
  EXPECT_LT(beta[0], beta[1]);  // the damping takes part of the side force: less drift
  RecordProperty("eq56_imbalance", ::testing::PrintToString(across[0]));
  RecordProperty("eq57_imbalance", std::to_string(across[1]));
  RecordProperty("beta_b_eq56_deg", std::to_string(rad2deg(beta[0])));
  RecordProperty("beta_b_eq57_deg", std::to_string(rad2deg(beta[1])));
}

// beta_b depends on the motion through the water and the air only: the same boat moving with a
// uniform current added to its velocity, to the water and to the air (a Galilean shift) gets the
// same correction, in either mode, heeled, rolling, turning and with the boom moving. (Eq 58's
// u^2 + v^2 is taken through the water; the paper has no current.) 1e-9 relative: the
// observation's round trip of wind and current.
TEST(CourseCorrection, DependsOnlyOnTheMotionThroughWaterAndAir) {
  const auto fl = paper_fl();
  w4::State s = ahead(-15.0, 2.4);
  s.psi = deg2rad(12.0);
  s.v = 0.18;
  s.phi = deg2rad(14.0);
  s.p = -0.02;
  s.r = 0.015;
  s.sigma = deg2rad(3.0);
  const auto still = wind_from(310.0, 6.0);
  for (double set_deg : {250.0, 45.0})
    for (auto f : {UnwantedForce::kPaper, UnwantedForce::kWithDrag}) {
      CourseCorrectionParams c = params(f);
      c.limit_rad = deg2rad(45.0);
      const Vec2 current = core::polar_toward(0.4, deg2rad(set_deg));
      env::EnvSample moving = still;
      moving.current_n = current;
      moving.wind_n = still.wind_n + current;
      w4::State t = s;
      const Vec2 drift_b = core::earth_to_body(s.psi, s.phi, current);
      t.u += drift_b.x();
      t.v += drift_b.y();
      const double a = correction(fl, s, still, c, 0.05), b = correction(fl, t, moving, c, 0.05);
      ASSERT_GT(std::abs(a), 1e-3);
      EXPECT_NEAR(b, a, 1e-9 * std::abs(a)) << set_deg;
      // and a current alone (the air still) does change it: the sail sees another wind
      env::EnvSample water_only = still;
      water_only.current_n = current;
      EXPECT_GT(std::abs(correction(fl, t, water_only, c, 0.05) - a), 1e-4) << set_deg;
    }
}

// With no drift (beta = 0) eq 56's cos(beta - pi/2) = 0 and sin(beta - pi/2) = -1: with no hull
// damping it is eq 57 exactly. In a current "no drift" means no sideways motion through the
// water, v_r = 0: the boat's sway over ground is then the current's.
TEST(CourseCorrection, WithDragEqualsPaperWithoutDriftAndHullDamping) {
  const auto undamped = undamped_fl();
  for (double phi_deg : {0.0, 10.0, -5.0})
    for (double r : {0.0, 0.03}) {
      w4::State s = ahead(-10.0, 2.5);
      s.phi = deg2rad(phi_deg);
      s.r = r;
      s.p = 0.02;
      s.sigma = deg2rad(-4.0);
      const auto e = wind_from(300.0, 5.0, core::polar_toward(0.3, deg2rad(60.0)));
      s.v = core::earth_to_body(s.psi, s.phi, e.current_n).y();
      ASSERT_EQ(w4::relative_velocity(s, e).y(), 0.0);
      const double paper = correction(undamped, s, e, params(UnwantedForce::kPaper));
      const double drag = correction(undamped, s, e, params(UnwantedForce::kWithDrag));
      ASSERT_GT(std::abs(paper), 1e-3);
      // cos(-pi/2) is 6e-17, not 0: it leaves S_x'/F_U ~ 1e-16 relative
      EXPECT_NEAR(drag, paper, 1e-12 * std::abs(paper)) << phi_deg << " " << r;
    }
  // The preset's hull, still water, no drift, no yaw: sway damping vanishes, so the same holds.
  const auto fl = paper_fl();
  const w4::State s = ahead(-10.0, 2.5);
  const auto e = wind_from(300.0, 5.0);
  EXPECT_NEAR(correction(fl, s, e, params(UnwantedForce::kWithDrag)),
              correction(fl, s, e, params(UnwantedForce::kPaper)), 1e-12);
}

// The paper's explanation for its 0.22 deg residual (section 4): dropping the drag term makes the
// correction "slightly bigger than it should be". Drifting to leeward the hull's sway damping
// opposes the side force, so eq 56 gives a smaller |beta_b| than eq 57, on either tack.
TEST(CourseCorrection, DragTermMakesTheCorrectionSmallerWhenDriftingToLeeward) {
  const auto fl = paper_fl();
  for (double side : {-1.0, 1.0}) {
    w4::State s = ahead(side * 12.0, 2.6);
    s.v = -side * 0.15;       // to leeward
    s.phi = -side * deg2rad(6.4);
    const auto e = wind_from(side * 50.0, 4.6);
    const double paper = correction(fl, s, e, params(UnwantedForce::kPaper));
    const double drag = correction(fl, s, e, params(UnwantedForce::kWithDrag));
    EXPECT_EQ(core::sign(paper), core::sign(drag));
    EXPECT_LT(std::abs(drag), std::abs(paper)) << side;
  }
}

// Eq 56's drag includes the residuary resistance when the boat has one (issue 13): on the
// realistic preset, fast (Fn 0.48) and heeled, the correction moves by exactly what the
// residuary force's component across the track, -R_r sin(beta), gives through eq 58.
TEST(CourseCorrection, DragVariantIncludesTheResiduaryResistance) {
  const w4::Params on = io::load_boat_preset("wille2017_dsyhs").get<w4::Params>();
  ASSERT_TRUE(on.residuary.on);
  w4::Params off = on;
  off.residuary.on = false;
  const control::HeadingFl fl_on(on, {}), fl_off(off, {});
  ASSERT_NE(fl_on.model().residuary(), nullptr);
  w4::State s = ahead(-25.0, 4.5);
  s.v = -0.25;  // drifting to leeward
  s.phi = deg2rad(15.0);
  const auto e = wind_from(300.0, 9.0);
  CourseCorrectionParams c = params(UnwantedForce::kWithDrag);
  c.limit_rad = deg2rad(45.0);
  const double b_on = correction(fl_on, s, e, c), b_off = correction(fl_off, s, e, c);
  const Vec2 nu_r = w4::relative_velocity(s, e);
  const double Rr = -fl_on.model().residuary()->surge_force(nu_r.x(), s.phi);
  ASSERT_GT(Rr, 200.0);  // N, Fn 0.48 and 15 deg of heel
  const double beta = std::atan2(nu_r.y() * std::cos(s.phi), nu_r.x());
  const double V2 = nu_r.squaredNorm();
  const double C_L0 = control::lift_slope(fl_on.model().keel(), std::sqrt(V2), on.nu_w, fl_on.gains().linearisation_rad);
  // beta_b = -2 F_U cos(phi) / (rho A_k C_L0 V^2) and F_U gains -R_r sin(beta).
  const double expected = 2.0 * Rr * std::sin(beta) * std::cos(s.phi) / (on.rho_w * on.A_k * C_L0 * V2);
  EXPECT_NEAR(b_on - b_off, expected, 1e-9 + 1e-9 * std::abs(expected));
  EXPECT_GT(std::abs(b_on - b_off), deg2rad(0.03));  // measured 0.052 deg
  RecordProperty("beta_b_change_deg", std::to_string(rad2deg(b_on - b_off)));
  // The paper's eq 57 has no drag and does not change.
  EXPECT_EQ(correction(fl_on, s, e, params(UnwantedForce::kPaper)),
            correction(fl_off, s, e, params(UnwantedForce::kPaper)));
}

}  // namespace
}  // namespace leeway
