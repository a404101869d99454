#include "leeway/boat/wille4dof.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/control/open_loop.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/core/state_vector.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/simulate.hpp"
#include "test_boat.hpp"

namespace leeway {
namespace {

using boat::wille4dof::State;
using core::deg2rad;
using core::kPi;
using core::Vec2;
using testing::paper1_boat;

env::Environment calm(double duration = 100.0, double current_speed = 0.0, double current_to = 0.0) {
  env::NorsokWindParams w;
  w.U_m10 = 0.0;
  w.gusts = false;
  return env::Environment(w, {current_speed, current_to}, duration,
                          boat::wille4dof::wind_heights(paper1_boat()), 1);
}

env::Environment steady_wind(double U, double from_rad, double duration, bool gusts = false) {
  env::NorsokWindParams w;
  w.U_m10 = U;
  w.from_rad = from_rad;
  w.gusts = gusts;
  return env::Environment(w, {}, duration, boat::wille4dof::wind_heights(paper1_boat()), 7);
}

TEST(Wille4Dof, AtRestInCalmTheDerivativeIsExactlyZero) {
  const auto& m = paper1_boat();
  const env::EnvSample e{};
  const State d = boat::wille4dof::deriv(m, testing::rest_state(), {}, e);
  for (double x : core::to_array(d)) EXPECT_EQ(x, 0.0);
}

TEST(Wille4Dof, AtRestInCalmStaysExactlyAtRestForAHundredSeconds) {
  const auto& m = paper1_boat();
  const auto env = calm();
  control::OpenLoop ctl({0.0, 0.0});
  sim::RunSettings rs;
  rs.duration_s = 100.0;
  const auto r = sim::simulate(m, testing::rest_state(), ctl, env, rs);
  ASSERT_FALSE(r.failed) << r.failure;
  for (double x : core::to_array(r.final_state)) EXPECT_EQ(x, 0.0);
}

// Roll released from 10 deg in calm water: period 2 pi sqrt((I_xx - K_pdot) / (rho g nabla GM_t))
// (2.86 s for the preset). Sway, yaw and the keel's quadratic drag couple in weakly, and
// sin(phi) cos(phi) softens the spring by under 1 % at 10 deg, so the period is held to 3 %.
TEST(Wille4Dof, RollReleasedFromTenDegreesOscillatesAtTheNaturalPeriodAndDecays) {
  const auto& m = paper1_boat();
  const auto& P = m.params();
  const double stiffness = P.rho_w * P.g * m.displacement() * P.GM_t;
  const double period = 2.0 * kPi * std::sqrt((P.I_xx - P.K_pdot) / stiffness);
  EXPECT_NEAR(period, 2.86, 0.01);

  State x = testing::rest_state();
  x.phi = deg2rad(10.0);
  const auto env = calm(60.0);
  control::OpenLoop ctl({0.0, 0.0});
  sim::RunSettings rs;
  rs.duration_s = 30.0;
  rs.dt_s = 0.005;
  rs.record_dt_s = 0.005;
  const auto r = sim::simulate(m, x, ctl, env, rs);
  ASSERT_FALSE(r.failed) << r.failure;

  std::vector<double> upward_crossings, peaks;
  const auto& rows = r.recording.rows;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
    const double a = rows[i - 1].obs.roll_rad, b = rows[i].obs.roll_rad, c = rows[i + 1].obs.roll_rad;
    if (a < 0.0 && b >= 0.0) upward_crossings.push_back(rows[i - 1].obs.t_s + (rows[i].obs.t_s - rows[i - 1].obs.t_s) * (-a) / (b - a));
    if (b > a && b >= c && b > 0.0) peaks.push_back(b);
  }
  ASSERT_GE(upward_crossings.size(), 5u);
  const double measured = (upward_crossings.back() - upward_crossings.front()) /
                          static_cast<double>(upward_crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.03 * period);
  ASSERT_GE(peaks.size(), 4u);
  for (std::size_t i = 1; i < peaks.size(); ++i) EXPECT_LT(peaks[i], peaks[i - 1]);
  EXPECT_LT(peaks.back(), 0.9 * deg2rad(10.0));
}

// Every foil's roll and yaw moments equal r x F with the centres of effort of NOTES.md:
// sail at (-(l1 + l2 cos lambda), -l2 sin lambda, -h1), keel at (-l3, 0, h2), rudder at (-l4, 0, h3).
// Forces are rebuilt from lift (perpendicular to the inflow) and drag (along it).
TEST(Wille4Dof, FoilMomentsAreRCrossFFromTheCentresOfEffort) {
  const auto& m = paper1_boat();
  const auto& P = m.params();
  const env::EnvSample e{core::polar_toward(6.0, deg2rad(130.0)), core::polar_toward(0.3, deg2rad(40.0))};
  const std::vector<State> states = {
      {0, 0, deg2rad(8), deg2rad(5), 2.5, 0.15, 0.05, 0.03, deg2rad(4), deg2rad(-20)},
      {0, 0, deg2rad(-12), deg2rad(200), 1.2, -0.3, -0.1, -0.08, deg2rad(-20), deg2rad(60)},
      {0, 0, deg2rad(3), deg2rad(-90), -0.5, 0.4, 0.2, 0.1, deg2rad(30), deg2rad(-100)},
  };
  for (const State& s : states) {
    const auto f = boat::wille4dof::forces(m, s, {s.sigma, s.lambda + 0.1}, e);
    struct Case {
      const boat::wille4dof::FoilLoad& load;
      double x, y, z, lift_sign;  // lift_sign: sail lift is (-sin b, cos b), keel/rudder (sin b, -cos b)
    };
    const Case cases[] = {
        {f.sail, -(P.l1 + P.l2 * std::cos(s.lambda)), -P.l2 * std::sin(s.lambda), -P.h1, 1.0},
        {f.keel, -P.l3, 0.0, P.h2, -1.0},
        {f.rudder, -P.l4, 0.0, P.h3, -1.0},
    };
    for (const auto& c : cases) {
      const double Fx = c.load.drag * std::cos(c.load.beta) - c.lift_sign * c.load.lift * std::sin(c.load.beta);
      const double Fy = c.load.drag * std::sin(c.load.beta) + c.lift_sign * c.load.lift * std::cos(c.load.beta);
      const double scale = 1e-9 * (1.0 + std::abs(c.load.lift) + std::abs(c.load.drag)) * 10.0;
      EXPECT_NEAR(c.load.F[0], Fx, scale);
      EXPECT_NEAR(c.load.F[1], Fy, scale);
      EXPECT_NEAR(c.load.F[2], c.y * 0.0 - c.z * Fy, scale);  // K = y Fz - z Fy, Fz = 0
      EXPECT_NEAR(c.load.F[3], c.x * Fy - c.y * Fx, scale);  // N = x Fy - y Fx
    }
  }
}

// Lift acts perpendicular to the inflow and drag along it, so drag always does negative work on
// the relative flow: F . V_f = drag |V_f| for every foil.
TEST(Wille4Dof, DragIsAlongTheInflowAndLiftPerpendicular) {
  const auto& m = paper1_boat();
  const env::EnvSample e{core::polar_toward(5.0, deg2rad(130.0)), {0.0, 0.0}};
  const State s{0, 0, deg2rad(5), 0.0, 2.7, 0.12, 0.0, 0.0, deg2rad(2), deg2rad(-15)};
  const auto f = boat::wille4dof::forces(m, s, {s.sigma, s.lambda}, e);
  for (const auto* load : {&f.sail, &f.keel, &f.rudder}) {
    const Vec2 dir{std::cos(load->beta), std::sin(load->beta)};
    EXPECT_NEAR(load->F[0] * dir.x() + load->F[1] * dir.y(), load->drag, 1e-9 * (1 + std::abs(load->drag)));
  }
}

// Sailing close hauled with wind from port: the sail drives forward and pushes to starboard
// (leeward), the boat heels to starboard, and the keel, meeting water from slightly to
// starboard, lifts to port.
TEST(Wille4Dof, CloseHauledSignsMatchFigureOne) {
  const auto& m = paper1_boat();
  const env::EnvSample e{core::polar_toward(5.0, deg2rad(130.0)), {0.0, 0.0}};
  const State s{0, 0, deg2rad(5), 0.0, 2.7, 0.12, 0.0, 0.0, 0.0, deg2rad(-10)};
  const auto f = boat::wille4dof::forces(m, s, {0.0, s.lambda}, e);
  EXPECT_GT(f.sail.F[0], 0.0);  // drive
  EXPECT_GT(f.sail.F[1], 0.0);  // to leeward (starboard)
  EXPECT_GT(f.sail.F[2], 0.0);  // heels to starboard
  EXPECT_LT(f.keel.F[1], 0.0);  // keel resists leeway
  EXPECT_LT(f.keel.F[0], 0.0);  // keel drag
  EXPECT_GT(f.g[2], 0.0);       // restoring opposes a starboard heel (on the left side of eq 3)
}

// Positive rudder turns the boat to port (negative yaw moment) when sailing ahead.
TEST(Wille4Dof, PositiveRudderGivesANegativeYawMoment) {
  const auto& m = paper1_boat();
  State s = testing::rest_state();
  s.u = 2.5;
  s.sigma = deg2rad(10);
  const auto f = boat::wille4dof::forces(m, s, {s.sigma, 0.0}, env::EnvSample{});
  EXPECT_LT(f.rudder.F[3], 0.0);
}

// Mirroring the world about the boat's initial axis (east -> -east) with rudder and sail negated
// must mirror the whole trajectory. Gusts are a scalar speed, so they mirror too.
TEST(Wille4Dof, MirrorSymmetryOfTheTrajectory) {
  const auto& m = paper1_boat();
  const double duration = 60.0;
  const auto env_a = steady_wind(5.0, deg2rad(310.0), duration, true);
  const auto env_b = steady_wind(5.0, deg2rad(50.0), duration, true);  // 310 mirrored: -310 = 50
  const State a0{0, 0, deg2rad(2), 0.0, 2.0, 0.1, 0.01, 0.02, deg2rad(3), deg2rad(-15)};
  const State b0{0, 0, -a0.phi, 0.0, a0.u, -a0.v, -a0.p, -a0.r, -a0.sigma, -a0.lambda};
  control::OpenLoop ctl_a({deg2rad(1.5), deg2rad(-12)});
  control::OpenLoop ctl_b({deg2rad(-1.5), deg2rad(12)});
  sim::RunSettings rs;
  rs.duration_s = duration;
  const auto ra = sim::simulate(m, a0, ctl_a, env_a, rs);
  const auto rb = sim::simulate(m, b0, ctl_b, env_b, rs);
  ASSERT_FALSE(ra.failed || rb.failed);
  const State& a = ra.final_state;
  const State& b = rb.final_state;
  EXPECT_GT(std::hypot(a.x, a.y), 50.0);  // it did sail somewhere
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, -b.y, 1e-9);
  EXPECT_NEAR(a.phi, -b.phi, 1e-9);
  EXPECT_NEAR(a.psi, -b.psi, 1e-9);
  EXPECT_NEAR(a.u, b.u, 1e-9);
  EXPECT_NEAR(a.v, -b.v, 1e-9);
  EXPECT_NEAR(a.p, -b.p, 1e-9);
  EXPECT_NEAR(a.r, -b.r, 1e-9);
  EXPECT_NEAR(a.lambda, -b.lambda, 1e-9);
}

// The preset without windage: in calm air a drifting boat still meets the air at its own speed,
// and the sail's drag would slow and turn it. Taking the sail away isolates the hydrodynamics.
const boat::wille4dof::Model& boat_without_sail() {
  static const boat::wille4dof::Model model([] {
    auto p = paper1_boat().params();
    p.A_s = 0.0;
    return p;
  }());
  return model;
}

// A boat moving with the water (nu_r = 0) in calm air feels no force and drifts with the current.
TEST(Wille4Dof, ABoatAtRestInTheWaterDriftsExactlyWithTheCurrent) {
  const auto& m = boat_without_sail();
  const double speed = 0.5, toward = deg2rad(70.0), heading = deg2rad(20.0);
  const auto env = calm(100.0, speed, toward);
  const Vec2 nu = core::earth_to_body(heading, 0.0, env.current_n());
  const State x0{0, 0, 0, heading, nu.x(), nu.y(), 0, 0, 0, 0};
  control::OpenLoop ctl({0.0, 0.0});
  sim::RunSettings rs;
  rs.duration_s = 100.0;
  const auto r = sim::simulate(m, x0, ctl, env, rs);
  ASSERT_FALSE(r.failed);
  EXPECT_NEAR(r.final_state.x, 100.0 * speed * std::cos(toward), 1e-9);
  EXPECT_NEAR(r.final_state.y, 100.0 * speed * std::sin(toward), 1e-9);
  EXPECT_NEAR(r.final_state.psi, heading, 1e-12);
}

// Slow drifts in a current: 0.05 s steps and control, a row a second.
sim::RunSettings drift_settings(double duration_s) {
  sim::RunSettings rs;
  rs.duration_s = duration_s;
  rs.dt_s = 0.05;
  rs.control_dt_s = 0.05;
  rs.record_dt_s = 1.0;
  return rs;
}

// Released at rest over the ground, the boat is carried up to the current's velocity. Surge is
// the slowest mode: (m - X_udot) / d_l11 = 176 s at low speed, so 1500 s leaves under 0.1 %.
TEST(Wille4Dof, ABoatAtRestOverGroundIsCarriedToTheCurrentsVelocity) {
  const auto& m = boat_without_sail();
  const double speed = 0.5, toward = deg2rad(70.0);
  const auto env = calm(1500.0, speed, toward);
  control::OpenLoop ctl({0.0, 0.0});
  const sim::RunSettings rs = drift_settings(1500.0);
  const auto r = sim::simulate(m, testing::rest_state(), ctl, env, rs);
  ASSERT_FALSE(r.failed);
  EXPECT_NEAR(r.final_observation.speed_over_ground_mps, speed, 0.01 * speed);
  EXPECT_NEAR(core::wrap_pi(r.final_observation.course_rad - toward), 0.0, deg2rad(1.0));
}

// With its sail, the drifting boat meets the air at the current's speed: windage holds it back,
// so it drifts downstream but slower than the water.
TEST(Wille4Dof, WindageMakesADriftingBoatLagTheCurrent) {
  const auto& m = paper1_boat();
  const double speed = 0.5, toward = deg2rad(70.0);
  const auto env = calm(600.0, speed, toward);
  const Vec2 nu = core::earth_to_body(0.0, 0.0, env.current_n());
  control::OpenLoop ctl({0.0, 0.0});
  const sim::RunSettings rs = drift_settings(600.0);
  const auto r = sim::simulate(m, State{0, 0, 0, 0, nu.x(), nu.y(), 0, 0, 0, 0}, ctl, env, rs);
  ASSERT_FALSE(r.failed);
  EXPECT_LT(r.final_observation.speed_over_ground_mps, speed);
  EXPECT_GT(r.final_observation.speed_over_ground_mps, 0.5 * speed);
}

// The heeled boat's sail sees less wind: eq 42 takes the wind at h1 cos(phi).
TEST(Wille4Dof, WindHeightFollowsRoll) {
  const auto& m = paper1_boat();
  State s = testing::rest_state();
  s.phi = deg2rad(30);
  EXPECT_NEAR(boat::wille4dof::wind_height(m, s), m.params().h1 * std::cos(deg2rad(30)), 1e-12);
}

TEST(Wille4Dof, CapsizeIsReported) {
  const auto& m = paper1_boat();
  State s = testing::rest_state();
  EXPECT_TRUE(boat::wille4dof::check(m, s).empty());
  s.phi = m.params().capsize_roll + 0.01;
  EXPECT_NE(boat::wille4dof::check(m, s).find("capsized"), std::string::npos);
}

TEST(Wille4Dof, OutOfRangeParameterIsRejectedWithItsName) {
  auto p = paper1_boat().params();
  p.m = -5.0;
  try {
    boat::wille4dof::Model bad(p);
    FAIL() << "negative mass accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m = -5"), std::string::npos) << e.what();
  }
}

// The mass matrix keeps the off-diagonal terms the paper drops only for controller design.
TEST(Wille4Dof, MassMatrixIsTheFullRigidBodyPlusAddedMass) {
  const auto& m = paper1_boat();
  const auto& P = m.params();
  const auto& M = m.mass();
  EXPECT_DOUBLE_EQ(M(0, 0), P.m - P.X_udot);
  EXPECT_DOUBLE_EQ(M(1, 3), -P.Y_rdot);
  EXPECT_DOUBLE_EQ(M(3, 1), -P.Y_rdot);
  EXPECT_DOUBLE_EQ(M(2, 3), -P.I_xz - P.K_rdot);
  EXPECT_DOUBLE_EQ(M(3, 3), P.I_zz - P.N_rdot);
  EXPECT_TRUE((M * m.mass_inverse()).isApprox(core::Mat4::Identity(), 1e-12));
}

// The Munk moment of C_A by hand: at u_r = 2 m/s, v_r = 0.3 m/s, no rotation, the yaw row of
// -C_A(nu_r) nu_r is (Y_vdot - X_udot) u_r v_r = (-1200 + 160) 2 0.3 = -624 N m. Negative: the
// boat, sliding to starboard of its heading, turns its bow to port, away from its velocity, so
// that the drift angle grows (the Munk moment destabilises); surge and sway rows vanish without r.
TEST(Wille4Dof, AddedMassCoriolisGivesTheMunkMomentByHand) {
  const auto& P = paper1_boat().params();
  ASSERT_EQ(P.Y_vdot, -1.2e3);
  ASSERT_EQ(P.X_udot, -160.0);
  const auto CA = boat::wille4dof::added_mass_coriolis(P, {2.0, 0.3}, 0.0, 0.0);
  EXPECT_NEAR(-CA[3], -624.0, 1e-9);
  EXPECT_EQ(CA[0], 0.0);
  EXPECT_EQ(CA[1], 0.0);
  EXPECT_EQ(CA[2], 0.0);
}

// ---------------------------------------------------------------------------------------------
// Energy

// Random states for the energy properties: heeled either way, any heading, turning and rolling,
// drifting either way, rudder and boom anywhere in their range; u in [u_min, 4] m/s.
std::vector<State> random_states(unsigned seed, int n, double u_min) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0), W(0.0, 1.0);
  std::vector<State> out;
  for (int i = 0; i < n; ++i)
    out.push_back({5 * U(rng), 5 * U(rng), 0.5 * U(rng), kPi * U(rng), u_min + (4.0 - u_min) * W(rng),
                   0.6 * U(rng), 0.3 * U(rng), 0.3 * U(rng), 0.6 * U(rng), 1.5 * U(rng)});
  return out;
}

// The Coriolis and centripetal terms only turn the velocity, never change the kinetic energy:
// nu . C_RB(nu) nu = 0 (eq 9, with nu over ground) and nu_r . C_A(nu_r) nu_r = 0 (eq 10, with
// nu_r = (u_r, v_r, p, r) through the water), for every state, in a current as well. Both are
// skew-symmetric forms; a sign slip or a missing term in either would leave a residue of the
// order of the terms themselves. 1e-12 of |nu| |C nu| is rounding.
TEST(Wille4Dof, CoriolisTermsDoNoWork) {
  const auto& m = paper1_boat();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int nonzero = 0;
  for (const State& s : random_states(21, 2000, -2.0)) {
    const env::EnvSample e{core::polar_toward(8.0 * (1 + U(rng)), kPi * U(rng)),
                           core::polar_toward(0.5 * (1 + U(rng)), kPi * U(rng))};
    const auto f = boat::wille4dof::forces(m, s, {s.sigma, s.lambda}, e);
    const core::Vec4 nu{s.u, s.v, s.p, s.r};
    const core::Vec4 nu_r{f.nu_r.x(), f.nu_r.y(), s.p, s.r};
    EXPECT_NEAR(nu.dot(f.C_RB_nu), 0.0, 1e-12 * nu.norm() * f.C_RB_nu.norm());
    EXPECT_NEAR(nu_r.dot(f.C_A_nu_r), 0.0, 1e-12 * nu_r.norm() * f.C_A_nu_r.norm());
    if (f.C_A_nu_r.norm() > 10.0 && f.C_RB_nu.norm() > 10.0) ++nonzero;
  }
  EXPECT_GT(nonzero, 1000);  // the terms themselves were not zero
}

// Hull damping (eqs 12-19) takes energy out of the motion through the water: nu_r . D(nu_r) >= 0
// when sailing ahead (u_r >= 0; astern eq 19's lift damping B_L p u_r changes sign, as a lift
// term does). Linear damping, the ITTC friction |u| u, and the cross flow, whose power is the
// integral of |v + x r|^3, are each >= 0.
TEST(Wille4Dof, HullDampingDissipatesWhenSailingAhead) {
  const auto& m = paper1_boat();
  for (const State& s : random_states(22, 2000, 0.0)) {
    const core::Vec2 nu_r{s.u, s.v};
    const core::Vec4 D = boat::wille4dof::hull_damping(m, nu_r, s.p, s.r);
    EXPECT_GE(core::Vec4(s.u, s.v, s.p, s.r).dot(D), 0.0) << s.u << " " << s.v << " " << s.p << " " << s.r;
  }
}

// Each foil's force acts at its centre of effort, and its inflow (eqs 26, 30, 34) is the flow
// that point meets. So in still water and calm air, with the boom held (the sail's inflow then
// has no boom-rate part), the generalised force does the work of its drag alone: lift is
// perpendicular to the point's velocity, and nu . F = -D |V|. This ties the lever arms of the
// inflow (eqs 26, 30, 34) to those of the moments (eqs 29, 33, 36). In a current the keel and
// rudder do the same work on the motion through the water, nu_r . F.
TEST(Wille4Dof, FoilsDoTheWorkOfTheirDragOnly) {
  const auto& m = paper1_boat();
  const env::EnvSample still{};
  const env::EnvSample current{{0.0, 0.0}, core::polar_toward(0.4, deg2rad(75.0))};
  int lifting = 0;
  for (const State& s : random_states(23, 2000, -2.0)) {
    const core::Vec4 nu{s.u, s.v, s.p, s.r};
    const auto f = boat::wille4dof::forces(m, s, {s.sigma, s.lambda}, still);
    ASSERT_EQ(f.lambda_dot, 0.0);
    for (const auto* load : {&f.sail, &f.keel, &f.rudder}) {
      const double scale = std::hypot(load->lift, load->drag) * load->V;
      EXPECT_NEAR(nu.dot(load->F), -load->drag * load->V, 1e-9 * scale + 1e-12);
      if (std::abs(load->lift) > 10.0 * std::abs(load->drag)) ++lifting;
    }
    const auto g = boat::wille4dof::forces(m, s, {s.sigma, s.lambda}, current);
    const core::Vec4 nu_r{g.nu_r.x(), g.nu_r.y(), s.p, s.r};
    for (const auto* load : {&g.keel, &g.rudder}) {
      const double scale = std::hypot(load->lift, load->drag) * load->V;
      EXPECT_NEAR(nu_r.dot(load->F), -load->drag * load->V, 1e-9 * scale + 1e-12);
    }
  }
  EXPECT_GT(lifting, 500);  // many cases where lift dominates: it would show if it did work
}

// The boat's mechanical energy, kinetic with the full mass matrix (eqs 7-8) and potential of
// eq 20's restoring moment: E = nu^T M nu / 2 + rho g nabla GM_t sin^2(phi) / 2.
double energy(const boat::wille4dof::Model& m, double u, double v, double p, double r, double phi) {
  const auto& P = m.params();
  const core::Vec4 nu{u, v, p, r};
  return 0.5 * nu.dot(m.mass() * nu) +
         0.5 * P.rho_w * P.g * m.displacement() * P.GM_t * std::sin(phi) * std::sin(phi);
}

// In calm, still water with the boom held, nothing puts energy in: the Coriolis terms do no
// work, restoring only exchanges kinetic and potential energy, the foils do the work of their
// drag and the hull damps. So dE/dt = nu . (M nu_dot) + rho g nabla GM_t sin(phi) cos(phi) p <= 0
// at every state sailing ahead.
TEST(Wille4Dof, InCalmStillWaterTheEnergyCanOnlyFall) {
  const auto& m = paper1_boat();
  for (const State& s : random_states(24, 2000, 0.0)) {
    const State d = boat::wille4dof::deriv(m, s, {s.sigma, s.lambda}, env::EnvSample{});
    const core::Vec4 nu{s.u, s.v, s.p, s.r}, nu_dot{d.u, d.v, d.p, d.r};
    const auto& P = m.params();
    const double dE = nu.dot(m.mass() * nu_dot) +
                      P.rho_w * P.g * m.displacement() * P.GM_t * std::sin(s.phi) * std::cos(s.phi) * s.p;
    EXPECT_LE(dE, 1e-9 * (1.0 + energy(m, s.u, s.v, s.p, s.r, s.phi)));
  }
}

// The same over a whole motion: released heeled 15 deg, moving ahead, sliding and turning in calm
// water with rudder and boom held, the energy falls at every 0.01 s RK4 step and the boat comes
// nearly to rest. (RK4's own error, of order 1e-10 of E per step, is far below the dissipation
// in a step.)
TEST(Wille4Dof, ReleasedInCalmWaterItsEnergyFallsAtEveryStep) {
  const auto& m = paper1_boat();
  State x{0, 0, deg2rad(15.0), 0.3, 2.5, 0.3, 0.1, 0.05, deg2rad(5.0), deg2rad(30.0)};
  const boat::Command hold{x.sigma, x.lambda};
  const auto f = [&](double, const State& s) { return boat::wille4dof::deriv(m, s, hold, env::EnvSample{}); };
  const auto E = [&](const State& s) { return energy(m, s.u, s.v, s.p, s.r, s.phi); };
  const double E0 = E(x);
  double last = E0;
  int rises = 0;
  for (int k = 0; k < 12000; ++k) {  // 120 s
    x = sim::rk4_step(f, 0.01 * k, x, 0.01);
    if (E(x) > last) ++rises;
    last = E(x);
  }
  EXPECT_EQ(rises, 0);
  EXPECT_LT(last, 0.05 * E0);
  RecordProperty("energy_left_after_120_s", std::to_string(last / E0));
}

}  // namespace
}  // namespace leeway

namespace leeway {
namespace {
// A state far beyond any capsize or sailing speed is reported as divergence, not as a capsize.
TEST(Wille4DofCheck, DivergenceIsNamedAsSuch) {
  const auto& m = testing::paper1_boat();
  boat::wille4dof::State s = testing::rest_state();
  s.u = 1e4;
  EXPECT_NE(boat::wille4dof::check(m, s).find("diverged"), std::string::npos);
  s = testing::rest_state();
  s.phi = 4.0;  // more than pi
  EXPECT_NE(boat::wille4dof::check(m, s).find("diverged"), std::string::npos);
}
}  // namespace
}  // namespace leeway

namespace leeway {
namespace {

// The derivative the simulation integrates samples the environment itself, at h1 cos(phi)
// (eq 42): it is the derivative at that sample, bit for bit, in gusts, a wandering direction
// and a current, heeled to either side.
TEST(Wille4dof, DerivInTheEnvironmentSamplesAtTheSailHeight) {
  const auto& m = paper1_boat();
  env::NorsokWindParams w;
  w.U_m10 = 8.0;
  w.from_rad = deg2rad(300.0);
  w.direction_noise = deg2rad(1.0);
  const env::Environment env(w, {0.4, deg2rad(70.0)}, 50.0, boat::wille4dof::wind_heights(m), 3);
  for (double phi : {-0.4, 0.0, 0.25}) {
    const State s{1.0, -2.0, phi, 0.7, 2.4, -0.1, 0.05, 0.02, 0.03, -0.3};
    for (double t : {0.0, 3.217, 41.5}) {
      const auto want = boat::wille4dof::deriv(m, s, {0.03, -0.3},
                                               env.sample(t, boat::wille4dof::wind_height(m, s)));
      const auto got = boat::wille4dof::deriv(m, s, {0.03, -0.3}, env, t);
      EXPECT_EQ(core::to_array(got), core::to_array(want)) << phi << " " << t;
    }
  }
}

}  // namespace
}  // namespace leeway
