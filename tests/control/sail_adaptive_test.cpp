#include "leeway/control/sail_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"

namespace leeway {
namespace {

using control::adaptive_sail;
using control::boom_side;
using control::optimal_sail;
using control::sail_limit;
using control::sail_limit_with_margin;
using control::SailAdaptiveParams;
using core::deg2rad;
using core::kPi;

// What a controller is told, in the observation's terms: the apparent wind blowing TOWARD psi_aw
// off the bow (paper 2) is reported as coming FROM psi_aw + pi; the true wind likewise.
boat::Observation seen(double psi_aw, double psi_tw, double vdot, double sail) {
  boat::Observation o;
  o.apparent_wind_angle_rad = core::wrap_pi(psi_aw + kPi);
  o.true_wind_from_rad = core::wrap_2pi(psi_tw + kPi);
  o.surge_accel_mps2 = vdot;
  o.sail_rad = sail;
  return o;
}

// ---------------------------------------------------------------------------------------------
// The pieces: directions, boom side, eq 12's limit, eq 15, eq 16's margin

TEST(SailAdaptive, ReadsPaper2sWindDirectionsFromTheObservation) {
  for (double psi : {0.3, -2.0, 3.0, -0.01}) {
    const auto o = seen(psi, psi, 0, 0);
    EXPECT_NEAR(control::apparent_wind_toward(o), psi, 1e-12);
    EXPECT_NEAR(control::true_wind_toward(o), psi, 1e-12);
  }
}

// The boom goes to leeward: -sign(psi_aw). Apparent wind blowing toward starboard (from port):
// boom to starboard (-); toward port (from starboard): boom to port (+), as boat/command.hpp
// says; exactly along the boat: port, as documented.
TEST(SailAdaptive, BoomSideIsMinusSignOfPsiAw) {
  EXPECT_EQ(boom_side(0.5), -1.0);
  EXPECT_EQ(boom_side(3.1), -1.0);
  EXPECT_EQ(boom_side(-0.5), 1.0);
  EXPECT_EQ(boom_side(-3.1), 1.0);
  EXPECT_EQ(boom_side(0.0), 1.0);
}

// delta_s,M = min(|pi - |psi_aw||, delta_s,max) (eq 12) at hand values.
TEST(SailAdaptive, Eq12LimitAtHandValues) {
  const SailAdaptiveParams p;  // delta_s,max = pi/2 (to ten digits: compare with the field)
  EXPECT_NEAR(p.sail_max_rad, kPi / 2, 1e-9);
  EXPECT_EQ(sail_limit(0.0, p), p.sail_max_rad);                // running: sail_max binds
  EXPECT_NEAR(sail_limit(kPi, p), 0.0, 1e-12);                  // head to wind: luffing only
  EXPECT_NEAR(sail_limit(-kPi, p), 0.0, 1e-12);
  EXPECT_NEAR(sail_limit(2 * kPi / 3, p), kPi / 3, 1e-12);      // close reach
  EXPECT_NEAR(sail_limit(-2 * kPi / 3, p), kPi / 3, 1e-12);
  EXPECT_EQ(sail_limit(kPi / 3, p), p.sail_max_rad);            // 2 pi/3 > pi/2
  SailAdaptiveParams narrow = p;
  narrow.sail_max_rad = 0.5;
  EXPECT_NEAR(sail_limit(2 * kPi / 3, narrow), 0.5, 1e-12);
  // eq 16's delta_s^lim = max(delta_s,M - eps_delta_s, 0), eps_delta_s = pi/36
  EXPECT_NEAR(p.eps_delta_s_rad, kPi / 36, 1e-9);
  EXPECT_NEAR(sail_limit_with_margin(2 * kPi / 3, p), kPi / 3 - kPi / 36, 1e-9);
  EXPECT_EQ(sail_limit_with_margin(kPi - 0.05, p), 0.0);  // 0.05 < pi/36: clipped at zero
}

// delta_s^opt = pi/2 (cos(psi_tw - theta_bar) + 1)/2 (eq 15): fully out running before the wind,
// sheeted hard in head to wind, half out on a beam reach, on either side.
TEST(SailAdaptive, Eq15OptimalAngleAtHandValues) {
  for (double psi_tw : {0.0, kPi / 2, -2.5}) {
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw), kPi / 2, 1e-12);               // running
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw + kPi), 0.0, 1e-12);             // head to wind
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw + kPi / 2), kPi / 4, 1e-12);     // beam reach
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw - kPi / 2), kPi / 4, 1e-12);
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw + kPi / 3), 3 * kPi / 8, 1e-12); // broad reach
    EXPECT_NEAR(optimal_sail(psi_tw, psi_tw + 3 * kPi / 4),                  // close hauled
                kPi / 4 * (1 - std::sqrt(0.5)), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Eqs 13-17

// Eq 13: delta_s*' = -k_s (vdot* - vdot) sign(delta_s), read as the rate of |delta_s|; eq 14:
// delta_s* = max(|delta_s| + delta_s*' dt, 0). Hand values with k_s = 5, dt = 0.01 s, apparent
// wind from starboard (psi_aw = -2.0, limit pi - 2 = 1.14).
TEST(SailAdaptive, Eqs13To17AtHandValues) {
  const SailAdaptiveParams p;
  const double psi_aw = -2.0, psi_tw = 0.4, theta_bar = psi_tw + kPi / 2;  // beam reach: opt = pi/4
  // Faster than wanted (vdot 0.5 > vdot* 0.2): rate +1.5 rad/s, ease 0.015 rad (eq 17).
  EXPECT_NEAR(adaptive_sail(seen(psi_aw, psi_tw, 0.5, 0.3), 0.2, theta_bar, 0.01, p), 0.315, 1e-12);
  // ... the same boat on the other tack: the same angle, boom to starboard.
  EXPECT_NEAR(adaptive_sail(seen(-psi_aw, psi_tw, 0.5, -0.3), 0.2, theta_bar, 0.01, p), -0.315, 1e-12);
  // Slower than wanted (vdot* 1.0 > vdot 0.5): rate -2.5 rad/s gives 0.275, but eq 16 takes at
  // least min(opt, lim) = min(pi/4, 1.14 - pi/36) = pi/4.
  EXPECT_NEAR(adaptive_sail(seen(psi_aw, psi_tw, 0.5, 0.3), 1.0, theta_bar, 0.01, p), kPi / 4, 1e-12);
  // Speeding up from a sail let out wider than opt: sheet in at the rate, 1.0 - 0.025.
  EXPECT_NEAR(adaptive_sail(seen(psi_aw, psi_tw, 0.5, 1.0), 1.0, theta_bar, 0.01, p), 0.975, 1e-12);
  // Easing past the wind limit stops at it (eq 17's min with delta_s,M).
  EXPECT_NEAR(adaptive_sail(seen(psi_aw, psi_tw, 10.0, 1.1), 0.0, theta_bar, 0.01, p), kPi - 2.0, 1e-12);
  // Close to the wind eq 16's margin binds instead of opt: psi_aw = 2.9 gives delta_s,M = 0.24,
  // lim = 0.24 - pi/36; running (opt = pi/2) the sail is held at lim, boom to starboard.
  EXPECT_NEAR(adaptive_sail(seen(2.9, psi_tw, 0.0, 0.0), 1.0, psi_tw, 0.01, p),
              -(kPi - 2.9 - kPi / 36), 1e-12);
  // eq 14's max(., 0): a large rate cannot make the magnitude negative.
  EXPECT_NEAR(adaptive_sail(seen(psi_aw, psi_tw, -5.0, 0.01), 5.0, psi_tw + kPi, 0.1, p), 0.0, 1e-12);
}

// The magnitude never leaves eq 12's [0, delta_s,M], the boom is always to leeward, and each
// branch keeps its promise: speeding up (wanting more acceleration than there is) never below
// min(|delta_opt|, delta_lim); slowing down never below where the sail already was (up to the
// limit), and the further the larger the excess acceleration, the gain or the period (how far
// exactly is Eqs13To17AtHandValues' and SlowDownEasesTowardTheLimit's). Random observations,
// gains, periods and limits.
TEST(SailAdaptive, PropertyMagnitudeWithinEq12AndBranchesKeepTheirPromise) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ang(-kPi, kPi), acc(-3.0, 3.0), sail(-2.0, 2.0),
      gain(0.1, 20.0), smax(0.3, kPi), eps(0.0, 0.3);
  const double dts[] = {0.01, 0.1, 1.0};
  int speed_up = 0, slow_down = 0;
  for (int i = 0; i < 50000; ++i) {
    SailAdaptiveParams p;
    p.k_s = gain(rng);
    p.sail_max_rad = smax(rng);
    p.eps_delta_s_rad = eps(rng);
    const double psi_aw = ang(rng), psi_tw = ang(rng), theta_bar = ang(rng);
    const double vdot = acc(rng), vdot_star = acc(rng), dt = dts[i % 3];
    const auto o = seen(psi_aw, psi_tw, vdot, sail(rng));
    const double ds = adaptive_sail(o, vdot_star, theta_bar, dt, p);
    const double psi = control::apparent_wind_toward(o);
    const double M = std::min(std::abs(kPi - std::abs(psi)), p.sail_max_rad);
    ASSERT_GE(std::abs(ds), 0.0);
    ASSERT_LE(std::abs(ds), M) << i;
    if (ds != 0.0) {
      ASSERT_EQ(core::sign(ds), boom_side(psi)) << i;
    }
    if (vdot_star >= vdot) {
      ++speed_up;
      const double floor = std::min(std::abs(optimal_sail(psi_tw, theta_bar)), std::max(M - p.eps_delta_s_rad, 0.0));
      ASSERT_GE(std::abs(ds), floor - 1e-12) << i;  // 1e-12: psi_tw's round trip through "from"
    } else {
      ++slow_down;
      ASSERT_GE(std::abs(ds), std::min(std::abs(o.sail_rad), M)) << i;
      if (std::abs(o.sail_rad) < M) {
        ASSERT_GT(std::abs(ds), std::abs(o.sail_rad)) << i;  // it did ease
      }
      // more excess acceleration, a higher gain or a longer period ease at least as far
      SailAdaptiveParams stronger = p;
      stronger.k_s *= 2.0;
      const auto more = seen(psi_aw, psi_tw, vdot + 0.5, o.sail_rad);
      ASSERT_GE(std::abs(adaptive_sail(more, vdot_star, theta_bar, dt, p)), std::abs(ds)) << i;
      ASSERT_GE(std::abs(adaptive_sail(o, vdot_star, theta_bar, dt, stronger)), std::abs(ds)) << i;
      ASSERT_GE(std::abs(adaptive_sail(o, vdot_star, theta_bar, 2.0 * dt, p)), std::abs(ds)) << i;
    }
  }
  EXPECT_GT(speed_up, 10000);  // both branches were exercised
  EXPECT_GT(slow_down, 10000);
}

// Slowing down, fed back (the plant's sail follows the sheet), the law eases the sail step by
// step toward the luffing limit and stops exactly there.
TEST(SailAdaptive, SlowDownEasesTowardTheLimit) {
  const SailAdaptiveParams p;
  const double psi_aw = 2.2, M = kPi - 2.2;  // 0.94 rad
  double sail = -0.1;
  int steps = 0;
  for (; steps < 1000; ++steps) {
    const double next = adaptive_sail(seen(psi_aw, 0.0, 1.0, sail), 0.0, 0.0, 0.01, p);  // rate 5 rad/s
    ASSERT_LT(next, 0.0);                            // boom to starboard
    ASSERT_GE(std::abs(next), std::abs(sail));       // never sheets in
    ASSERT_LE(std::abs(next), M + 1e-15);
    if (std::abs(next) == std::abs(sail)) break;
    EXPECT_NEAR(std::abs(next) - std::abs(sail), std::min(0.05, M - std::abs(sail)), 1e-12);
    sail = next;
  }
  EXPECT_NEAR(std::abs(sail), M, 1e-12);
  EXPECT_EQ(steps, 17);  // ceil((0.94 - 0.1) / 0.05) steps of 0.05 rad, then it stays
}

// Speeding up, fed back, the law sheets in from wide open toward min(|opt|, lim) and holds it.
TEST(SailAdaptive, SpeedUpSheetsInToTheOptimalAngleAndNoFurther) {
  const SailAdaptiveParams p;
  const double psi_aw = -1.0, psi_tw = 1.0, theta_bar = psi_tw + kPi / 2;  // opt = pi/4
  double sail = kPi / 2;
  for (int k = 0; k < 200; ++k) {
    const double next = adaptive_sail(seen(psi_aw, psi_tw, 0.0, sail), 1.0, theta_bar, 0.01, p);
    ASSERT_GT(next, 0.0);  // boom to port
    ASSERT_GE(next, kPi / 4 - 1e-12);
    ASSERT_LE(next, sail);
    sail = next;
  }
  EXPECT_NEAR(sail, kPi / 4, 1e-12);
}

}  // namespace
}  // namespace leeway
