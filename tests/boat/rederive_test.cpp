// wille4dof::rederive_for_command: the derivative an observation kept, rederived for another
// command, is deriv under that command bit for bit (the simulator integrates it as RK4's first
// stage in place of deriv), for random states, winds, currents and commands of every kind, on
// paper 1's boat and on the preset with residuary resistance. It is no substitute for deriv at
// another state: that is why the simulator checks the state bit for bit first.

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "leeway/io/scenario_loader.hpp"
#include "test_boat.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_bits(const w4::StateDot& a, const w4::StateDot& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
// Member by member: FoilLoad has padding before its Vec4.
bool same_bits(const w4::FoilLoad& a, const w4::FoilLoad& b) {
  bool same = same_bits(a.V, b.V) && same_bits(a.beta, b.beta) && same_bits(a.alpha, b.alpha) &&
              same_bits(a.lift, b.lift) && same_bits(a.drag, b.drag);
  for (int i = 0; i < 4; ++i) same = same && same_bits(a.F[i], b.F[i]);
  return same;
}

// How the command changes between the observation and the step.
enum class Change { kBoth, kRudderOnly, kSailOnly, kSailSaturatedBothTimes, kNone };
constexpr Change kChanges[] = {Change::kBoth, Change::kRudderOnly, Change::kSailOnly,
                               Change::kSailSaturatedBothTimes, Change::kNone};

struct Draw {
  w4::State s;
  env::EnvSample e;
  boat::Command from, to, then;  // the observation's command, the step's, and a third
};

// States, samples and commands over and beyond what a run meets: setpoints up to 1.5 times the
// actuators' limits, so about a third of them saturate.
class Draws {
 public:
  explicit Draws(const w4::Params& p) : p_(p) {}

  Draw next(Change change) {
    Draw d;
    d.s = {u(-500, 500), u(-500, 500), u(-0.6, 0.6), u(-7, 7), u(-1, 5),
           u(-1.5, 1.5), u(-0.5, 0.5), u(-0.5, 0.5), u(-1, 1) * p_.sigma_sat, u(-1, 1) * p_.lambda_sat};
    d.e.wind_n = {u(-15, 15), u(-15, 15)};
    d.e.current_n = {u(-1, 1), u(-1, 1)};
    d.from = command();
    d.to = command();
    d.then = command();
    switch (change) {
      case Change::kBoth: break;
      case Change::kRudderOnly: d.to.sail_rad = d.from.sail_rad; break;
      case Change::kSailOnly: d.to.rudder_rad = d.from.rudder_rad; break;
      case Change::kSailSaturatedBothTimes: {
        const double side = u(-1, 1) < 0 ? -1.0 : 1.0;  // the same limit both times: the same lag rate
        d.from.sail_rad = side * p_.lambda_sat * u(1.01, 2);
        d.to.sail_rad = side * p_.lambda_sat * u(1.01, 2);
        break;
      }
      case Change::kNone: d.to = d.from; break;
    }
    return d;
  }

 private:
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  boat::Command command() { return {u(-1.5, 1.5) * p_.sigma_sat, u(-1.5, 1.5) * p_.lambda_sat}; }

  const w4::Params& p_;
  std::mt19937_64 rng_{20261218};
};

// The observation's derivative under d.from, rederived for d.to and then for d.then, against
// deriv and forces under each.
::testing::AssertionResult rederives_exactly(const w4::Model& m, const Draw& d) {
  w4::Derivative k;
  w4::observe(m, 0.0, d.s, d.from, d.e, k);
  if (!same_bits(k.d, w4::deriv(m, d.s, d.from, d.e))) return ::testing::AssertionFailure() << "observe's own derivative";
  for (const boat::Command& c : {d.to, d.then}) {
    w4::rederive_for_command(m, d.s, c, k);
    const w4::StateDot want = w4::deriv(m, d.s, c, d.e);
    if (!same_bits(k.d, want))
      return ::testing::AssertionFailure() << "under (" << c.rudder_rad << ", " << c.sail_rad << "): u_dot "
                                           << k.d.u << " vs " << want.u << ", lambda_dot " << k.d.lambda << " vs "
                                           << want.lambda;
    const w4::Forces f = w4::forces(m, d.s, c, d.e);
    if (!same_bits(k.f.sail, f.sail) || !same_bits(k.f.lambda_dot, f.lambda_dot))
      return ::testing::AssertionFailure() << "the kept sail load is not forces()' one";
  }
  return ::testing::AssertionSuccess();
}

void expect_rederived_bit_for_bit(const w4::Model& m) {
  Draws draws(m.params());
  int saturated = 0;
  for (int i = 0; i < 4000; ++i) {
    const Change change = kChanges[i % std::size(kChanges)];
    const Draw d = draws.next(change);
    saturated += std::abs(d.to.sail_rad) > m.params().lambda_sat;
    ASSERT_TRUE(rederives_exactly(m, d)) << "draw " << i << ", change " << static_cast<int>(change);
  }
  EXPECT_GT(saturated, 1000);  // the saturated lag rates were met
}

TEST(Rederive, Paper1BoatUnderANewCommandIsDerivBitForBit) { expect_rederived_bit_for_bit(testing::paper1_boat()); }

TEST(Rederive, ResiduaryResistancePresetUnderANewCommandIsDerivBitForBit) {
  const w4::Model m(io::load_boat_preset("wille2017_dsyhs").get<w4::Params>());
  ASSERT_NE(m.residuary(), nullptr);
  expect_rederived_bit_for_bit(m);
}

// At rest in calm the sail's inflow is the boom's own motion alone, or nothing at all.
TEST(Rederive, AtRestInCalmTheBoomsOwnMotionIsRederived) {
  const auto& m = testing::paper1_boat();
  const w4::State rest = testing::rest_state();
  ASSERT_TRUE(rederives_exactly(m, {rest, {}, {0.0, 0.0}, {0.1, -0.5}, {0.0, 0.0}}));
  ASSERT_TRUE(rederives_exactly(m, {rest, {}, {0.0, 0.7}, {0.0, 0.0}, {-0.2, 9.0}}));
}

// The case that must fail: the kept derivative rederived at another state (0.5 m/s more surge)
// is not deriv there, since the keel's, rudder's and hull's terms are the old state's.
TEST(Rederive, AtAnotherStateTheKeptForcesAreWrong) {
  const auto& m = testing::paper1_boat();
  Draws draws(m.params());
  for (int i = 0; i < 200; ++i) {
    const Draw d = draws.next(Change::kBoth);
    w4::Derivative k;
    w4::observe(m, 0.0, d.s, d.from, d.e, k);
    w4::State moved = d.s;
    moved.u += 0.5;
    w4::rederive_for_command(m, moved, d.to, k);
    EXPECT_FALSE(same_bits(k.d, w4::deriv(m, moved, d.to, d.e))) << "draw " << i;
  }
}

}  // namespace
}  // namespace leeway
