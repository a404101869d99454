#include "leeway/control/heading_fl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/control/course_control.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;
using core::deg2rad;
using core::rad2deg;
using core::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A number for RecordProperty, to 6 significant digits.
std::string as_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

// Close hauled on port tack, about where the paper's run sails: heading north, wind from 310 deg
// (off the port bow), some leeway, heel to starboard, a little rudder, boom to starboard, and a
// current so that nu_r differs from nu.
w4::State sailing_state() {
  w4::State s = testing::rest_state();
  s.x = 12.0;
  s.y = -3.0;
  s.phi = deg2rad(6.4);
  s.psi = deg2rad(3.0);
  s.u = 2.6;
  s.v = 0.15;
  s.p = 0.01;
  s.r = 0.0;
  s.sigma = deg2rad(1.5);
  s.lambda = deg2rad(-12.0);
  return s;
}

env::EnvSample sailing_env() {
  env::EnvSample e;
  e.wind_n = core::polar_toward(4.6, deg2rad(130.0));    // from 310 deg
  e.current_n = core::polar_toward(0.3, deg2rad(200.0));  // sets toward SSW
  return e;
}

control::ModelView view_of(const w4::State& s, const env::EnvSample& e) {
  return control::model_view(w4::observe(testing::paper1_boat(), 0.0, s, {s.sigma, s.lambda}, e));
}

control::HeadingFl paper_controller() {
  return control::HeadingFl(testing::paper1_boat().params(), control::HeadingFlGains{});
}

// ---------------------------------------------------------------------------------------------
// model_view: the controller's reconstruction of state and environment from the sensors

// The sailing state at headings on all four quadrants and at heels either way, up to 60 deg.
template <class Check>
void at_attitudes(Check check) {
  for (double psi_deg : {3.0, -140.0, 359.0, 181.0})
    for (double phi_deg : {0.0, 6.4, -25.0, 60.0}) {
      w4::State s = sailing_state();
      s.psi = deg2rad(psi_deg);
      s.phi = deg2rad(phi_deg);
      SCOPED_TRACE(::testing::Message() << "psi " << psi_deg << " phi " << phi_deg);
      check(s);
    }
}

TEST(HeadingFlModelView, RoundTripsStateWindAndCurrentThroughObserve) {
  const auto& m = testing::paper1_boat();
  at_attitudes([&](w4::State s) {
    s.r = -0.03;
    const env::EnvSample e = sailing_env();
    const auto v = control::model_view(w4::observe(m, 5.0, s, {s.sigma, s.lambda}, e));
    // 1e-12: a few ulps of trig and a 2x2 inverse on O(1) numbers
    EXPECT_EQ(v.state.x, s.x);
    EXPECT_EQ(v.state.y, s.y);
    EXPECT_EQ(v.state.phi, s.phi);
    EXPECT_NEAR(core::wrap_pi(v.state.psi - s.psi), 0.0, 1e-12);
    EXPECT_EQ(v.state.u, s.u);
    EXPECT_EQ(v.state.v, s.v);
    EXPECT_EQ(v.state.p, s.p);
    EXPECT_EQ(v.state.r, s.r);
    EXPECT_EQ(v.state.sigma, s.sigma);
    EXPECT_EQ(v.state.lambda, s.lambda);
    EXPECT_NEAR(v.env.wind_n.x(), e.wind_n.x(), 1e-12);
    EXPECT_NEAR(v.env.wind_n.y(), e.wind_n.y(), 1e-12);
    EXPECT_NEAR(v.env.current_n.x(), e.current_n.x(), 1e-12);
    EXPECT_NEAR(v.env.current_n.y(), e.current_n.y(), 1e-12);
    // and so the controller's model sees the plant's flow and loads
    const Vec2 nu_r = w4::relative_velocity(s, e), nu_r_v = w4::relative_velocity(v.state, v.env);
    EXPECT_NEAR(nu_r_v.x(), nu_r.x(), 1e-12);
    EXPECT_NEAR(nu_r_v.y(), nu_r.y(), 1e-12);
    const double N_plant = w4::sail_load(m, s, 0.1, e).F[3];
    EXPECT_NEAR(w4::sail_load(m, v.state, 0.1, v.env).F[3], N_plant, 1e-9 * std::abs(N_plant));
  });
}

TEST(HeadingFlModelView, StillWaterAndCalmAirGiveZeroCurrentAndWind) {
  const auto& m = testing::paper1_boat();
  w4::State s = sailing_state();
  s.phi = deg2rad(20.0);
  const auto v = control::model_view(w4::observe(m, 0.0, s, {s.sigma, s.lambda}, env::EnvSample{}));
  EXPECT_NEAR(v.env.current_n.norm(), 0.0, 1e-15);
  EXPECT_EQ(v.env.wind_n.norm(), 0.0);
}

// The view's cosines and sines serve eqs 5 and 25 in place of relative_velocity's and
// sail_load's own (issue 10): they must give those functions' results to the bit, and they must
// be used (a wrong heading's sine moves the flow: the case that must fail).
TEST(HeadingFlModelView, ItsTrigonometryGivesTheModelFunctionsResultsToTheBit) {
  const auto& m = testing::paper1_boat();
  at_attitudes([&](const w4::State& s) {
    auto v = view_of(s, sailing_env());
    EXPECT_EQ(v.cos_psi, std::cos(v.state.psi));
    EXPECT_EQ(v.sin_psi, std::sin(v.state.psi));
    const Vec2 nu_r = w4::relative_velocity(v.state, v.env);
    EXPECT_EQ(v.relative_velocity().x(), nu_r.x());
    EXPECT_EQ(v.relative_velocity().y(), nu_r.y());
    const auto sail = w4::sail_load(m, v.state, 0.1, v.env).F;
    const auto sail_b = w4::sail_load(m, v.state, 0.1, v.to_body(v.env.wind_n)).F;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(sail_b[i], sail[i]) << i;
    const auto terms = control::shared_terms(m, v, 0.1);
    EXPECT_EQ(terms.nu_r.y(), nu_r.y());
    EXPECT_EQ(terms.sail.F[3], sail[3]);
    v.sin_psi = std::sin(v.state.psi + 0.1);
    EXPECT_NE(v.relative_velocity().y(), nu_r.y());
    EXPECT_NE(control::shared_terms(m, v, 0.1).sail.F[3], sail[3]);
  });
}

// The view keeps cos(phi) for eq 59 (issue 10): it must be the cos of the roll
// it holds, to the bit, and drift_correction() must use it (a wrong one moves
// beta_b: the case that must fail).
TEST(HeadingFlModelView, KeepsTheCosineOfItsRoll) {
  const auto& m = testing::paper1_boat();
  const auto fl = paper_controller();
  for (double phi_deg : {0.0, 6.4, -25.0, 60.0, 89.0}) {
    w4::State s = sailing_state();
    s.phi = deg2rad(phi_deg);
    auto v = control::model_view(w4::observe(m, 0.0, s, {s.sigma, s.lambda}, sailing_env()));
    EXPECT_EQ(v.cos_phi, std::cos(v.state.phi)) << phi_deg;
    const double beta_b = control::drift_correction(fl, v, 0.0, {});
    v.cos_phi = std::cos(v.state.phi + 0.1);
    EXPECT_NE(control::drift_correction(fl, v, 0.0, {}), beta_b) << phi_deg;
  }
}

// ---------------------------------------------------------------------------------------------
// desired_moment (eq 48)

// The plant's rudder angle that gives yaw moment R exactly (full polar, drag included), found by
// bisection: eq 48's moment delivered as asked, whatever eq 51 would make of it.
double plant_sigma_for_moment(const w4::State& s, const env::EnvSample& e, double R) {
  const auto& m = testing::paper1_boat();
  const auto& P = m.params();
  const Vec2 nu_r = w4::relative_velocity(s, e);
  auto rudder_N = [&](double sigma) {
    w4::State t = s;
    t.sigma = sigma;
    return w4::rudder_load(m, t, nu_r).F[3];
  };
  double lo = -P.sigma_sat, hi = P.sigma_sat;  // N decreases with sigma (positive turns to port)
  EXPECT_GT(rudder_N(lo), R);
  EXPECT_LT(rudder_N(hi), R);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (rudder_N(mid) > R ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The plant's forces with the rudder delivering R and the boom moving at lambda_dot (its
// command set so that the sail's lag gives that rate).
w4::Forces plant_with_rudder_moment(w4::State s, const env::EnvSample& e, double R, double lambda_dot) {
  const auto& m = testing::paper1_boat();
  s.sigma = plant_sigma_for_moment(s, e, R);
  const boat::Command cmd{s.sigma, s.lambda + lambda_dot * m.params().T_lambda};
  const auto f = w4::forces(m, s, cmd, e);
  EXPECT_NEAR(f.lambda_dot, lambda_dot, 1e-12);
  EXPECT_NEAR(f.rudder.F[3], R, 1e-6);
  return f;
}

// Eq 48's purpose at zero error and yaw rate: the rudder moment it asks for, delivered by the
// plant's rudder, leaves no yaw moment on the plant at all. Its yaw row of eq 3 is then sail +
// keel + rudder - the Munk moment (C_RB, g and, at r = 0, the hull's symmetric cross flow give
// none; with r = 0 and Y_pdot = 0 the full C_A's yaw row is eq 11's Munk moment exactly). So the
// boat holds a steady heading in a steady state, whatever the heading, wind angle and boom rate.
TEST(HeadingFlDesiredMoment, AtZeroErrorAndYawRateTheDeliveredMomentLeavesNoYawMoment) {
  const auto fl = paper_controller();
  ASSERT_EQ(testing::paper1_boat().params().Y_pdot, 0.0);
  for (double lambda_dot : {0.0, 0.2, -0.5}) {
    for (double psi_deg : {0.0, 3.0, 170.0, -95.0}) {
      w4::State s = sailing_state();
      s.psi = deg2rad(psi_deg);
      s.r = 0.0;
      const env::EnvSample e = sailing_env();
      const double R = fl.desired_moment(view_of(s, e), 0.0, lambda_dot);
      const auto f = plant_with_rudder_moment(s, e, R, lambda_dot);
      ASSERT_GT(std::abs(f.sail.F[3]) + std::abs(f.keel.F[3]), 10.0);  // not trivially zero
      EXPECT_NEAR(f.D[3], 0.0, 1e-9);
      // 1e-6 N m: bisection and the observation round trip, on moments of 1e2-1e3 N m
      EXPECT_NEAR(f.total()[3], 0.0, 1e-6) << "psi " << psi_deg << " lambda_dot " << lambda_dot;
    }
  }
}

// The proportional term is -K_p e1 exactly (the cancelling terms do not see e1); the derivative
// term is -K_d r up to how the cancelled sail and keel moments change with r through their
// inflow (eqs 26, 30), which at r = 0.04 rad/s is well under 1 % of K_d r.
TEST(HeadingFlDesiredMoment, AddsProportionalAndDerivativeTermsWithAppendixGains) {
  const auto fl = paper_controller();
  EXPECT_EQ(fl.gains().K_p, 3e5);  // Appendix A
  EXPECT_EQ(fl.gains().K_d, 1e6);
  const w4::State s0 = sailing_state();
  const auto view0 = view_of(s0, sailing_env());
  const double base = fl.desired_moment(view0, 0.0, 0.0);
  for (double e1 : {-0.3, -0.01, 0.02, 0.5}) {
    EXPECT_NEAR(fl.desired_moment(view0, e1, 0.0) - base, -3e5 * e1, 1e-6 * 3e5 * std::abs(e1));
  }
  for (double r : {-0.04, 0.04}) {
    w4::State s = s0;
    s.r = r;
    const double change = fl.desired_moment(view_of(s, sailing_env()), 0.1, 0.0) -
                          fl.desired_moment(view_of(s0, sailing_env()), 0.1, 0.0);
    RecordProperty("derivative_term_ratio_r" + std::to_string(r), std::to_string(change / (-1e6 * r)));
    EXPECT_NEAR(change, -1e6 * r, 0.01 * 1e6 * std::abs(r)) << r;
  }
}

// Eq 48's purpose: if the rudder delivers R_psi_d, the yaw row of eq 3 becomes
// -K_p e1 - K_d r - D_N, up to the design model's dropped added-mass terms (eq 10 vs eq 11).
TEST(HeadingFlDesiredMoment, LinearisesTheYawDynamicsOfThePlant) {
  const auto& P = testing::paper1_boat().params();
  const auto fl = paper_controller();
  w4::State s = sailing_state();
  s.r = 0.02;
  const env::EnvSample e = sailing_env();
  const auto view = view_of(s, e);
  // pick e1 so that the moment asked for is 1 kN m, well within the rudder's reach
  const double R0 = fl.desired_moment(view, 0.0, 0.0);
  const double e1 = (R0 - 1000.0) / fl.gains().K_p;
  const double R = fl.desired_moment(view, e1, 0.0);
  ASSERT_NEAR(R, 1000.0, 1e-6);
  const auto f = plant_with_rudder_moment(s, e, R, 0.0);
  const double yaw_total = f.total()[3];
  const double dropped = (P.X_udot - P.Y_vdot) * f.nu_r.x() * f.nu_r.y() - f.C_A_nu_r[3];
  const double expected = -fl.gains().K_p * e1 - fl.gains().K_d * s.r - f.D[3] + dropped;
  // Everything is the same model evaluated twice; 1e-6 N m is rounding of sums of ~1e4 N m.
  EXPECT_NEAR(yaw_total, expected, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// rudder_for_moment (eqs 49-51)

// What the rudder the controller asks for does on the plant, for moments within its reach:
// - no moment asked, the rudder meets its inflow head on (alpha = 0): no lift;
// - eq 51 is linear in R about that angle: sigma(R) + sigma(-R) = 2 sigma(0);
// - more moment to starboard (R up) lays the rudder further to starboard (sigma down);
// - the plant's rudder, with its real polar and drag, gives R to within what eq 50 leaves out
//   (the rudder's drag, the polar's departure from the 0-5 deg secant eq 49 linearises with),
//   where |alpha| < 5 deg: 10 % (measured at most 6.2 %).
TEST(HeadingFlRudderForMoment, DeliversTheAskedMomentThroughThePlantsRudder) {
  const auto& m = testing::paper1_boat();
  const auto& P = m.params();
  const auto fl = paper_controller();
  std::vector<w4::State> states;
  states.push_back(sailing_state());
  w4::State turning = sailing_state();
  turning.r = -0.05;
  turning.p = 0.08;
  states.push_back(turning);
  w4::State slow = sailing_state();
  slow.u = 0.8;
  slow.v = -0.1;
  states.push_back(slow);
  int checked = 0, within_reach = 0;
  double worst = 0.0;
  const env::EnvSample e = sailing_env();
  for (const auto& s0 : states) {
    const auto view = view_of(s0, e);
    const double sigma0 = fl.rudder_for_moment(view, 0.0);
    w4::State z = s0;
    z.sigma = sigma0;
    const auto zero = w4::rudder_load(m, z, w4::relative_velocity(z, e));
    EXPECT_NEAR(zero.alpha, 0.0, 1e-9) << "u " << s0.u;
    EXPECT_NEAR(zero.lift, 0.0, 1e-6) << "u " << s0.u;
    double previous = P.sigma_sat;
    for (double R : {-4000.0, -1500.0, -200.0, 0.0, 35.0, 800.0, 3000.0}) {
      const double sigma = fl.rudder_for_moment(view, R);
      EXPECT_LE(sigma, previous) << "u " << s0.u << " R " << R;
      previous = sigma;
      if (std::abs(sigma) >= P.sigma_sat - 1e-9) continue;  // beyond reach at this speed
      ++within_reach;
      const double mirror = fl.rudder_for_moment(view, -R);
      if (std::abs(mirror) < P.sigma_sat - 1e-9) {
        EXPECT_NEAR(sigma + mirror, 2.0 * sigma0, 1e-12) << "u " << s0.u << " R " << R;
      }
      w4::State s = s0;
      s.sigma = sigma;
      const auto load = w4::rudder_load(m, s, w4::relative_velocity(s, e));
      if (std::abs(load.alpha) < deg2rad(5.0) && std::abs(R) > 100.0) {
        ++checked;
        worst = std::max(worst, std::abs(load.F[3] - R) / std::abs(R));
        EXPECT_NEAR(load.F[3], R, 0.10 * std::abs(R)) << "u " << s0.u << " R " << R;
      }
    }
  }
  RecordProperty("worst_relative_moment_error", as_text(worst));
  EXPECT_GE(within_reach, 15);  // most of the cases are within reach: the test is not vacuous
  EXPECT_GE(checked, 6);        // and several in the linear range
}

TEST(HeadingFlRudderForMoment, NeverExceedsTheRudderLimit) {
  const auto& P = testing::paper1_boat().params();
  const auto fl = paper_controller();
  std::vector<w4::State> states;
  for (double u : {-2.0, -0.3, 0.0, 0.01, 0.5, 2.6, 6.0})
    for (double v : {-1.0, 0.0, 0.2, 1.5})
      for (double r : {-0.3, 0.0, 0.1}) {
        w4::State s = sailing_state();
        s.u = u;
        s.v = v;
        s.r = r;
        states.push_back(s);
      }
  for (const auto& s : states)
    for (double R : {-1e8, -3e5, -1e4, -50.0, 0.0, 1.0, 2e3, 1e5, 1e9}) {
      const double sigma = fl.rudder_for_moment(view_of(s, sailing_env()), R);
      ASSERT_TRUE(std::isfinite(sigma)) << "u " << s.u << " v " << s.v << " R " << R;
      EXPECT_LE(std::abs(sigma), P.sigma_sat) << "u " << s.u << " v " << s.v << " R " << R;
    }
}

TEST(HeadingFlRudderForMoment, WithNoFlowPastTheRudderGivesAFiniteSaturatedAnswer) {
  const auto& P = testing::paper1_boat().params();
  const auto fl = paper_controller();
  const env::EnvSample calm;  // no wind, no current, boat at rest: V_cr = 0
  const auto view = view_of(testing::rest_state(), calm);
  for (double R : {-1e5, -1.0, 1.0, 2e4}) {
    const double sigma = fl.rudder_for_moment(view, R);
    ASSERT_TRUE(std::isfinite(sigma));
    EXPECT_EQ(std::abs(sigma), P.sigma_sat) << R;
    // laid over toward the asked-for turn as it would act when moving ahead (positive turns
    // to port, i.e. gives negative yaw moment)
    EXPECT_EQ(core::sign(sigma), -core::sign(R)) << R;
  }
  EXPECT_TRUE(std::isfinite(fl.rudder_for_moment(view, 0.0)));
  EXPECT_LE(std::abs(fl.rudder_for_moment(view, 0.0)), P.sigma_sat);
}

// A moment beyond what the rudder can give must saturate the rudder on the side that turns the
// boat the asked-for way (the best the rudder can do), never lay it over the other way. (Guards
// the eq-51 wrap fixed in 314122e: wrapping the whole sum sent R = 1.05e5 N m here to +28.7 deg.)
TEST(HeadingFlRudderForMoment, BeyondItsReachSaturatesOnTheSideOfTheRequestedTurn) {
  const auto& P = testing::paper1_boat().params();
  const auto fl = paper_controller();
  w4::State s = sailing_state();
  const auto view = view_of(s, sailing_env());
  // Here the linearised rudder reaches at most about 1.2e4 N m at the limit (eq 50 at 35 deg).
  for (double R = 2e4; R < 2e6; R *= 1.1) {
    EXPECT_EQ(fl.rudder_for_moment(view, R), -P.sigma_sat) << "R = " << R;
    EXPECT_EQ(fl.rudder_for_moment(view, -R), P.sigma_sat) << "R = " << -R;
  }
}

// ---------------------------------------------------------------------------------------------
// Closed loop on the 4-DOF boat: a 20 deg heading step in steady wind.

constexpr double kSettleBandDeg = 1.0;
constexpr double kMaxOvershootDeg = 2.0;
// Settling time bound. After feedback linearisation the yaw loop is
// (I_zz - N_rdot) e1'' + K_d e1' + K_p e1 = 0 with I_zz - N_rdot = 10.9e3 kg m^2: poles at
// -0.30 and -91.5 1/s, so the response is overdamped with a dominant time constant
// K_d/K_p = 3.3 s, and a 20 deg step enters a 1 deg band after 3.3 s * ln(20) = 10 s. We allow
// twice that for what the linear picture leaves out: the rudder's saturation and 0.2 s lag in
// the first seconds, the hull's yaw damping that eq 48 does not cancel, and the boat's speed
// changing as it bears away or luffs.
// Measured (steady 5 m/s from 310 deg, dt = control dt = 0.01 s): 10.35 s to starboard (bearing
// away to 70 deg off the wind), 10.22 s to port (luffing to 30 deg off the wind, where the boat
// slows to about 1.6 m/s); overshoot 0.001 deg and none.
constexpr double kMaxSettlingS = 20.0;

constexpr double kSettleS = 60.0;  // time to reach steady sailing on heading 0 before the step
constexpr double kStepWindowS = 60.0;

env::Environment steady_wind(double from_deg) {
  env::NorsokWindParams w;
  w.U_m10 = 5.0;
  w.from_rad = deg2rad(from_deg);
  w.gusts = false;
  w.direction_noise = 0.0;
  return env::Environment(w, {}, kSettleS + kStepWindowS + 1.0,
                          w4::wind_heights(testing::paper1_boat()), 1);
}

sim::RunSettings step_settings(double t0, double duration) {
  sim::RunSettings rs;
  rs.t0_s = t0;
  rs.duration_s = duration;
  rs.dt_s = 0.01;
  rs.control_dt_s = 0.01;
  rs.record_dt_s = 0.01;
  return rs;
}

struct StepResponse {
  bool failed = true;
  double settling_s = kInf;       // after the step, last time outside the band
  double overshoot_deg = -kInf;   // largest excursion past the new heading, in its direction
  std::vector<boat::Observation> obs;
};

StepResponse analyse(const sim::RunResult<w4::State>& r, double target_deg, double t_step) {
  StepResponse out;
  out.failed = r.failed;
  out.settling_s = 0.0;
  const double dir = core::sign(target_deg);
  for (const auto& row : r.recording.rows) {
    out.obs.push_back(row.obs);
    const double err = rad2deg(core::wrap_pi(row.obs.heading_rad - deg2rad(target_deg)));
    if (std::abs(err) > kSettleBandDeg) out.settling_s = row.obs.t_s - t_step + 0.01;
    out.overshoot_deg = std::max(out.overshoot_deg, dir * err);
  }
  if (!r.recording.rows.empty()) {
    const auto& last = r.recording.rows.back().obs;
    // still outside the band at the end of the window: it never settled
    if (std::abs(rad2deg(core::wrap_pi(last.heading_rad - deg2rad(target_deg)))) > kSettleBandDeg)
      out.settling_s = kInf;
  }
  return out;
}

control::CourseControl heading_controller(double heading_deg) {
  control::CourseControlParams p;
  p.model = testing::paper1_boat().params();
  p.mode = control::CourseMode::kHeading;
  p.course_rad = deg2rad(heading_deg);
  return control::CourseControl(p);
}

// Settles on heading 0 with CourseControl(kHeading), then hands over to a controller with the
// new desired heading.
StepResponse course_control_step(double from_deg, double target_deg) {
  const auto& m = testing::paper1_boat();
  const auto env = steady_wind(from_deg);
  w4::State x0 = testing::rest_state();
  x0.u = 2.7;
  auto settle = heading_controller(0.0);
  const auto r0 = sim::simulate(m, x0, settle, env, step_settings(0.0, kSettleS));
  EXPECT_FALSE(r0.failed) << r0.failure;
  EXPECT_LT(std::abs(rad2deg(core::wrap_pi(r0.final_observation.heading_rad))), 0.1)
      << "not settled on heading 0 before the step";
  auto step = heading_controller(target_deg);
  const auto r1 = sim::simulate(m, r0.final_state, step, env, step_settings(kSettleS, kStepWindowS));
  return analyse(r1, target_deg, kSettleS);
}

void expect_good_step(const StepResponse& s, double target_deg) {
  ASSERT_FALSE(s.failed);
  EXPECT_TRUE(std::isfinite(s.settling_s)) << "never settled within " << kSettleBandDeg
                                           << " deg of " << target_deg << " deg";
  EXPECT_LT(s.settling_s, kMaxSettlingS);
  EXPECT_LE(s.overshoot_deg, kMaxOvershootDeg);
  EXPECT_LT(std::abs(rad2deg(core::wrap_pi(s.obs.back().heading_rad - deg2rad(target_deg)))),
            kSettleBandDeg);
  EXPECT_GT(s.obs.back().speed_over_ground_mps, 1.0);  // still sailing, not stalled head to wind
}

TEST(HeadingFlClosedLoop, StarboardStepOf20DegSettlesWithinOneDegWithoutOvershoot) {
  const StepResponse s = course_control_step(310.0, 20.0);
  RecordProperty("settling_time_s", as_text(s.settling_s));
  RecordProperty("overshoot_deg", as_text(s.overshoot_deg));
  expect_good_step(s, 20.0);
}

TEST(HeadingFlClosedLoop, PortStepOf20DegSettlesWithinOneDegWithoutOvershoot) {
  const StepResponse s = course_control_step(310.0, -20.0);
  RecordProperty("settling_time_s", as_text(s.settling_s));
  RecordProperty("overshoot_deg", as_text(s.overshoot_deg));
  expect_good_step(s, -20.0);
}

// Mirror symmetry of the whole loop (boat, sail polar, trim law, controller): a step to port in
// the mirrored wind (from 50 deg instead of 310 deg) is the mirror image of the step to
// starboard.
TEST(HeadingFlClosedLoop, PortStepInMirroredWindMirrorsTheStarboardStep) {
  const StepResponse stbd = course_control_step(310.0, 20.0);
  const StepResponse port = course_control_step(50.0, -20.0);
  ASSERT_FALSE(stbd.failed);
  ASSERT_FALSE(port.failed);
  ASSERT_EQ(stbd.obs.size(), port.obs.size());
  double worst_heading = 0.0, worst_east = 0.0, worst_north = 0.0, worst_roll = 0.0;
  for (std::size_t i = 0; i < stbd.obs.size(); ++i) {
    const auto &a = stbd.obs[i], &b = port.obs[i];
    worst_heading = std::max(worst_heading, std::abs(core::wrap_pi(a.heading_rad + b.heading_rad)));
    worst_roll = std::max(worst_roll, std::abs(a.roll_rad + b.roll_rad));
    worst_east = std::max(worst_east, std::abs(a.east_m + b.east_m));
    worst_north = std::max(worst_north, std::abs(a.north_m - b.north_m));
  }
  RecordProperty("mirror_heading_residual_rad", as_text(worst_heading));
  RecordProperty("mirror_east_residual_m", as_text(worst_east));
  // Mirrored inputs give mirrored doubles up to rounding (sin/atan2 are odd, but wrap_2pi of a
  // heading just below 360 deg is not exact); measured 9e-16 rad and 6e-14 m over 6000 steps of
  // a damped loop. 1e-9 rad / 1e-7 m leave room for other compilers while catching any real
  // asymmetry (a sign slip would show as degrees and metres).
  EXPECT_LT(worst_heading, 1e-9);
  EXPECT_LT(worst_roll, 1e-9);
  EXPECT_LT(worst_east, 1e-7);
  EXPECT_LT(worst_north, 1e-7);
  // and the turn does go the asked-for way
  EXPECT_GT(rad2deg(core::wrap_pi(stbd.obs.back().heading_rad)), 0.5);
}

}  // namespace
}  // namespace leeway
