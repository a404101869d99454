// The simulator reuses the derivative that wille4dof::observe computes (for the surge
// acceleration) as the next RK4 step's first stage when nothing it depends on changed, and skips
// the observation of an open-loop controller: neither may move a bit of the trajectory. Checked
// against a plain loop of observe, update and rk4_step that computes everything.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/sim/boat_simulator.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;

// Rudder from the observation, boom held: the case where only the rudder's lag rate changes.
struct RudderOnly {
  struct Memory {};
  boat::Command update(const boat::Observation& o, double) const {
    return {-0.8 * o.yaw_rate_rps - 0.2 * core::wrap_pi(o.heading_rad - 0.3), -0.4};
  }
  Memory memory() const { return {}; }
  void restore(const Memory&) {}
};

// Both setpoints from the observation: the first stage must be recomputed.
struct RudderAndSail {
  struct Memory {};
  boat::Command update(const boat::Observation& o, double) const {
    return {-0.8 * o.yaw_rate_rps - 0.2 * core::wrap_pi(o.heading_rad - 0.3), -0.4 + 0.3 * o.roll_rad};
  }
  Memory memory() const { return {}; }
  void restore(const Memory&) {}
};

// Paper 1's wind of 5 m/s from 310 deg with its gusts, for `duration_s`, and run settings with
// dt = 0.01 s.
env::Environment gusty_wind(const w4::Model& m, double duration_s) {
  env::NorsokWindParams w;
  w.U_m10 = 5.0;
  w.from_rad = core::deg2rad(310.0);
  return env::Environment(w, {}, duration_s, w4::wind_heights(m), 3);
}
sim::RunSettings settings(double duration_s, double control_dt_s, double record_dt_s) {
  sim::RunSettings rs;
  rs.duration_s = duration_s;
  rs.dt_s = 0.01;
  rs.control_dt_s = control_dt_s;
  rs.record_dt_s = record_dt_s;
  return rs;
}

template <class Ctl>
void expect_same_as_plain_loop(Ctl ctl) {
  const auto& m = testing::paper1_boat();
  const env::Environment env = gusty_wind(m, 20.0);
  const sim::RunSettings rs = settings(20.0, 0.05, 0.1);
  const w4::State x0{0, 0, core::deg2rad(5.0), 0.0, 2.5, 0.1, 0.0, 0.0, 0.0, -0.4};
  const auto r = sim::simulate(m, x0, ctl, env, rs);
  ASSERT_FALSE(r.failed) << r.failure;

  w4::State x = x0;
  boat::Command c{};
  for (long k = 0; k < 2000; ++k) {
    const double t = static_cast<double>(k) * rs.dt_s;
    if (k % 5 == 0) c = ctl.update(w4::observe(m, t, x, c, env.sample(t, w4::wind_height(m, x))), rs.control_dt_s);
    x = sim::rk4_step([&](double ts, const w4::State& s) { return w4::deriv(m, s, c, env, ts); }, t, x, rs.dt_s);
  }
  EXPECT_GT(std::hypot(x.x, x.y), 20.0);  // the boat sailed
  EXPECT_EQ(std::memcmp(&x, &r.final_state, sizeof x), 0)
      << "north " << x.x << " vs " << r.final_state.x << ", roll " << x.phi << " vs " << r.final_state.phi;
  // The last row's acceleration is the plain observation's.
  const double t_end = 20.0;
  const auto o = w4::observe(m, t_end, x, c, env.sample(t_end, w4::wind_height(m, x)));
  EXPECT_EQ(r.recording.rows.back().obs.surge_accel_mps2, o.surge_accel_mps2);
}

TEST(K1Reuse, OpenLoopTrajectoryIsBitIdentical) {
  expect_same_as_plain_loop(control::OpenLoop({core::deg2rad(2.0), -0.4}));
}
TEST(K1Reuse, RudderOnlyControlTrajectoryIsBitIdentical) { expect_same_as_plain_loop(RudderOnly{}); }
TEST(K1Reuse, RudderAndSailControlTrajectoryIsBitIdentical) { expect_same_as_plain_loop(RudderAndSail{}); }

// The case that must fail: an observation at the start, then a reset to another start at the same
// time, command and environment. Its kept derivative is the old start's, and the step must not
// use it: the simulator steps exactly as a fresh one from the new start, which the old k1 would
// not give.
TEST(K1Reuse, ADerivativeKeptAtAnotherStateIsNotReused) {
  const auto& m = testing::paper1_boat();
  const env::Environment env = gusty_wind(m, 1.0);
  const sim::RunSettings rs = settings(1.0, 0.01, 0.01);
  const w4::State x0{0, 0, core::deg2rad(5.0), 0.0, 2.5, 0.1, 0.0, 0.0, 0.0, -0.4};
  w4::State x1 = x0;
  x1.u = 3.0;
  const boat::Command c{0.1, -0.6};

  sim::BoatSimulator<w4::Model> reset_one(m, env, x0, rs, nullptr);
  reset_one.observation();  // keeps the derivative at x0
  const auto a1 = core::to_array(x1);
  reset_one.reset(reset_one.seed(), a1);
  reset_one.step(c);
  sim::BoatSimulator<w4::Model> fresh(m, env, x1, rs, nullptr);
  fresh.step(c);
  const auto got = reset_one.state(), want = fresh.state();
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(std::memcmp(got.data(), want.data(), got.size_bytes()), 0) << "surge " << got[4] << " vs " << want[4];

  // The old start's derivative as k1 gives another step: the comparison above would see it.
  const auto rhs = [&](double ts, const w4::State& s) { return w4::deriv(m, s, c, env, ts); };
  const auto stale = core::to_array(sim::rk4_step_from(rhs, 0.0, x1, rs.dt_s, rhs(0.0, x0)));
  EXPECT_NE(std::memcmp(stale.data(), want.data(), want.size_bytes()), 0);
}

}  // namespace
}  // namespace leeway
