// Boats stepped in groups (Simulator::step_group, the batch's way): the 3-DOF boat's interleaved
// RK4 stages give each boat the bits of stepping it alone, for an odd batch (a group of four and
// one boat alone), boats under different commands, at different times, finished or failed, and
// with the built-in controller; the 4-DOF boat (no group derivative) steps one after the other.

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/boat/boat_group.hpp"
#include "leeway/boat/melin3dof.hpp"
#include "leeway/core/rng.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/batch_simulator.hpp"
#include "leeway/sim/rk4.hpp"
#include "support/gusty_3dof.hpp"

namespace leeway::sim {
namespace {

template <class T>
bool same_bits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }
using testing::same_bits;

// Commanded every 5 integration steps, so that a group step integrates several times.
Scenario gusty_groups() { return testing::gusty_3dof(4.0, 0.05); }


// Boat k's command at period i: different for every boat and period, the rudder past its limit
// and the sheet past the wind's at times (the saturated and the along-the-wind branches).
boat::Command command_of(std::size_t k, int i) {
  const double kk = static_cast<double>(k);
  return {0.9 * std::sin(0.2 * i + kk), 1.6 * std::abs(std::cos(0.07 * i * (kk + 1.0)))};
}

// Batch of 6 against 6 single simulators, bit for bit at every period: boat 2 in another wind,
// boat 3 failing at its start (too fast), boat 4 starting elsewhere; boat 1 is reset with another
// seed halfway, so that groups join boats at different times. Boat 3 out, five run: a group of
// four and one alone. `seed_shift` gives the singles other
// seeds (the case that must fail).
::testing::AssertionResult batch_matches_singles(const Scenario& sc, bool builtin, std::uint64_t seed_shift = 0) {
  constexpr std::size_t n = 6;
  std::vector<BatchBoat> boats(n);
  for (std::size_t k = 0; k < n; ++k) boats[k].seed = 21 + 5 * k;
  boats[2].wind_speed_mps = 4.0;
  boats[2].wind_from_rad = 300.0 * std::numbers::pi / 180.0;
  BatchSimulator batch(sc, boats);
  const auto start = batch.boat(0).state();
  boats[3].initial_state.assign(start.begin(), start.end());
  boats[3].initial_state[3] = 90.0;  // forward speed (both boats' fourth value is a speed)
  boats[3].initial_state[4] = 90.0;
  boats[4].initial_state.assign(start.begin(), start.end());
  boats[4].initial_state[0] += 5.0;
  batch.reset(3, boats[3]);
  batch.reset(4, boats[4]);

  std::vector<std::unique_ptr<Simulator>> singles;
  for (std::size_t k = 0; k < n; ++k) {
    Scenario one = sc;
    one.seed = boats[k].seed + seed_shift;
    if (k == 2) {
      auto& w = std::get<env::NorsokWindParams>(one.wind);
      w.U_m10 = 4.0;
      w.from_rad = 300.0 * std::numbers::pi / 180.0;
    }
    singles.push_back(make_simulator(one));
    if (!boats[k].initial_state.empty()) singles.back()->reset(one.seed, boats[k].initial_state);
  }
  const std::size_t ns = batch.state_size();
  std::vector<double> cmd(2 * n), obs(n * kObservationSize), st(n * ns), t(n);
  int period = 0;
  while (!batch.all_done()) {
    if (period == 30) {
      batch.reset(1, std::uint64_t{99});
      singles[1]->reset(99 + seed_shift);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const auto c = command_of(k, period);
      cmd[2 * k] = c.rudder_rad;
      cmd[2 * k + 1] = c.sail_rad;
      if (singles[k]->done()) continue;
      if (builtin) singles[k]->step();
      else singles[k]->step(c);
    }
    if (builtin) batch.step();
    else batch.step(cmd);
    ++period;
    batch.observations(obs);
    batch.states(st);
    batch.times(t);
    for (std::size_t k = 0; k < n; ++k) {
      double one[kObservationSize];
      observation_to_values(singles[k]->observation(), one);
      if (!same_bits(one, &obs[k * kObservationSize], kObservationSize) ||
          !same_bits(singles[k]->state().data(), &st[k * ns], ns) || singles[k]->time() != t[k] ||
          singles[k]->status() != batch.status(k))
        return ::testing::AssertionFailure() << "boat " << k << " differs at period " << period;
    }
  }
  if (batch.status(3) != Status::kFailed) return ::testing::AssertionFailure() << "boat 3 should fail at its start";
  // Boat 1 started again at period 30, so it still runs when the others have finished.
  if (period <= std::lround(sc.run.duration_s / sc.run.control_dt_s) + 1)
    return ::testing::AssertionFailure() << "boat 1's reset did not take";
  return ::testing::AssertionSuccess();
}

TEST(GroupStep, OddBatchOf3DofBoatsEqualsSingleRunsBitForBit) {
  const Scenario sc = gusty_groups();
  EXPECT_TRUE(batch_matches_singles(sc, false));
  EXPECT_TRUE(batch_matches_singles(sc, true));
}

TEST(GroupStep, SinglesOfOtherSeedsDiffer) {
  // The must-fail case: the comparison sees a boat that is not its single run.
  const Scenario sc = gusty_groups();
  EXPECT_FALSE(batch_matches_singles(sc, false, 1));
}

TEST(GroupStep, FourDofBoatsFallBackToOneAfterTheOther) {
  EXPECT_TRUE(batch_matches_singles(io::load_scenario("course_control", {"run.duration_s=2"}), false));
}

TEST(GroupStep, RefusesSpansOfDifferentSizesBeforeStepping) {
  const Scenario sc = gusty_groups();
  auto a = make_simulator(sc), b = make_simulator(sc);
  Simulator* group[] = {a.get(), b.get()};
  const boat::Command c{0.0, 0.5};
  const boat::Command* one[] = {&c};
  EXPECT_THROW(a->step_group(group, one), std::invalid_argument);
  EXPECT_EQ(a->step_index(), 0);
  const boat::Command* two[] = {&c, &c};
  a->step_group(group, two);  // must work: two boats, two commands (stepped one after the other)
  EXPECT_EQ(b->step_index(), 5);
}

// deriv_group against deriv on each boat, over states, commands and winds drawn at random (the
// apparent wind from every side, sheets past the wind's limit, a current), and with the wind
// exactly ahead (Wy = +0 and -0: the sign of psi_aw).
TEST(GroupStep, GroupDerivativeIsEachBoatsDerivative) {
  using namespace boat::melin3dof;
  constexpr std::size_t G = boat::kGroupSize;
  const Model m(Params{0.03, 40, 6000, 200, 1500, 0.5, 0.5, 2, 300, 400, 0.2, 0.5, 1.5, 1.0});
  core::Rng rng = core::make_rng(7, 0);
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * core::uniform01(rng); };
  for (int i = 0; i < 2000; ++i) {
    std::array<State, G> s;
    std::array<boat::Command, G> c;
    std::array<env::EnvSample, G> e;
    for (std::size_t j = 0; j < G; ++j) {
      s[j] = {u(-50, 50), u(-50, 50), u(-7, 7), u(-3, 6), u(-2, 2), u(-1, 1)};
      c[j] = {u(-1, 1), u(-2, 2)};
      e[j] = {{u(-12, 12), u(-12, 12)}, {u(-1, 1), u(-1, 1)}};
    }
    if (i == 0) {  // dead ahead, either sign of zero
      s[0] = {0, 0, 0, 0, 0, 0};
      s[1] = s[0];
      e[0] = {{-5.0, 0.0}, {0.0, 0.0}};
      e[1] = {{-5.0, -0.0}, {0.0, 0.0}};
    }
    const auto group = deriv_group(m, s, c, e);
    for (std::size_t j = 0; j < G; ++j) ASSERT_TRUE(same_bits(group[j], deriv(m, s[j], c[j], e[j]))) << i << " " << j;
    // The must-fail case: two boats' commands swapped are other derivatives.
    if (i == 1) {
      std::swap(c[0], c[1]);
      EXPECT_FALSE(same_bits(deriv_group(m, s, c, e)[0], group[0]));
    }
  }
}

// rk4_steps of two systems is rk4_step of each, at their own times and steps.
TEST(GroupStep, GroupRk4IsEachSystemsRk4) {
  struct X {
    double a, b;
  };
  const auto f = [](double t, const X& x) { return X{std::sin(t) * x.b, -x.a + 0.1 * t}; };
  const auto f2 = [&](const std::array<double, 2>& t, const std::array<X, 2>& x) {
    return std::array{f(t[0], x[0]), f(t[1], x[1])};
  };
  const std::array x{X{1.0, 0.5}, X{-0.3, 2.0}};
  const auto both = rk4_steps(f2, std::array{0.7, 3.1}, x, std::array{0.01, 0.05});
  EXPECT_TRUE(same_bits(both[0], rk4_step(f, 0.7, x[0], 0.01)));
  EXPECT_TRUE(same_bits(both[1], rk4_step(f, 3.1, x[1], 0.05)));
  EXPECT_FALSE(same_bits(both[1], rk4_step(f, 3.1, x[1], 0.01)));  // must fail: another step
}

}  // namespace
}  // namespace leeway::sim
