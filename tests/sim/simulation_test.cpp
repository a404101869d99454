#include "leeway/sim/simulate.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"

namespace leeway {
namespace fake {

// A one-dimensional "boat" for testing the loop alone: x' = v, v' = a + rudder, where a is a
// constant acceleration. It reports NaN beyond nan_beyond and "capsizes" beyond capsize_beyond.
struct Params {
  double a = 0.0;
  double nan_beyond = std::numeric_limits<double>::infinity();
  double capsize_beyond = std::numeric_limits<double>::infinity();
};
struct State {
  double x, v;
};
class Model {
 public:
  using Params = fake::Params;
  using State = fake::State;
  explicit Model(Params p = {}) : p_(p) {}
  const Params& params() const { return p_; }

 private:
  Params p_;
};
State deriv(const Model& m, const State& s, const boat::Command& c, const env::Environment&, double) {
  if (s.x > m.params().nan_beyond) return {std::nan(""), 0.0};
  return {s.v, m.params().a + c.rudder_rad};
}
double wind_height(const Model&, const State&) { return 10.0; }
std::vector<double> wind_heights(const Model&) { return {10.0}; }
boat::Observation observe(const Model&, double t, const State& s, const boat::Command&,
                          const env::EnvSample&) {
  boat::Observation o;
  o.t_s = t;
  o.north_m = s.x;
  o.surge_mps = s.v;
  return o;
}
boat::ForceBreakdown force_breakdown(const Model& m, const State&, const boat::Command& c, const env::EnvSample&) {
  boat::ForceBreakdown b;
  b.n_dof = 1;
  b.dofs[0] = {"surge", "N"};
  b.add("push", {m.params().a, 0, 0, 0});
  b.add("rudder", {c.rudder_rad, 0, 0, 0});
  return b;
}
State initial_state(const Model&, const boat::InitialConditions& ic, const core::Vec2&) {
  return {ic.north_m, ic.surge_mps};
}
std::string check(const Model& m, const State& s) {
  return s.x > m.params().capsize_beyond ? "capsized for the test" : "";
}
constexpr boat::StateField kFields[] = {{"x_m", "position"}, {"v_mps", "speed"}};
std::span<const boat::StateField> state_fields(const Model&) { return kFields; }
static_assert(boat::BoatModel<Model>);

}  // namespace fake

namespace {

// Records when it was called and what it saw; asks for a rudder equal to its call count.
struct CountingController {
  std::vector<double> times;
  boat::Command update(const boat::Observation& o, double) {
    times.push_back(o.t_s);
    return {static_cast<double>(times.size()), 0.0};
  }
};

env::Environment still_air() {
  env::NorsokWindParams w;
  w.U_m10 = 0.0;
  w.gusts = false;
  return env::Environment(w, {}, 10.0, {10.0}, 1);
}

sim::RunSettings settings(double duration, double dt, double control_dt, double record_dt) {
  sim::RunSettings rs;
  rs.duration_s = duration;
  rs.dt_s = dt;
  rs.control_dt_s = control_dt;
  rs.record_dt_s = record_dt;
  return rs;
}

TEST(Simulation, ControlRunsAtItsOwnRateAndRecordsAtTheirsWithExactTimes) {
  const auto env = still_air();
  CountingController ctl;
  const auto r = sim::simulate(fake::Model(), fake::State{0, 0}, ctl, env, settings(1.0, 0.01, 0.1, 0.05));
  ASSERT_FALSE(r.failed);
  ASSERT_EQ(ctl.times.size(), 11u);  // t = 0, 0.1, ..., 1.0
  for (std::size_t i = 0; i < ctl.times.size(); ++i) EXPECT_EQ(ctl.times[i], 0.01 * (10 * i));
  ASSERT_EQ(r.recording.rows.size(), 21u);  // t = 0, 0.05, ..., 1.0
  EXPECT_EQ(r.recording.rows.back().obs.t_s, 0.01 * 100);  // t0 + k dt, not a running sum
}

// Zero-order hold: with x'' = command held over each 0.1 s interval, RK4 integrates each
// interval's constant acceleration exactly, so x(1) is the sum of the piecewise parabolas.
TEST(Simulation, CommandsAreHeldBetweenControlUpdates) {
  const auto env = still_air();
  CountingController ctl;
  const auto r = sim::simulate(fake::Model(), fake::State{0, 0}, ctl, env, settings(1.0, 0.01, 0.1, 0.1));
  double x = 0, v = 0;
  for (int i = 1; i <= 10; ++i) {  // the i-th command (value i) acts over [0.1 (i-1), 0.1 i]
    x += v * 0.1 + 0.5 * i * 0.01;
    v += i * 0.1;
  }
  EXPECT_NEAR(r.final_state.x, x, 1e-12);
  EXPECT_NEAR(r.final_state.v, v, 1e-12);
  // The recorded command is the one in force at that time.
  EXPECT_EQ(r.recording.rows[3].command.rudder_rad, 4.0);
}

TEST(Simulation, NanStopsTheRunSayingWhenAndKeepsTheRecording) {
  const auto env = still_air();
  CountingController ctl;
  const fake::Model m({.a = 2.0, .nan_beyond = 1.0});  // x = t^2 (plus the rudder's push) crosses 1 before t = 1
  const auto r = sim::simulate(m, fake::State{0, 0}, ctl, env, settings(10.0, 0.01, 0.1, 0.1));
  ASSERT_TRUE(r.failed);
  EXPECT_NE(r.failure.find("NaN"), std::string::npos) << r.failure;
  EXPECT_GT(r.failure_time_s, 0.3);
  EXPECT_LT(r.failure_time_s, 1.0);
  ASSERT_FALSE(r.recording.rows.empty());
  EXPECT_LE(r.recording.rows.back().obs.t_s, r.failure_time_s);
  EXPECT_TRUE(std::isfinite(r.final_state.x));  // the last sound state
}

TEST(Simulation, ModelCheckStopsTheRunWithItsReason) {
  const auto env = still_air();
  CountingController ctl;
  const fake::Model m({.a = 2.0, .capsize_beyond = 0.5});
  const auto r = sim::simulate(m, fake::State{0, 0}, ctl, env, settings(10.0, 0.01, 0.1, 0.1));
  ASSERT_TRUE(r.failed);
  EXPECT_EQ(r.failure, "capsized for the test");
  EXPECT_LE(r.final_state.x, 0.5);
}

TEST(Simulation, BadSettingsAreRejected) {
  const auto env = still_air();
  CountingController ctl;
  EXPECT_THROW(sim::simulate(fake::Model(), fake::State{0, 0}, ctl, env, settings(1.0, 0.01, 0.015, 0.1)),
               core::InputError);
  EXPECT_THROW(sim::simulate(fake::Model(), fake::State{0, 0}, ctl, env, settings(1.0, 0.0, 0.1, 0.1)),
               core::InputError);
}

}  // namespace
}  // namespace leeway
