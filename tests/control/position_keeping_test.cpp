#include "leeway/control/position_keeping.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

using control::PositionBranch;
using control::PositionKeeping;
using control::PositionKeepingParams;
using core::deg2rad;
using core::kPi;
namespace m3 = boat::melin3dof;

const m3::Model& viel_boat() {
  static const m3::Model model(io::load_boat_preset("viel2018", "melin3dof").get<m3::Params>());
  return model;
}

// Paper 2's wind of case 1: 10 m/s toward psi_tw = pi/2 (east), from 270 deg. Facing the wind is
// theta = psi_tw + pi = west (-pi/2); the dead zone is within delta = 45 deg of west.
constexpr double kPsiTw = kPi / 2;
constexpr double kUpwind = -kPi / 2;
// The defaults (delta = pi/4, delta_r,max = pi/4, delta_s,max = pi/2 to ten digits); expected
// values use them, not the exact fractions of pi, which differ by 2.6e-12.
const PositionKeepingParams kP{};
const double kDelta = kP.delta_rad;

// What the sensors report for a boat at (north, east) with heading, forward and lateral speed,
// sheet as given, in case 1's wind: the plant's own observation, so every field is consistent.
boat::Observation seen(double north, double east, double heading, double v = 0.0, double u = 0.0,
                       double sheet = 0.5, double wind_from_deg = 270.0) {
  env::EnvSample e;
  e.wind_n = core::polar_toward(10.0, deg2rad(wind_from_deg) + kPi);
  return m3::observe(viel_boat(), 0.0, m3::State{north, east, heading, v, u, 0.0}, {0.0, sheet}, e);
}

// The same angle, whatever the turn it is written in.
void expect_angle(double got, double want, double tol = 1e-12) {
  EXPECT_NEAR(core::wrap_pi(got - want), 0.0, tol) << "got " << got << ", want " << want;
}

// |sail| within eq 12's [0, delta_s,M] for the apparent wind the controller saw, boom to leeward.
void expect_in_eq12(double sail, const boat::Observation& o, const control::SailAdaptiveParams& p) {
  const double psi_aw = control::apparent_wind_toward(o);
  EXPECT_LE(std::abs(sail), control::sail_limit(psi_aw, p) + 1e-12);
  if (sail != 0.0) {
    EXPECT_EQ(core::sign(sail), control::boom_side(psi_aw));
  }
}

// ---------------------------------------------------------------------------------------------
// Parameters

TEST(PositionKeeping, ValidatesTheAreasAndTheGains) {
  PositionKeepingParams p;
  EXPECT_NO_THROW(PositionKeeping{p});
  for (auto [dT, dM] : {std::pair{0.0, 14.0}, {-1.0, 14.0}, {7.0, 7.0}, {7.0, 6.0}}) {
    auto q = p;
    q.d_T_m = dT;
    q.d_M_m = dM;
    EXPECT_THROW(PositionKeeping{q}, core::InputError) << dT << " " << dM;
  }
  auto nan_area = p;
  nan_area.d_T_m = std::nan("");  // not a number is not in range either
  EXPECT_THROW(PositionKeeping{nan_area}, core::InputError);
  // Section 4.2: k_v > 2 sqrt(k_p), strictly (k_v = 2 sqrt(k_p) is the critically damped edge).
  for (auto [kp, kv, ok] : {std::tuple{1.0, 2.0, false}, {1.0, 2.001, true}, {1.0, 1.0, false},
                            {4.0, 3.99, false}, {4.0, 4.01, true}, {1.0, 8.0, true},
                            {-1.0, 8.0, false}}) {  // k_p < 0: sqrt is NaN, rejected
    auto q = p;
    q.k_p = kp;
    q.k_v = kv;
    if (ok)
      EXPECT_NO_THROW(PositionKeeping{q}) << kp << " " << kv;
    else
      EXPECT_THROW(PositionKeeping{q}, core::InputError) << kp << " " << kv;
  }
}

// Section 4.1: r_t = p8 / sin(delta_r,max) = 2 sqrt 2 m for paper 2's boat; d_T >= 2 r_t and
// d_M >= d_T + 2 r_t, checked by the scenario loader against the boat it is given.
TEST(PositionKeeping, TurningRadiusAndTheLoadersAreaChecks) {
  EXPECT_NEAR(control::turning_radius(2.0, kPi / 4), 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NO_THROW(io::load_scenario("position_keeping"));
  EXPECT_NO_THROW(io::load_scenario("position_keeping", {"controller.d_T_m=5.7", "controller.d_M_m=11.4"}));
  const auto message = [](std::vector<std::string> o) {
    try {
      io::load_scenario("position_keeping", o);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"controller.d_T_m=5.6"}).find("d_T_m"), std::string::npos);   // 2 r_t = 5.66
  EXPECT_NE(message({"controller.d_M_m=12.6"}).find("d_M_m"), std::string::npos);  // 7 + 5.66
  EXPECT_NE(message({"controller.k_v=1.9"}).find("k_v"), std::string::npos);
  EXPECT_NE(message({"controller.d_T_m=16"}).find("d_M"), std::string::npos);      // d_M < d_T
}

TEST(PositionKeeping, BranchNames) {
  EXPECT_STREQ(control::to_string(PositionBranch::kDirect), "direct");
  EXPECT_STREQ(control::to_string(PositionBranch::kGoRound), "go_round");
  EXPECT_STREQ(control::to_string(PositionBranch::kTack), "tack");
  EXPECT_STREQ(control::to_string(PositionBranch::kUpwindStop), "upwind_stop");
  EXPECT_STREQ(control::to_string(PositionBranch::kUpwindDrift), "upwind_drift");
}

// ---------------------------------------------------------------------------------------------
// Section 4.3, branch by branch, from crafted observations (no filter: each reading as it comes)

// Step 1: far away (d > d_M) with the target off the dead zone, straight for it: from the north
// (target due south, a beam reach) and from upwind (target downwind).
TEST(PositionKeeping, Step1DirectPath) {
  for (auto [n, e, bearing] : {std::tuple{60.0, 0.0, kPi}, {0.0, -60.0, kPi / 2}, {-50.0, 20.0, std::atan2(-20.0, 50.0)}}) {
    PositionKeeping pk({});
    const auto cmd = pk.update(seen(n, e, 0.3, 1.0), 0.01);
    EXPECT_EQ(pk.branch(), PositionBranch::kDirect) << n << " " << e;
    expect_angle(pk.desired_orientation(), bearing);
    EXPECT_LE(std::abs(cmd.rudder_rad), kP.rudder.rudder_max_rad);
  }
  // Inside the pre-arrival area the direct path stands while the target is not downwind of the
  // boat (cos(theta* - psi_tw) <= 0) and not in the dead zone: boat at (10, 3), target SSW.
  PositionKeeping pk({});
  pk.update(seen(10.0, 3.0, 0.0, 1.0), 0.01);
  EXPECT_EQ(pk.branch(), PositionBranch::kDirect);
  expect_angle(pk.desired_orientation(), std::atan2(-3.0, -10.0));
}

// Step 2: in the pre-arrival area with the target downwind (the boat upwind of it), turn 90 deg
// off the direct path to go round, on the side the boat is on: north of the wind axis by the
// north, south of it by the south.
TEST(PositionKeeping, Step2GoRoundTheTarget) {
  {
    PositionKeeping pk({});
    pk.update(seen(1.0, -10.0, kPi / 2, 1.0), 0.01);  // d = 10.05 m, slightly north
    EXPECT_EQ(pk.branch(), PositionBranch::kGoRound);
    expect_angle(pk.desired_orientation(), std::atan2(10.0, -1.0) - kPi / 2);  // about north
  }
  {
    PositionKeeping pk({});
    pk.update(seen(-1.0, -10.0, kPi / 2, 1.0), 0.01);  // slightly south
    EXPECT_EQ(pk.branch(), PositionBranch::kGoRound);
    expect_angle(pk.desired_orientation(), std::atan2(10.0, 1.0) + kPi / 2);  // about south
  }
  // The same place beyond d_M: straight for the target, downwind.
  PositionKeeping far({});
  far.update(seen(1.5, -15.0, kPi / 2, 1.0), 0.01);
  EXPECT_EQ(far.branch(), PositionBranch::kDirect);
  // At the edges of [d_T, d_M]: 13.9 m goes round, 7.1 m goes round, 6.9 m is the target area.
  for (auto [east, branch] : {std::pair{-13.9, PositionBranch::kGoRound}, {-7.1, PositionBranch::kGoRound}}) {
    PositionKeeping pk({});
    pk.update(seen(0.5, east, kPi / 2, 1.0), 0.01);
    EXPECT_EQ(pk.branch(), branch) << east;
  }
  PositionKeeping in({});
  in.update(seen(0.5, -6.85, kPi / 2, 1.0), 0.01);
  EXPECT_EQ(in.branch(), PositionBranch::kUpwindStop);
}

// Step 3: the target dead upwind, inside the dead zone: close hauled on tack q, theta_bar =
// psi_tw + pi + q delta. Before any tack is remembered, the one nearer the heading.
TEST(PositionKeeping, Step3TackWhenTheTargetIsInTheDeadZone) {
  for (auto [heading, q] : {std::pair{kUpwind + 0.3, 1}, {kUpwind - 0.3, -1}}) {
    PositionKeeping pk({});
    EXPECT_EQ(pk.tack(), 0);
    pk.update(seen(0.0, 30.0, heading, 1.0), 0.01);
    EXPECT_EQ(pk.branch(), PositionBranch::kTack);
    EXPECT_EQ(pk.tack(), q);
    expect_angle(pk.desired_orientation(), kUpwind + q * kDelta);
  }
}

// The tack memory q: while the target stays in the dead zone the boat keeps its tack, even when
// both the target's bearing and the heading come nearer the other tack; it changes only when the
// target leaves the dead zone, to the tack nearer theta* ("select and keep the closer tack").
TEST(PositionKeeping, TackMemoryKeepsItsTackWhileTheTargetStaysInTheDeadZone) {
  PositionKeeping pk({});
  struct Step {
    double north, east, heading;
    PositionBranch branch;
    int q;
  };
  const double NW = kUpwind + kDelta, SW = kUpwind - kDelta;
  const Step steps[] = {
      {0.0, 30.0, kUpwind + 0.3, PositionBranch::kTack, 1},    // first tack: nearer the heading
      {10.0, 30.0, -2.0, PositionBranch::kTack, 1},            // theta* and heading nearer SW: kept
      {-8.0, 30.0, -1.0, PositionBranch::kTack, 1},
      {20.0, 31.0, SW, PositionBranch::kTack, 1},              // theta* 12 deg off SW, heading SW: kept
      {40.0, 30.0, SW, PositionBranch::kDirect, -1},           // out of the dead zone, nearer SW
      {-10.0, 30.0, NW, PositionBranch::kTack, -1},            // back in, nearer NW: kept
      {-20.0, 31.0, NW, PositionBranch::kTack, -1},
      {-40.0, 30.0, NW, PositionBranch::kDirect, 1},           // out again, nearer NW
      {5.0, 30.0, SW, PositionBranch::kTack, 1},
  };
  for (const auto& s : steps) {
    pk.update(seen(s.north, s.east, s.heading, 1.0), 0.01);
    ASSERT_EQ(pk.branch(), s.branch) << s.north << " " << s.east;
    EXPECT_EQ(pk.tack(), s.q) << s.north << " " << s.east;
    if (s.branch == PositionBranch::kTack) expect_angle(pk.desired_orientation(), kUpwind + s.q * kDelta);
  }
}

// Step 4, v > 0 (eqs 19-20): inside the target area, head to wind with the sail let out to
// |pi - |psi_aw||, the luffing limit; no acceleration asked.
TEST(PositionKeeping, Step4UpwindStopWhileMovingAhead) {
  const control::SailAdaptiveParams sp;
  for (auto [n, e, heading] : {std::tuple{2.0, 1.0, kUpwind + 0.2}, {-3.0, 4.0, kUpwind - 0.5}, {0.5, -6.0, 0.3}}) {
    PositionKeeping pk({});
    const auto o = seen(n, e, heading, 0.5, 0.1);
    const auto cmd = pk.update(o, 0.01);
    EXPECT_EQ(pk.branch(), PositionBranch::kUpwindStop);
    expect_angle(pk.desired_orientation(), kUpwind);  // eq 19
    const double psi_aw = control::apparent_wind_toward(o);
    const double eq20 = control::boom_side(psi_aw) * std::min(kPi - std::abs(psi_aw), kP.sail.sail_max_rad);
    // Paper 2's boat takes a sheet: paid out to delta_s,max, which the wind turns into eq 20's
    // luffing angle in the plant.
    EXPECT_EQ(cmd.sail_rad, control::boom_side(psi_aw) * kP.sail.sail_max_rad);
    EXPECT_NEAR(m3::sail_angle(viel_boat().params(), cmd.sail_rad, psi_aw), eq20, 1e-12);
    EXPECT_EQ(pk.desired_acceleration(), 0.0);
    EXPECT_NEAR(cmd.rudder_rad, control::rudder_for_course(o, kUpwind, {}), 1e-15);
    // A boom servo (paper 1's boat) is sent eq 20's angle itself, within eq 12.
    PositionKeepingParams boom_params;
    boom_params.sail_actuator = control::SailActuator::kBoom;
    PositionKeeping boom(boom_params);
    const auto boom_cmd = boom.update(o, 0.01);
    EXPECT_EQ(boom.branch(), PositionBranch::kUpwindStop);
    EXPECT_NEAR(boom_cmd.sail_rad, eq20, 1e-12);
    expect_in_eq12(boom_cmd.sail_rad, o, sp);
  }
}

// Why the sheet is paid out in step 4: case 6's wind swings +-30 deg at 1 Hz, up to 190 deg/s,
// i.e. 1.9 deg between two 10 ms control updates. Head to wind, a sheet held at the luffing
// angle of the last reading holds the sail in (at an angle of attack) whenever the apparent wind
// veers away from the bow before the next reading, and never pushes it back when it veers the
// other way: a net thrust eq 20 never asked for. Here the wind veers by 1.9 deg after the
// update: the held luffing sheet drives the boat ahead, the paid-out sheet gives no force.
TEST(PositionKeeping, Step4SheetPaidOutGivesNoThrustWhenTheWindVeers) {
  const auto o = seen(2.0, 1.0, kUpwind + 0.05, 0.3, 0.0);
  PositionKeeping pk({});
  const auto paid_out = pk.update(o, 0.01);
  ASSERT_EQ(pk.branch(), PositionBranch::kUpwindStop);
  const double psi_aw = control::apparent_wind_toward(o);
  const boat::Command held{paid_out.rudder_rad, control::boom_side(psi_aw) * (kPi - std::abs(psi_aw))};
  const m3::State s{2.0, 1.0, kUpwind + 0.05, 0.3, 0.0, 0.0};
  int driving = 0;
  for (double veer_deg : {-1.9, 1.9}) {
    env::EnvSample e;
    e.wind_n = core::polar_toward(10.0, deg2rad(270.0 + veer_deg) + kPi);
    // zero up to the rounding of sin(delta_s - psi_aw) at the luffing angle (1e-13 N)
    EXPECT_NEAR(m3::forces(viel_boat(), s, paid_out, e).g_s, 0.0, 1e-9) << veer_deg;
    const auto f = m3::forces(viel_boat(), s, held, e);
    const double thrust = f.g_s * std::sin(f.delta_s);  // eq 4's sail term
    if (std::abs(f.g_s) < 1e-9) continue;               // this way the held sheet luffs too
    ++driving;
    EXPECT_GT(std::abs(f.g_s), 30.0) << veer_deg;  // p4 a_aw sin(1.9 deg) ~ 66 N
    EXPECT_GT(thrust, 0.0) << veer_deg;            // ahead, never astern
  }
  EXPECT_EQ(driving, 1);
}

// Step 4, v <= 0 (eqs 21-22): stopped or going astern, bear away close hauled to regain way,
// theta_bar = psi_tw + pi - delta sign(u), the sail at min(|opt|, lim).
TEST(PositionKeeping, Step4UpwindDriftWhenStoppedOrAstern) {
  const control::SailAdaptiveParams sp;
  for (auto [v, u, theta_bar] : {std::tuple{-0.2, 0.15, kUpwind - kDelta}, {0.0, -0.1, kUpwind + kDelta},
                                 {-0.05, 0.0, kUpwind}}) {
    PositionKeeping pk({});
    const auto o = seen(1.0, 2.0, kUpwind + 0.1, v, u);
    const auto cmd = pk.update(o, 0.01);
    EXPECT_EQ(pk.branch(), PositionBranch::kUpwindDrift) << v << " " << u;
    expect_angle(pk.desired_orientation(), theta_bar);  // eq 21
    const double psi_aw = control::apparent_wind_toward(o);
    const double want = control::boom_side(psi_aw) *
                        std::min(control::optimal_sail(kPsiTw, theta_bar), control::sail_limit_with_margin(psi_aw, sp));
    EXPECT_NEAR(cmd.sail_rad, want, 1e-12);  // eq 22
    expect_in_eq12(cmd.sail_rad, o, sp);
  }
}

// Eq 18 outside the target area: vdot* = -k_v (v - v0) + k_p d, v0 = max(0, u tan(theta -
// theta_bar)).
TEST(PositionKeeping, Eq18DesiredAcceleration) {
  PositionKeeping pk({});
  const double heading = kPi / 2 + 0.1;  // target due east, theta_bar = pi/2
  pk.update(seen(0.0, -60.0, heading, 1.2, 0.3), 0.01);
  ASSERT_EQ(pk.branch(), PositionBranch::kDirect);
  EXPECT_NEAR(pk.desired_acceleration(), -8.0 * (1.2 - 0.3 * std::tan(0.1)) + 60.0, 1e-9);
  pk.update(seen(0.0, -60.0, heading, 1.2, -0.3), 0.01);  // v0 = max(0, negative) = 0
  EXPECT_NEAR(pk.desired_acceleration(), -8.0 * 1.2 + 60.0, 1e-9);
  // The speed it settles to on the way in, where vdot* = 0: v = v0 + (k_p / k_v) d.
  pk.update(seen(0.0, -20.0, kPi / 2, 20.0 / 8.0, 0.0), 0.01);
  EXPECT_NEAR(pk.desired_acceleration(), 0.0, 1e-9);
}

// The wind filter: with wind_filter_s = 5 s a sudden 30 deg shift moves theta_bar by only
// 1 - exp(-dt/5) of the way per update; unfiltered it jumps at once.
TEST(PositionKeeping, WindFilterSmoothsASuddenShift) {
  PositionKeepingParams p;
  p.wind_filter_s = 5.0;
  PositionKeeping filtered(p), raw({});
  for (int k = 0; k < 10; ++k) {
    filtered.update(seen(1.0, 1.0, kUpwind, 0.3), 0.01);
    raw.update(seen(1.0, 1.0, kUpwind, 0.3), 0.01);
  }
  filtered.update(seen(1.0, 1.0, kUpwind, 0.3, 0.0, 0.5, 300.0), 0.01);
  raw.update(seen(1.0, 1.0, kUpwind, 0.3, 0.0, 0.5, 300.0), 0.01);
  EXPECT_EQ(filtered.branch(), PositionBranch::kUpwindStop);
  expect_angle(raw.desired_orientation(), deg2rad(300.0));
  // 1 - exp(-0.002) = 0.2 % of 30 deg, about 0.06 deg; 0.1 deg bounds it with the vector mean.
  expect_angle(filtered.desired_orientation(), deg2rad(270.0), deg2rad(0.1));
  EXPECT_GT(std::abs(core::wrap_pi(filtered.desired_orientation() - deg2rad(270.0))), 0.0);
  // ... and after 30 s (6 time constants) it has followed to within 0.3 % of the shift.
  for (int k = 0; k < 3000; ++k) filtered.update(seen(1.0, 1.0, kUpwind, 0.3, 0.0, 0.5, 300.0), 0.01);
  expect_angle(filtered.desired_orientation(), deg2rad(300.0), deg2rad(0.1));
}

// ---------------------------------------------------------------------------------------------
// Closed loop on paper 2's boat

// The keeper, noting the branches it takes and checking every sail command against eq 12 for
// the apparent wind it saw.
struct Checked {
  PositionKeeping pk;
  std::set<PositionBranch> seen_branches;
  double worst_sail_excess = -1.0;  // max over updates of |sail| - delta_s,M (<= 0 when in range)
  int wrong_side = 0;
  boat::Command update(const boat::Observation& o, double dt) {
    const boat::Command c = pk.update(o, dt);
    seen_branches.insert(pk.branch());
    const double psi_aw = control::apparent_wind_toward(o);
    // Step 4's luffing sheet is paid out to delta_s,max on purpose; every other command is a
    // sail angle within eq 12.
    if (pk.branch() != PositionBranch::kUpwindStop)
      worst_sail_excess = std::max(worst_sail_excess, std::abs(c.sail_rad) - control::sail_limit(psi_aw, {}));
    if (c.sail_rad != 0.0 && core::sign(c.sail_rad) != control::boom_side(psi_aw)) ++wrong_side;
    return c;
  }
};

struct ClosedLoop {
  std::set<PositionBranch> branches;
  double worst_sail_excess;
  int wrong_side;
  double final_distance;
  double worst_plant_sail_excess;  // the plant's sail against eq 12, from the recording
};

std::string fmt_initial(const char* key, double value) { return fmt::format("initial.{}={}", key, value); }

ClosedLoop run_case(double north, double east, const std::vector<std::string>& wind) {
  std::vector<std::string> o = {fmt_initial("north_m", north), fmt_initial("east_m", east),
                                fmt_initial("heading_deg", core::rad2deg(std::atan2(-east, -north)))};
  o.insert(o.end(), wind.begin(), wind.end());
  const auto sc = io::load_scenario("position_keeping", o);
  const auto& P = sc.boat.get<m3::Params>();
  Checked ctl{PositionKeeping(sc.controller.get<PositionKeepingParams>()), {}};
  const m3::Model m(P);
  const env::Environment env(sc.wind, sc.current, sc.run.duration_s, m3::wind_heights(m), sc.seed);
  const auto r = sim::simulate(m, m3::State{north, east, std::atan2(-east, -north), 0, 0, 0}, ctl, env, sc.run);
  EXPECT_FALSE(r.failed) << r.failure;
  double plant = -1.0;
  for (const auto& row : r.recording.rows) {
    const double psi_aw = control::apparent_wind_toward(row.obs);
    plant = std::max(plant, std::abs(row.obs.sail_rad) - control::sail_limit(psi_aw, {}));
  }
  return {ctl.seen_branches, ctl.worst_sail_excess, ctl.wrong_side,
          std::hypot(r.final_state.x, r.final_state.y), plant};
}

// Branches reached by whole runs: from 60 m downwind the boat tacks up to the target and stops
// head to wind; from 60 m upwind it runs down and goes round the target to arrive upwind.
// Throughout, every sail command lies in eq 12's range for the wind it was computed from, boom
// to leeward (1e-12 rad: the limit is recomputed from the same observation), and so does the
// plant's sail. Case 5's gusty, veering wind exercises both sides.
TEST(PositionKeeping, ClosedLoopBranchesAndSailWithinEq12) {
  const std::vector<std::string> case5 = {"wind.speed_amplitude_mps=5", "wind.from_amplitude_deg=15"};
  const auto downwind = run_case(0.0, 60.0, case5);
  EXPECT_TRUE(downwind.branches.count(PositionBranch::kTack));
  EXPECT_TRUE(downwind.branches.count(PositionBranch::kUpwindStop));
  const auto upwind = run_case(0.0, -60.0, case5);
  EXPECT_TRUE(upwind.branches.count(PositionBranch::kDirect));
  EXPECT_TRUE(upwind.branches.count(PositionBranch::kGoRound));
  EXPECT_TRUE(upwind.branches.count(PositionBranch::kUpwindStop));
  for (const auto* r : {&downwind, &upwind}) {
    EXPECT_LE(r->worst_sail_excess, 1e-12);
    EXPECT_EQ(r->wrong_side, 0);
    EXPECT_LE(r->worst_plant_sail_excess, 1e-12);
    EXPECT_LT(r->final_distance, 7.0);  // and it is holding the target at the end
  }
  std::set<PositionBranch> all = downwind.branches;
  all.insert(upwind.branches.begin(), upwind.branches.end());
  RecordProperty("branches_seen", std::to_string(all.size()));
}

}  // namespace
}  // namespace leeway
