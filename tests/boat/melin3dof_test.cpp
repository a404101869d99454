#include "leeway/boat/melin3dof.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/control/open_loop.hpp"
#include "leeway/control/position_keeping.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

namespace m3 = boat::melin3dof;
using core::deg2rad;
using core::kPi;

const m3::Model& viel_boat() {
  static const m3::Model model(io::load_boat_preset("viel2018", "melin3dof").get<m3::Params>());
  return model;
}

// A uniform wind of `speed` blowing TOWARD `toward` (paper 2's psi_tw), no current.
env::EnvSample wind_toward(double speed, double toward) {
  env::EnvSample e;
  e.wind_n = core::polar_toward(speed, toward);
  return e;
}

env::Environment scripted(const env::ScriptedWindParams& w, double duration,
                          const env::CurrentParams& current = {}) {
  return env::Environment(w, current, duration, {viel_boat().params().wind_height_m}, 1);
}

// A number for RecordProperty, readable at any magnitude.
std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

sim::RunSettings settings(double duration, double dt = 0.01) {
  sim::RunSettings s;
  s.duration_s = duration;
  s.dt_s = dt;
  s.control_dt_s = dt;
  s.record_dt_s = 0.1;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Parameters: Table 1 as loaded, and the edge check

TEST(Melin3Dof, PresetIsTable1) {
  const auto& P = viel_boat().params();
  EXPECT_DOUBLE_EQ(P.p1, 0.03);
  EXPECT_DOUBLE_EQ(P.p2, 40.0);
  EXPECT_DOUBLE_EQ(P.p3, 6000.0);
  EXPECT_DOUBLE_EQ(P.p4, 200.0);
  EXPECT_DOUBLE_EQ(P.p5, 1500.0);
  EXPECT_DOUBLE_EQ(P.p6, 0.5);
  EXPECT_DOUBLE_EQ(P.p7, 0.5);
  EXPECT_DOUBLE_EQ(P.p8, 2.0);
  EXPECT_DOUBLE_EQ(P.p9, 300.0);
  EXPECT_DOUBLE_EQ(P.p10, 400.0);
  EXPECT_DOUBLE_EQ(P.p11, 0.2);
  EXPECT_NEAR(P.rudder_max, kPi / 4, 1e-12);
  EXPECT_NEAR(P.sail_max, kPi / 2, 1e-12);
}

TEST(Melin3Dof, RejectsParametersOutOfRange) {
  auto P = viel_boat().params();
  P.p9 = 0.0;  // a massless boat
  EXPECT_THROW(m3::Model{P}, core::InputError);
  P = viel_boat().params();
  P.rudder_max = deg2rad(120.0);
  EXPECT_THROW(m3::Model{P}, core::InputError);
  P = viel_boat().params();
  P.p2 = std::nan("");
  EXPECT_THROW(m3::Model{P}, core::InputError);
}

// ---------------------------------------------------------------------------------------------
// Equilibrium

// At rest in calm air nothing acts: every force of eqs 4-9 carries a factor v, u, omega or a_aw,
// so the derivative is exactly zero whatever the rudder and sheet, and a 100 s run (open loop and
// under the position keeper, which moves the rudder and sail) leaves the state bit for bit.
TEST(Melin3Dof, AtRestInCalmAirStaysExactlyAtRest) {
  const auto& m = viel_boat();
  for (double heading : {0.0, 1.1, -2.7}) {
    const m3::State s{12.0, -7.0, heading, 0.0, 0.0, 0.0};
    for (const boat::Command c : {boat::Command{0.0, 0.0}, boat::Command{0.4, 1.2}, boat::Command{-2.0, -0.3}}) {
      const m3::StateDot d = m3::deriv(m, s, c, env::EnvSample{});
      EXPECT_EQ(d.x, 0.0);
      EXPECT_EQ(d.y, 0.0);
      EXPECT_EQ(d.theta, 0.0);
      EXPECT_EQ(d.v, 0.0);
      EXPECT_EQ(d.u, 0.0);
      EXPECT_EQ(d.omega, 0.0);
    }
  }
  env::ScriptedWindParams calm;
  calm.speed_mean = 0.0;
  const auto env = scripted(calm, 100.0);
  const m3::State x0{12.0, -7.0, 1.1, 0.0, 0.0, 0.0};
  control::OpenLoop open({0.4, 1.2});
  const auto r1 = sim::simulate(m, x0, open, env, settings(100.0));
  control::PositionKeepingParams pk;
  pk.target_north_m = -30.0;  // far away: the keeper wants to move and cannot
  control::PositionKeeping keeper(pk);
  const auto r2 = sim::simulate(m, x0, keeper, env, settings(100.0));
  for (const auto* r : {&r1, &r2}) {
    ASSERT_FALSE(r->failed) << r->failure;
    EXPECT_NEAR(r->final_observation.t_s, 100.0, 1e-9);
    EXPECT_EQ(r->final_state.x, x0.x);
    EXPECT_EQ(r->final_state.y, x0.y);
    EXPECT_EQ(r->final_state.theta, x0.theta);
    EXPECT_EQ(r->final_state.v, 0.0);
    EXPECT_EQ(r->final_state.u, 0.0);
    EXPECT_EQ(r->final_state.omega, 0.0);
  }
}

// A current (not in paper 2) carries a boat at rest in calm air with it: velocities through the
// water stay zero, the position moves at the current's velocity. RK4 integrates a constant rate
// exactly, so 1e-9 m over 40 m is rounding only.
TEST(Melin3Dof, CurrentCarriesABoatAtRestWithIt) {
  const auto& m = viel_boat();
  env::ScriptedWindParams calm;
  calm.speed_mean = 0.0;
  env::CurrentParams current;
  current.speed_mps = 0.4;
  current.toward_rad = deg2rad(30.0);
  const auto env = scripted(calm, 100.0, current);
  const m3::State x0{1.0, 2.0, 0.7, 0.0, 0.0, 0.0};
  control::OpenLoop open({0.3, 0.9});
  const auto r = sim::simulate(m, x0, open, env, settings(100.0));
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_NEAR(r.final_state.x, 1.0 + 40.0 * std::cos(deg2rad(30.0)), 1e-9);
  EXPECT_NEAR(r.final_state.y, 2.0 + 40.0 * std::sin(deg2rad(30.0)), 1e-9);
  // The drifting boat meets the air at the current's speed; its sail then lies along that
  // breeze (the sheet is longer than eq 12's limit), so the force is zero up to rounding.
  EXPECT_NEAR(r.final_state.theta, x0.theta, 1e-12);
  EXPECT_NEAR(r.final_state.v, 0.0, 1e-12);
  EXPECT_NEAR(r.final_state.u, 0.0, 1e-12);
  EXPECT_NEAR(r.final_state.omega, 0.0, 1e-12);
  // The sensors see the drift over ground: speed and course of the current, and the ground
  // velocity resolved in the body frame.
  const auto& o = r.final_observation;
  EXPECT_NEAR(o.speed_over_ground_mps, 0.4, 1e-12);
  EXPECT_NEAR(o.course_rad, deg2rad(30.0), 1e-12);
  EXPECT_NEAR(o.surge_mps, 0.4 * std::cos(deg2rad(30.0) - 0.7), 1e-12);
  EXPECT_NEAR(o.sway_mps, 0.4 * std::sin(deg2rad(30.0) - 0.7), 1e-12);
  EXPECT_NEAR(o.surge_water_mps, 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Eqs 1-9 term by term against a hand evaluation (Python, double precision, from the equations
// as printed; eq 6 with |v|, eq 8 with u|u| cos(delta_r), eq 12 in the plant).

struct Hand {
  m3::State s;
  boat::Command c;
  double a_tw, psi_tw;
  // expected
  double delta_r, a_aw, psi_aw, delta_s, g_rv, g_ru, g_s, xd, yd, vd, ud, wd;
};

// State 1: sailing forward, drifting to port, sheet limiting the sail (0.5 < |pi - |psi_aw||).
// State 2: moving astern (v < 0) and turning to port, rudder beyond its limit, sheet beyond the
// wind limit: the sail luffs (g_s = 0), and eq 6's friction with |v| adds to the rudder's moment
// (with v instead of |v| wd would be 0.6 instead of 4.2).
const Hand kHand[] = {
    {{3.0, -2.0, 0.4, 1.3, -0.35, 0.12}, {0.3, 0.5}, 7.0, 2.2,
     0.3, 7.4043958648504331, 1.9718239991911772, -0.5, 749.14372388649576, -175.54307987683009,
     -919.33665701031509, 1.3336757120117784, 0.18387249710023601, 1.0951402108205412,
     0.13290699313785426, -6.0591002230303754},
    {{-4.0, 5.0, -2.5, -0.8, 0.25, -0.15}, {-1.0, 2.0}, 6.0, 0.3,
     -0.78539816339744828, 6.7590927253899338, 2.8396592850235289, -0.30193336856626418,
     -678.82250993908553, 66.29126073623884, 0.0, 0.79053292846353607, 0.27849181139643187,
     -0.23805866709307366, -0.038377375992772078, 4.2},
};

// Relative 1e-12: the hand values and the code evaluate the same expressions in a different
// order; a few roundings of 1e-16 and one cancellation (a_tw cos - |v|) stay far below it.
void expect_close(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << what;
}

TEST(Melin3Dof, Eqs1To9TermByTermAgainstHandValues) {
  const auto& m = viel_boat();
  for (const Hand& h : kHand) {
    const auto e = wind_toward(h.a_tw, h.psi_tw);
    const m3::Forces f = m3::forces(m, h.s, h.c, e);
    expect_close(f.delta_r, h.delta_r, "delta_r (saturated)");
    expect_close(f.a_tw, h.a_tw, "a_tw");
    expect_close(f.psi_tw, h.psi_tw, "psi_tw");
    expect_close(f.aw.a_aw, h.a_aw, "a_aw (section 2.3)");
    expect_close(f.aw.psi_aw, h.psi_aw, "psi_aw (section 2.3)");
    expect_close(f.delta_s, h.delta_s, "delta_s (eq 12)");
    expect_close(f.g_rv, h.g_rv, "g_rv (eq 7)");
    expect_close(f.g_ru, h.g_ru, "g_ru (eq 8)");
    // State 2's sail lies along the apparent wind: sin(-pi) in floating point is 1e-16, times
    // p4 a_aw = 1352 N, so 1e-9 N is a generous zero.
    EXPECT_NEAR(f.g_s, h.g_s, h.g_s == 0.0 ? 1e-9 : 1e-12 * std::abs(h.g_s)) << "g_s (eq 9)";
    const m3::StateDot d = m3::deriv(m, h.s, h.c, e);
    expect_close(d.x, h.xd, "x dot (eq 1)");
    expect_close(d.y, h.yd, "y dot (eq 2)");
    expect_close(d.theta, h.s.omega, "theta dot (eq 3)");
    expect_close(d.v, h.vd, "v dot (eq 4)");
    expect_close(d.u, h.ud, "u dot (eq 5)");
    expect_close(d.omega, h.wd, "omega dot (eq 6)");
  }
}

// Random states, commands and winds for the properties below: ahead and astern, drifting either
// way, turning, every heading and wind direction, rudder and sheet beyond their limits.
struct RandomCase {
  m3::State s;
  boat::Command c;
  env::EnvSample e;
};

std::vector<RandomCase> random_cases(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<RandomCase> out;
  for (int i = 0; i < n; ++i) {
    RandomCase k;
    k.s = {10 * U(rng), 10 * U(rng), 4 * U(rng), 3 * U(rng), U(rng), 0.5 * U(rng)};
    k.c = {1.2 * U(rng), 2.0 * U(rng)};
    k.e = wind_toward(6.0 + 5.0 * U(rng), 3.1 * U(rng));
    out.push_back(k);
  }
  return out;
}

// deriv() takes every angle's sine and cosine from the vector it comes from (no atan2, one
// sincos); eqs 1-9 written with the angles, on forces() (atan2 for psi_tw and psi_aw, eq 12 on
// psi_aw, sin(delta_s - psi_aw)), must give the same rates. Random states with currents, both
// signs of every speed, sheets beyond the limit and inside the wind's, commands repeated and
// changed (deriv keeps the sine and cosine of a held command). 1e-12 relative to the terms'
// scale (forces of order 1e3 N over p9 = 300 kg) covers the two forms' different roundings.
TEST(Melin3Dof, VectorFormOfTheDerivativeEqualsTheAngleForm) {
  const auto& m = viel_boat();
  const m3::Params& P = m.params();
  int luffing = 0, sheeted = 0;
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (const auto& k0 : random_cases(11, 4000)) {
    auto k = k0;
    k.e.current_n = {0.5 * U(rng), 0.5 * U(rng)};
    for (int repeat = 0; repeat < 2; ++repeat) {
      const m3::Forces f = m3::forces(m, k.s, k.c, k.e);
      const double wind = P.p1 * f.a_tw * f.a_tw;
      const double th = k.s.theta;
      const double v = (f.g_s * std::sin(f.delta_s) - f.g_rv * P.p11 * std::sin(f.delta_r) -
                        P.p2 * k.s.v * std::abs(k.s.v) + wind * std::cos(f.psi_tw - th)) / P.p9;
      const double u = (-f.g_ru * P.p11 * std::cos(f.delta_r) - P.p2 * k.s.u * std::abs(k.s.u) +
                        wind * std::sin(f.psi_tw - th)) / P.p9;
      const double om = (f.g_s * (P.p6 - P.p7 * std::cos(f.delta_s)) - f.g_rv * P.p8 * std::cos(f.delta_r) -
                         P.p3 * k.s.omega * std::abs(k.s.v)) / P.p10;
      const m3::StateDot d = m3::deriv(m, k.s, k.c, k.e);
      const double scale = 1e-12 * 10.0;  // rates of order 1-10
      EXPECT_NEAR(d.x, k.s.v * std::cos(th) - k.s.u * std::sin(th) + k.e.current_n.x(), scale);
      EXPECT_NEAR(d.y, k.s.v * std::sin(th) + k.s.u * std::cos(th) + k.e.current_n.y(), scale);
      EXPECT_EQ(d.theta, k.s.omega);
      EXPECT_NEAR(d.v, v, scale) << "case " << luffing + sheeted;
      EXPECT_NEAR(d.u, u, scale);
      EXPECT_NEAR(d.omega, om, scale);
      const double open = std::min(std::abs(k.c.sail_rad), P.sail_max);
      (std::abs(f.delta_s) < open - 1e-9 ? luffing : sheeted)++;
      k.c.rudder_rad = -k.c.rudder_rad;  // a changed command, then back in the next case
    }
  }
  // Both branches of eq 12 were exercised.
  EXPECT_GT(luffing, 500);
  EXPECT_GT(sheeted, 500);
}

// Port/starboard mirror, pointwise: with east, heading, lateral speed, yaw rate, rudder and the
// wind's east component negated, eqs 1-9 give the mirrored rates (east, heading, lateral and
// yaw rates negated, the rest unchanged). Guards the sign of every odd term (the rudder's, the
// sail's side, the wind's lateral drift) without writing the equations out. The mirrored doubles
// are exact (atan2, sin odd, cos even); 1e-12 relative covers an ulp here and there.
TEST(Melin3Dof, DerivativeIsMirrorSymmetricAtRandomStates) {
  const auto& m = viel_boat();
  for (const auto& k : random_cases(7, 2000)) {
    env::EnvSample e2 = k.e;
    e2.wind_n = {k.e.wind_n.x(), -k.e.wind_n.y()};
    const m3::State s2{k.s.x, -k.s.y, -k.s.theta, k.s.v, -k.s.u, -k.s.omega};
    const m3::StateDot a = m3::deriv(m, k.s, k.c, k.e);
    const m3::StateDot b = m3::deriv(m, s2, {-k.c.rudder_rad, k.c.sail_rad}, e2);
    auto close = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(x)); };
    EXPECT_TRUE(close(a.x, b.x) && close(a.y, -b.y) && close(a.theta, -b.theta) && close(a.v, b.v) &&
                close(a.u, -b.u) && close(a.omega, -b.omega))
        << "v " << k.s.v << " u " << k.s.u << ": " << a.v << " " << b.v << ", " << a.u << " " << -b.u
        << ", " << a.omega << " " << -b.omega;
  }
}

// Rotating the boat and the wind together by R changes nothing the boat feels: the body-frame
// accelerations stay (eqs 4-9 see only psi_tw - theta), and the position rate turns with R.
// The position rate is the body velocity (v ahead, u to starboard) turned through the heading:
// of the same length, pointing theta + atan2(u, v) (eqs 1-3). 1e-9: the rotated wind's direction
// is recovered by atan2, exact to 1e-15 relative, on accelerations of order 1-10.
TEST(Melin3Dof, DerivativeIsRotationInvariantAtRandomStates) {
  const auto& m = viel_boat();
  for (const auto& k : random_cases(8, 2000)) {
    const m3::StateDot a = m3::deriv(m, k.s, k.c, k.e);
    EXPECT_NEAR(std::hypot(a.x, a.y), std::hypot(k.s.v, k.s.u), 1e-12);
    EXPECT_NEAR(core::wrap_pi(std::atan2(a.y, a.x) - k.s.theta - std::atan2(k.s.u, k.s.v)), 0.0, 1e-12);
    EXPECT_EQ(a.theta, k.s.omega);
    for (double R : {0.7, -2.4}) {
      env::EnvSample e2 = k.e;
      e2.wind_n = {k.e.wind_n.x() * std::cos(R) - k.e.wind_n.y() * std::sin(R),
                   k.e.wind_n.x() * std::sin(R) + k.e.wind_n.y() * std::cos(R)};
      m3::State s2 = k.s;
      s2.theta += R;
      const m3::StateDot b = m3::deriv(m, s2, k.c, e2);
      EXPECT_NEAR(b.v, a.v, 1e-9);
      EXPECT_NEAR(b.u, a.u, 1e-9);
      EXPECT_NEAR(b.omega, a.omega, 1e-9);
      EXPECT_NEAR(b.x, a.x * std::cos(R) - a.y * std::sin(R), 1e-12);
      EXPECT_NEAR(b.y, a.x * std::sin(R) + a.y * std::cos(R), 1e-12);
    }
  }
}

// In calm air, rudder amidships, nothing drives the boat: the apparent wind is its own head wind
// (psi_aw = pi), so eq 12 leaves the sail no room and it luffs (delta_s = 0, g_s = 0 to rounding),
// the wind's drift on the hull is zero, and the rudder only resists sideways motion (eq 8). Then the kinetic energy
// (p9 (v^2 + u^2) + p10 omega^2) / 2 can only fall: its rate p9 (v v' + u u') + p10 omega omega'
// is -p2 |v|^3 - (p2 + p5 p11) |u|^3 - p3 omega^2 |v| <= 0. Checked at random states, ahead and
// astern (eq 6 read with |v|: with the printed v the yaw would gain energy astern).
TEST(Melin3Dof, InCalmAirWithTheRudderAmidshipsTheHullOnlyDissipates) {
  const auto& m = viel_boat();
  const auto& P = m.params();
  int strictly = 0;
  for (const auto& k : random_cases(9, 2000)) {
    const m3::StateDot d = m3::deriv(m, k.s, {0.0, k.c.sail_rad}, env::EnvSample{});
    const double power = P.p9 * (k.s.v * d.v + k.s.u * d.u) + P.p10 * k.s.omega * d.omega;
    const double scale = P.p2 * std::pow(std::abs(k.s.v), 3) + P.p3 * k.s.omega * k.s.omega * std::abs(k.s.v);
    EXPECT_LE(power, 1e-12 * scale) << "v " << k.s.v << " u " << k.s.u << " omega " << k.s.omega;
    if (power < 0.0) ++strictly;
  }
  EXPECT_EQ(strictly, 2000);  // every moving boat loses energy
}

// Going straight (no sideways motion, no turning) with the rudder amidships, the rudder gives no
// force at all (eqs 7-8), whatever the wind; in calm air the boat then neither turns nor slides,
// it only slows.
TEST(Melin3Dof, RudderAmidshipsGoingStraightGivesNoRudderForce) {
  const auto& m = viel_boat();
  for (const auto& k : random_cases(10, 500)) {
    const m3::State s{k.s.x, k.s.y, k.s.theta, k.s.v, 0.0, 0.0};
    const m3::Forces f = m3::forces(m, s, {0.0, k.c.sail_rad}, k.e);
    EXPECT_EQ(f.g_rv, 0.0);
    EXPECT_EQ(f.g_ru, 0.0);
    const m3::StateDot d = m3::deriv(m, s, {0.0, k.c.sail_rad}, env::EnvSample{});
    EXPECT_EQ(d.u, 0.0);
    EXPECT_EQ(d.omega, 0.0);
    EXPECT_EQ(core::sign(d.v), -core::sign(s.v));
  }
}

// Two states worked out by hand from eqs 4-9 with Table 1 (p1 0.03, p4 200, p6 = p7 = 0.5,
// p9 300, p10 400).
// At rest head to wind in 10 m/s (theta = psi_tw + pi): the apparent wind blows toward the stern,
// psi_aw = pi, so eq 12 leaves the sail no room (delta_s = 0) whatever the sheet, and g_s =
// p4 a_aw sin(0 - pi) = 0. Only the hull's windage acts: v' = p1 a^2 cos(pi) / p9 = -3 / 300 =
// -0.01 m/s^2 (pushed astern), u' = omega' = 0.
// At rest on a beam reach, 6 m/s blowing toward starboard (psi_tw - theta = pi/2, so psi_aw =
// pi/2, a_aw = 6), sheet 0.5 rad: the sail goes to -0.5 (eq 12: min(0.5, pi/2, pi/2)), g_s =
// 200 * 6 sin(-0.5 - pi/2) = -1200 cos 0.5 = -1053.099 N, and
//   v' = g_s sin(-0.5) / p9 = 1200 cos 0.5 sin 0.5 / 300 = 2 sin 1 = 1.682942 m/s^2 (ahead),
//   u' = p1 36 / p9 = 0.0036 m/s^2 (to leeward, starboard),
//   omega' = g_s (0.5 - 0.5 cos 0.5) / p10 = -1.5 cos 0.5 (1 - cos 0.5) = -0.1611471 rad/s^2
// (to port: the boat luffs up toward the wind, weather helm).
TEST(Melin3Dof, HeadToWindAndBeamReachFromRestByHand) {
  const auto& m = viel_boat();
  const m3::State head{0, 0, deg2rad(30.0) + kPi, 0, 0, 0};
  for (double sheet : {0.0, 0.6, 1.5}) {
    const auto d = m3::deriv(m, head, {0.0, sheet}, wind_toward(10.0, deg2rad(30.0)));
    EXPECT_NEAR(d.v, -0.01, 1e-12);
    EXPECT_NEAR(d.u, 0.0, 1e-12);
    EXPECT_NEAR(d.omega, 0.0, 1e-12);
  }
  const m3::State beam{0, 0, deg2rad(-20.0), 0, 0, 0};
  const auto e = wind_toward(6.0, deg2rad(70.0));
  const auto f = m3::forces(m, beam, {0.0, 0.5}, e);
  EXPECT_NEAR(f.delta_s, -0.5, 1e-12);
  EXPECT_NEAR(f.g_s, -1053.099074, 1e-6);
  const auto d = m3::deriv(m, beam, {0.0, 0.5}, e);
  EXPECT_NEAR(d.v, 1.682941970, 1e-9);
  EXPECT_NEAR(d.u, 0.0036, 1e-12);
  EXPECT_NEAR(d.omega, -0.1611471, 1e-7);
}

// Eq 6 read with |v|: the angular friction damps the yaw whether the boat moves ahead or astern.
// Calm air, rudder amidships: only the friction acts on omega, so |omega| never grows, and it
// decays on a boat going astern as on one going ahead (the printed p3 omega v would make it
// grow astern).
TEST(Melin3Dof, AngularFrictionDampsYawAheadAndAstern) {
  const auto& m = viel_boat();
  env::ScriptedWindParams calm;
  calm.speed_mean = 0.0;
  const auto env = scripted(calm, 20.0);
  for (double v0 : {1.5, -1.5}) {
    control::OpenLoop open({0.0, 0.0});
    const auto r = sim::simulate(m, m3::State{0, 0, 0, v0, 0, 0.3}, open, env, settings(20.0));
    ASSERT_FALSE(r.failed);
    double last = 0.3;
    for (const auto& row : r.recording.rows) {
      EXPECT_LE(std::abs(row.obs.yaw_rate_rps), last + 1e-15) << "v0 = " << v0 << ", t = " << row.obs.t_s;
      last = std::abs(row.obs.yaw_rate_rps);
    }
    EXPECT_LT(last, 0.3 * 0.9) << "v0 = " << v0;  // it did decay, not merely stay
    EXPECT_GT(last, 0.0);
  }
}

// Eq 7 as printed (v^2, no sign of v) runs away astern with the rudder well over: a boat pushed
// backward at 0.3 m/s with the rudder at 45 deg in calm air must stop with the diagnosis that
// names eq 7, not the divergence's "smaller run.dt_s", and at every dt alike. The same boat
// going ahead (the case that must not fail) sails on.
TEST(Melin3Dof, RunawayAsternIsDiagnosedAsEq7NotAsTheTimeStep) {
  const auto& m = viel_boat();
  env::ScriptedWindParams calm;
  calm.speed_mean = 0.0;
  const auto env = scripted(calm, 60.0);
  for (double dt : {0.01, 0.001}) {
    control::OpenLoop hard_over({deg2rad(45.0), 0.0});
    const auto r = sim::simulate(m, m3::State{0, 0, 0, -0.3, 0, 0}, hard_over, env, settings(60.0, dt));
    ASSERT_TRUE(r.failed) << dt;
    EXPECT_NE(r.failure.find("ran away astern"), std::string::npos) << r.failure;
    EXPECT_NE(r.failure.find("eq 7"), std::string::npos) << r.failure;
    EXPECT_EQ(r.failure.find("try a smaller"), std::string::npos) << r.failure;
  }
  control::OpenLoop ahead({deg2rad(45.0), 0.0});
  EXPECT_FALSE(sim::simulate(m, m3::State{0, 0, 0, 0.3, 0, 0}, ahead, env, settings(60.0)).failed);
}

// This boat does not roll: a heeled start is refused with both values named, not dropped.
TEST(Melin3Dof, AHeeledStartIsRefused) {
  const auto& m = viel_boat();
  boat::InitialConditions ic;
  EXPECT_NO_THROW(m3::initial_state(m, ic, {}));
  ic.roll_rad = deg2rad(40.0);
  try {
    m3::initial_state(m, ic, {});
    FAIL() << "a start heeled 40 deg was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initial.roll_deg = 40"), std::string::npos) << e.what();
  }
  ic.roll_rad = 0.0;
  ic.roll_rate_rps = 0.1;
  EXPECT_THROW(m3::initial_state(m, ic, {}), core::InputError);
}

// The divergence guard looks at the yaw rate too: a state spinning at more than a turn a second
// is refused with its yaw rate named, one just under it passes.
TEST(Melin3Dof, CheckRefusesAYawRateBeyondATurnASecond) {
  const auto& m = viel_boat();
  m3::State s{0, 0, 0, 1.0, 0, 2.0 * kPi * 1.01};
  const std::string verdict = m3::check(m, s);
  EXPECT_NE(verdict.find("yaw rate 364 deg/s"), std::string::npos) << verdict;
  EXPECT_NE(verdict.find("smaller run.dt_s"), std::string::npos) << verdict;
  s.omega = 2.0 * kPi * 0.99;
  EXPECT_EQ(m3::check(m, s), "");
  s.omega = -2.0 * kPi * 1.01;
  EXPECT_NE(m3::check(m, s), "");
}

// ---------------------------------------------------------------------------------------------
// Apparent wind (section 2.3) and the sail's angle (eq 12 in the plant)

// W_c,aw = [a_tw cos(psi_tw - theta) - |v|, a_tw sin(psi_tw - theta)]: going astern adds the same
// head wind as going ahead, and the lateral speed u plays no part.
TEST(Melin3Dof, ApparentWindAsSection23WritesIt) {
  const auto e = wind_toward(8.0, deg2rad(100.0));
  const m3::State ahead{0, 0, deg2rad(40.0), 2.0, 0.0, 0.0};
  auto astern = ahead;
  astern.v = -2.0;
  auto drifting = ahead;
  drifting.u = 0.7;
  const auto a = m3::apparent_wind(ahead, e);
  // By hand: the wind blows 60 deg to starboard of the bow, W = (8 cos 60 - 2, 8 sin 60) =
  // (2, 4 sqrt 3), so a_aw = sqrt(4 + 48) = sqrt 52 and psi_aw = atan(2 sqrt 3) = 73.898 deg.
  EXPECT_NEAR(a.a_aw, std::sqrt(52.0), 1e-12);
  EXPECT_NEAR(a.psi_aw, std::atan(2.0 * std::sqrt(3.0)), 1e-12);
  const auto b = m3::apparent_wind(astern, e), c = m3::apparent_wind(drifting, e);
  EXPECT_DOUBLE_EQ(b.a_aw, a.a_aw);
  EXPECT_DOUBLE_EQ(b.psi_aw, a.psi_aw);
  EXPECT_DOUBLE_EQ(c.a_aw, a.a_aw);
  EXPECT_DOUBLE_EQ(c.psi_aw, a.psi_aw);
  // At rest the apparent wind is the true wind seen from the bow; head to wind it blows toward
  // the stern (psi_aw = +-pi), dead downwind toward the bow (0).
  const m3::State rest{0, 0, deg2rad(40.0), 0, 0, 0};
  EXPECT_NEAR(m3::apparent_wind(rest, e).a_aw, 8.0, 1e-12);
  EXPECT_NEAR(m3::apparent_wind(rest, e).psi_aw, deg2rad(60.0), 1e-12);
  const m3::State head_to_wind{0, 0, deg2rad(280.0), 1.0, 0, 0};
  EXPECT_NEAR(std::abs(m3::apparent_wind(head_to_wind, e).psi_aw), kPi, 1e-12);
  EXPECT_NEAR(m3::apparent_wind(head_to_wind, e).a_aw, 9.0, 1e-12);
  const m3::State running{0, 0, deg2rad(100.0), 3.0, 0, 0};
  EXPECT_NEAR(m3::apparent_wind(running, e).psi_aw, 0.0, 1e-12);
  EXPECT_NEAR(m3::apparent_wind(running, e).a_aw, 5.0, 1e-12);
}

// The sail: on the leeward side (boom sign = -sign(psi_aw)), never wider than the sheet, sail_max
// or |pi - |psi_aw||, and exactly the narrowest of the three (a sheet holds the boom where the
// wind pushes it). Property test over random sheets and winds, with two sail limits.
TEST(Melin3Dof, SailAngleIsLeewardAndWithinSheetLimitAndWind) {
  auto P = viel_boat().params();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> sheet_d(-3.5, 3.5), psi_d(-kPi, kPi);
  for (double sail_max : {kPi / 2, 1.0}) {
    P.sail_max = sail_max;
    for (int i = 0; i < 20000; ++i) {
      const double sheet = sheet_d(rng), psi_aw = psi_d(rng);
      const double ds = m3::sail_angle(P, sheet, psi_aw);
      const double wind_limit = std::abs(kPi - std::abs(psi_aw));
      EXPECT_LE(std::abs(ds), std::abs(sheet));
      EXPECT_LE(std::abs(ds), sail_max);
      EXPECT_LE(std::abs(ds), wind_limit);
      EXPECT_EQ(std::abs(ds), std::min({std::abs(sheet), sail_max, wind_limit}));
      if (ds != 0.0) {
        EXPECT_EQ(core::sign(ds), -core::sign(psi_aw)) << psi_aw;
      }
    }
  }
  P.sail_max = kPi / 2;
  // Wind from starboard (blowing toward port, psi_aw < 0): boom to port (+).
  EXPECT_DOUBLE_EQ(m3::sail_angle(P, 0.4, -1.0), 0.4);
  EXPECT_DOUBLE_EQ(m3::sail_angle(P, -0.4, -1.0), 0.4);  // the sheet's sign does not choose the side
  EXPECT_DOUBLE_EQ(m3::sail_angle(P, 0.4, 1.0), -0.4);
  // Close hauled the wind limit binds: psi_aw = 150 deg lets the sail out 30 deg at most.
  EXPECT_NEAR(m3::sail_angle(P, 1.2, deg2rad(150.0)), -deg2rad(30.0), 1e-12);
  // Running: sail_max binds.
  EXPECT_NEAR(m3::sail_angle(P, 3.0, deg2rad(-5.0)), kPi / 2, 1e-12);
  // Head to wind the sail can only luff.
  EXPECT_EQ(m3::sail_angle(P, 1.0, kPi), 0.0);
}

// A sail let out to the wind limit lies along the apparent wind and gives no force (g_s = 0 in
// eq 9): the slow-down end of eq 12's range is physically the luffing sail.
TEST(Melin3Dof, SailAtTheWindLimitLuffs) {
  const auto& m = viel_boat();
  for (double toward_deg : {30.0, 120.0, 170.0, -60.0, -150.0}) {
    const m3::State s{0, 0, 0.0, 1.0, 0.0, 0.0};
    const auto f = m3::forces(m, s, {0.0, kPi}, wind_toward(9.0, deg2rad(toward_deg)));
    if (std::abs(kPi - std::abs(f.aw.psi_aw)) > m.params().sail_max) continue;  // sail_max binds
    EXPECT_NEAR(f.g_s, 0.0, 1e-9) << toward_deg;
  }
}

// The sensors report the plant: the saturated rudder, the sail where the sheet and wind put it,
// the apparent wind where it comes FROM, and the rates of eqs 1-4.
TEST(Melin3Dof, ObservationReportsThePlant) {
  const auto& m = viel_boat();
  const Hand& h = kHand[0];
  const auto e = wind_toward(h.a_tw, h.psi_tw);
  const auto o = m3::observe(m, 3.5, h.s, h.c, e);
  EXPECT_EQ(o.t_s, 3.5);
  EXPECT_EQ(o.north_m, h.s.x);
  EXPECT_EQ(o.east_m, h.s.y);
  EXPECT_NEAR(o.heading_rad, h.s.theta, 1e-15);
  EXPECT_NEAR(o.speed_over_ground_mps, std::hypot(h.xd, h.yd), 1e-12);
  EXPECT_NEAR(o.course_rad, std::atan2(h.yd, h.xd), 1e-12);
  EXPECT_NEAR(o.surge_accel_mps2, h.vd, 1e-12);
  EXPECT_EQ(o.surge_mps, h.s.v);  // no current: over ground = through the water
  EXPECT_EQ(o.sway_mps, h.s.u);
  EXPECT_EQ(o.yaw_rate_rps, h.s.omega);
  EXPECT_NEAR(o.apparent_wind_speed_mps, h.a_aw, 1e-12);
  EXPECT_NEAR(core::wrap_pi(o.apparent_wind_angle_rad - (h.psi_aw + kPi)), 0.0, 1e-12);
  EXPECT_NEAR(o.true_wind_speed_mps, h.a_tw, 1e-12);
  EXPECT_NEAR(core::wrap_pi(o.true_wind_from_rad - (h.psi_tw + kPi)), 0.0, 1e-12);
  EXPECT_NEAR(o.rudder_rad, h.delta_r, 1e-15);
  EXPECT_NEAR(o.sail_rad, h.delta_s, 1e-15);
  const auto o2 = m3::observe(m, 0.0, kHand[1].s, kHand[1].c, wind_toward(kHand[1].a_tw, kHand[1].psi_tw));
  EXPECT_NEAR(o2.rudder_rad, -kPi / 4, 1e-15);  // -1.0 rad saturated
  EXPECT_NEAR(o2.sail_rad, kHand[1].delta_s, 1e-15);
}

// Positive rudder turns the boat to port (boat/command.hpp) when it moves ahead: eq 6's rudder
// moment -g_rv p8 cos(delta_r) is negative for delta_r > 0, v > 0.
TEST(Melin3Dof, PositiveRudderTurnsToPort) {
  const auto& m = viel_boat();
  const m3::State s{0, 0, 0, 2.0, 0, 0};
  const auto e = env::EnvSample{};
  EXPECT_LT(m3::deriv(m, s, {0.3, 0.0}, e).omega, 0.0);
  EXPECT_GT(m3::deriv(m, s, {-0.3, 0.0}, e).omega, 0.0);
  // and the rudder brakes (eq 4's -g_rv p11 sin(delta_r)) on either side
  EXPECT_LT(m3::deriv(m, s, {0.3, 0.0}, e).v, m3::deriv(m, s, {0.0, 0.0}, e).v);
  EXPECT_LT(m3::deriv(m, s, {-0.3, 0.0}, e).v, m3::deriv(m, s, {0.0, 0.0}, e).v);
}

// ---------------------------------------------------------------------------------------------
// Symmetries of whole runs

struct Track {
  std::vector<boat::Observation> rows;
  m3::State final_state;
};

template <class Ctl>
Track simulate_track(const m3::State& x0, Ctl& ctl, const env::ScriptedWindParams& w, double duration) {
  const auto env = scripted(w, duration);
  const auto r = sim::simulate(viel_boat(), x0, ctl, env, settings(duration));
  EXPECT_FALSE(r.failed) << r.failure;
  Track out;
  for (const auto& row : r.recording.rows) out.rows.push_back(row.obs);
  out.final_state = r.final_state;
  return out;
}

// A gusty, veering wind: speed and direction both oscillate, so the run covers many apparent
// wind angles on both sides.
env::ScriptedWindParams veering(double from_deg, double sign = 1.0) {
  env::ScriptedWindParams w;
  w.speed_mean = 8.0;
  w.speed_amplitude = 3.0;
  w.speed_frequency_hz = 0.3;
  w.from_mean_rad = sign * deg2rad(from_deg);
  w.from_amplitude_rad = sign * deg2rad(20.0);
  w.from_frequency_hz = 0.05;
  return w;
}

m3::State mirrored(const m3::State& s) { return {s.x, -s.y, -s.theta, s.v, -s.u, -s.omega}; }

// The position keeper, noting which branches of section 4.3 it took.
struct BranchLog {
  control::PositionKeeping pk;
  std::set<control::PositionBranch> seen;
  boat::Command update(const boat::Observation& o, double dt) {
    const boat::Command c = pk.update(o, dt);
    seen.insert(pk.branch());
    return c;
  }
};

// Port/starboard mirror: east -> -east, theta -> -theta, u -> -u, omega -> -omega, the rudder
// negated, the wind mirrored (from -> -from). Every term of eqs 1-9 maps exactly onto its mirror
// image (sin and atan2 are odd, cos even, and the plant's sail flips side with psi_aw), so the
// trajectories agree to rounding; 1e-9 allows error growth over 100 s of circling.
void expect_mirrored(const Track& a, const Track& b, double tol) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const auto &p = a.rows[i], &q = b.rows[i];
    worst = std::max({worst, std::abs(p.north_m - q.north_m), std::abs(p.east_m + q.east_m),
                      std::abs(core::wrap_pi(p.heading_rad + q.heading_rad)),
                      std::abs(p.surge_water_mps - q.surge_water_mps),
                      std::abs(p.sway_water_mps + q.sway_water_mps),
                      std::abs(p.yaw_rate_rps + q.yaw_rate_rps), std::abs(p.rudder_rad + q.rudder_rad),
                      std::abs(p.sail_rad + q.sail_rad)});
  }
  EXPECT_LE(worst, tol);
  ::testing::Test::RecordProperty("mirror_worst_difference", sci(worst));
}

TEST(Melin3Dof, MirrorSymmetryOpenLoop) {
  const m3::State x0{5.0, 3.0, 0.3, 0.5, 0.1, 0.05};
  control::OpenLoop a_ctl({0.2, 0.7}), b_ctl({-0.2, -0.7});
  const Track a = simulate_track(x0, a_ctl, veering(250.0), 100.0);
  const Track b = simulate_track(mirrored(x0), b_ctl, veering(250.0, -1.0), 100.0);
  // The boat really moved and turned, so the comparison is not between two boats at rest.
  EXPECT_GT(std::hypot(a.final_state.x - x0.x, a.final_state.y - x0.y), 5.0);
  EXPECT_GT(std::abs(a.final_state.theta - x0.theta), 1.0);
  expect_mirrored(a, b, 1e-9);
}

TEST(Melin3Dof, MirrorSymmetryUnderThePositionKeeper) {
  const m3::State x0{40.0, 25.0, 2.0, 0.0, 0.0, 0.0};
  control::PositionKeepingParams pa;
  pa.target_north_m = 3.0;
  pa.target_east_m = 4.0;
  pa.wind_filter_s = 5.0;
  auto pb = pa;
  pb.target_east_m = -4.0;
  BranchLog a_ctl{control::PositionKeeping(pa), {}}, b_ctl{control::PositionKeeping(pb), {}};
  const Track a = simulate_track(x0, a_ctl, veering(265.0), 120.0);
  const Track b = simulate_track(mirrored(x0), b_ctl, veering(265.0, -1.0), 120.0);
  const auto& f = a.rows.back();
  EXPECT_LT(std::hypot(f.north_m - 3.0, f.east_m - 4.0), 14.0);  // it got there
  EXPECT_GE(a_ctl.seen.size(), 3u);  // through several of section 4.3's branches
  EXPECT_EQ(a_ctl.seen, b_ctl.seen);
  expect_mirrored(a, b, 1e-9);
}

// Rotating the world by R (wind direction, start position and heading, and the target) rotates
// the trajectory: eqs 1-9 see only psi_tw - theta, and the controller only differences of
// bearings. R = 37 deg and 200 deg are generic, so no branch threshold of the controller
// (d = d_T, v = 0, the dead zone's edge) is met to rounding at a sampled instant.
struct Rotation {
  double R;
  double north(double n, double e) const { return n * std::cos(R) - e * std::sin(R); }
  double east(double n, double e) const { return n * std::sin(R) + e * std::cos(R); }
  m3::State operator()(const m3::State& s) const { return {north(s.x, s.y), east(s.x, s.y), s.theta + R, s.v, s.u, s.omega}; }
  env::ScriptedWindParams operator()(env::ScriptedWindParams w) const {
    w.from_mean_rad += R;
    return w;
  }
};

double rotation_error(const Track& a, const Track& b, const Rotation& rot) {
  EXPECT_EQ(a.rows.size(), b.rows.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i) {
    const auto &p = a.rows[i], &q = b.rows[i];
    worst = std::max({worst, std::abs(rot.north(p.north_m, p.east_m) - q.north_m),
                      std::abs(rot.east(p.north_m, p.east_m) - q.east_m),
                      std::abs(core::wrap_pi(p.heading_rad + rot.R - q.heading_rad)),
                      std::abs(p.surge_water_mps - q.surge_water_mps), std::abs(p.sway_water_mps - q.sway_water_mps),
                      std::abs(p.yaw_rate_rps - q.yaw_rate_rps), std::abs(p.sail_rad - q.sail_rad),
                      std::abs(p.rudder_rad - q.rudder_rad)});
  }
  return worst;
}

// Open loop: the rotated start differs from the exact one by rounding (1e-15 relative); the
// circling boat is neutrally stable in heading, so the error grows at most linearly: 1e-8 over
// 100 s and tens of metres.
TEST(Melin3Dof, RotationInvarianceOpenLoop) {
  const m3::State x0{5.0, 3.0, 0.3, 0.5, 0.1, 0.05};
  control::OpenLoop a_ctl({0.2, 0.7});
  const Track a = simulate_track(x0, a_ctl, veering(250.0), 100.0);
  for (double R_deg : {37.0, 200.0}) {
    const Rotation rot{deg2rad(R_deg)};
    control::OpenLoop b_ctl({0.2, 0.7});
    const Track b = simulate_track(rot(x0), b_ctl, rot(veering(250.0)), 100.0);
    const double err = rotation_error(a, b, rot);
    EXPECT_LE(err, 1e-8) << R_deg;
    RecordProperty("rotation_open_loop_" + std::to_string(int(R_deg)), sci(err));
  }
}

// Closed loop under the position keeper (the target rotated too). The run switches between the
// section 4.3 branches; rounding differences (1e-15) still must not flip a single decision.
// Measured: about 1e-11 after 120 s. 1e-8 leaves a thousandfold margin for rounding growth that a
// single flipped branch (a rudder jump of tens of degrees) would exceed by orders of magnitude.
TEST(Melin3Dof, RotationInvarianceUnderThePositionKeeper) {
  const m3::State x0{40.0, 25.0, 2.0, 0.0, 0.0, 0.0};
  control::PositionKeepingParams pa;
  pa.target_north_m = 3.0;
  pa.target_east_m = 4.0;
  pa.wind_filter_s = 5.0;
  BranchLog a_ctl{control::PositionKeeping(pa), {}};
  const Track a = simulate_track(x0, a_ctl, veering(265.0), 120.0);
  EXPECT_GE(a_ctl.seen.size(), 3u);
  for (double R_deg : {37.0, 200.0}) {
    const Rotation rot{deg2rad(R_deg)};
    auto pb = pa;
    pb.target_north_m = rot.north(pa.target_north_m, pa.target_east_m);
    pb.target_east_m = rot.east(pa.target_north_m, pa.target_east_m);
    BranchLog b_ctl{control::PositionKeeping(pb), {}};
    const Track b = simulate_track(rot(x0), b_ctl, rot(veering(265.0)), 120.0);
    const double err = rotation_error(a, b, rot);
    EXPECT_LE(err, 1e-8) << R_deg;
    EXPECT_EQ(a_ctl.seen, b_ctl.seen);
    RecordProperty("rotation_closed_loop_" + std::to_string(int(R_deg)), sci(err));
  }
}

}  // namespace
}  // namespace leeway
