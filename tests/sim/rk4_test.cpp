#include "leeway/sim/rk4.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

struct Oscillator {
  double x, v;
};

// x'' = -x from (1, 0): the global error of RK4 at t = 10 is O(dt^4).
double oscillator_error(double dt) {
  Oscillator s{1.0, 0.0};
  const auto f = [](double, const Oscillator& o) { return Oscillator{o.v, -o.x}; };
  const int n = static_cast<int>(std::lround(10.0 / dt));
  for (int k = 0; k < n; ++k) s = sim::rk4_step(f, k * dt, s, dt);
  return std::hypot(s.x - std::cos(10.0), s.v + std::sin(10.0));
}

TEST(Rk4, ErrorFallsSixteenfoldWhenTheStepHalvesOnASmoothProblem) {
  const double ratio = oscillator_error(0.1) / oscillator_error(0.05);
  EXPECT_NEAR(ratio, 16.0, 1.0);
}

TEST(Rk4, TimeDependentRightHandSideIsSampledAtTheStages) {
  // x' = t^3 is integrated exactly by RK4 (Simpson's rule is exact for cubics).
  struct X {
    double x;
  };
  const auto f = [](double t, const X&) { return X{t * t * t}; };
  X s{0.0};
  for (int k = 0; k < 4; ++k) s = sim::rk4_step(f, 0.5 * k, s, 0.5);
  EXPECT_NEAR(s.x, 16.0 / 4.0, 1e-12);
}

// The 4-DOF boat: halving dt cuts the error about 16 times. The foil tables are piecewise linear
// in the angle of attack, and a step in which an angle crosses a table node is only second-order
// accurate, so the test perturbs a settled close-hauled boat slightly (yaw rate 1e-3 rad/s) and
// checks that no angle of attack leaves its table interval. The steady part of the motion is
// integrated exactly; the error is that of the perturbation's dynamics (roll, yaw, sway).
TEST(Rk4, FourDofBoatConvergesAtFourthOrder) {
  const auto& m = testing::paper1_boat();
  env::NorsokWindParams w;
  w.U_m10 = 5.0;
  w.from_rad = core::deg2rad(310.0);
  w.gusts = false;
  const env::Environment env(w, {}, 400.0, boat::wille4dof::wind_heights(m), 1);
  control::OpenLoop ctl({core::deg2rad(1.0), core::deg2rad(-5.0)});
  const auto run = [&](boat::wille4dof::State x0, double duration, double dt) {
    sim::RunSettings rs;
    rs.duration_s = duration;
    rs.dt_s = dt;
    rs.control_dt_s = 0.4;
    rs.record_dt_s = 0.4;
    auto r = sim::simulate(m, x0, ctl, env, rs);
    EXPECT_FALSE(r.failed);
    return r;
  };
  boat::wille4dof::State settled =
      run({0, 0, core::deg2rad(6.0), 0.0, 2.6, 0.13, 0.0, 0.0, core::deg2rad(1.0), core::deg2rad(-5.0)},
          300.0, 0.01)
          .final_state;
  settled.x = settled.y = 0.0;
  settled.r += 1e-3;

  // Every angle of attack along the reference run stays inside one table interval (1 deg for the
  // NACA 0015 tables below 27 deg, 5 deg for the sail table).
  const auto ref_run = run(settled, 20.0, 0.0125);
  const auto interval = [](double alpha_rad, double spacing_deg) {
    return std::floor(core::rad2deg(alpha_rad) / spacing_deg);
  };
  const auto f0 = boat::wille4dof::forces(m, settled, {settled.sigma, settled.lambda}, env.sample(0, 5));
  double t = 0.0;
  boat::wille4dof::State s = settled;
  for (int k = 0; k < 1600; ++k, t += 0.0125) {
    const auto f = boat::wille4dof::forces(m, s, {s.sigma, s.lambda}, env.sample(t, boat::wille4dof::wind_height(m, s)));
    ASSERT_EQ(interval(f.keel.alpha, 1.0), interval(f0.keel.alpha, 1.0)) << t;
    ASSERT_EQ(interval(f.rudder.alpha, 1.0), interval(f0.rudder.alpha, 1.0)) << t;
    ASSERT_EQ(interval(f.sail.alpha, 5.0), interval(f0.sail.alpha, 5.0)) << t;
    s = sim::rk4_step([&](double tt, const boat::wille4dof::State& x) {
      return boat::wille4dof::deriv(m, x, {x.sigma, x.lambda}, env.sample(tt, boat::wille4dof::wind_height(m, x)));
    }, t, s, 0.0125);
  }

  const auto ref = ref_run.final_state;
  const auto error = [&](const boat::wille4dof::State& e) {
    return std::hypot(e.x - ref.x, e.y - ref.y) + 10.0 * std::abs(e.psi - ref.psi) +
           10.0 * std::abs(e.phi - ref.phi) + std::abs(e.u - ref.u) + std::abs(e.v - ref.v);
  };
  const double e1 = error(run(settled, 20.0, 0.2).final_state);
  const double e2 = error(run(settled, 20.0, 0.1).final_state);
  const double e3 = error(run(settled, 20.0, 0.05).final_state);
  EXPECT_GT(e1 / e2, 12.0) << e1 << " " << e2 << " " << e3;
  EXPECT_LT(e1 / e2, 22.0) << e1 << " " << e2 << " " << e3;
  EXPECT_GT(e2 / e3, 12.0) << e1 << " " << e2 << " " << e3;
  EXPECT_LT(e2 / e3, 22.0) << e1 << " " << e2 << " " << e3;
}

}  // namespace
}  // namespace leeway
