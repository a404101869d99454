#include "leeway/boat/step_limit.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "boat/test_boat.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"
#include "support/input_error.hpp"

namespace leeway::boat {
namespace {

namespace w4 = wille4dof;

w4::Model heavy_boat(double m_kg) {
  auto p = testing::paper1_boat().params();
  p.m = m_kg;
  return w4::Model(p);
}

// Paper 1's boat is far from RK4's bound at its 0.01 s step: no mode at rest is faster than the
// rudder's 0.2 s lag (Appendix A), whose bound is 2.78 x 0.2 = 0.556 s.
TEST(StepLimit, PaperOnesBoatAllowsItsStepWithRoomToSpare) {
  const StepLimit l = w4::max_stable_step(testing::paper1_boat());
  EXPECT_NEAR(l.max_dt_s, kRk4StabilityBound * testing::paper1_boat().params().T_sigma, 1e-12) << l.mode;
  EXPECT_NE(l.mode.find("rudder lag at 5 1/s (set by boat.T_sigma = 0.2 s)"), std::string::npos) << l.mode;
  EXPECT_NO_THROW(check_step(l, 0.01));
}

// A 1e8 kg hull on the same roll inertia: the restoring moment rho g nabla GM_t = m g GM_t over
// the roll row of the inverse mass matrix gives omega = sqrt(m g GM_t (M^-1)_phi,phi), the
// bound 2.78 / omega, worked out here from the parameters.
TEST(StepLimit, AHeavyHullsRollOscillationSetsTheBound) {
  const w4::Model m = heavy_boat(1e8);
  const auto& P = m.params();
  const double omega = std::sqrt(P.m * P.g * P.GM_t * m.mass_inverse()(2, 2));
  const StepLimit l = w4::max_stable_step(m);
  EXPECT_NEAR(l.max_dt_s, kRk4StabilityBound / omega, 1e-12 * l.max_dt_s);
  EXPECT_NE(l.mode.find("roll"), std::string::npos) << l.mode;
  EXPECT_LT(l.max_dt_s, 0.01);
}

// Issue 15, item 8: the step was taken and the blow-up reported as a capsize at 0.04 s; now the
// run is refused as bad input naming run.dt_s and the bound, and a step under the bound runs.
TEST(StepLimit, ATooLargeStepIsRefusedBeforeTheRunNotReportedAsACapsize) {
  const auto sc = io::load_scenario("course_control", {"boat.m=1e8", "run.duration_s=5"});
  const std::string msg = testing::input_error([&] { sim::make_simulator(sc); });
  EXPECT_TRUE(testing::Contains(msg, "run.dt_s = 0.01")) << msg;
  EXPECT_TRUE(testing::Contains(msg, "roll oscillation")) << msg;
  EXPECT_TRUE(testing::Contains(msg, "give run.dt_s <=")) << msg;
  // and the parameter that made the mode fast, so that the override behind it can be found
  EXPECT_TRUE(testing::Contains(msg, "boat.m = 1e+08 kg")) << msg;

  const auto fine = io::load_scenario("course_control", {"boat.m=1e8", "run.duration_s=5", "run.dt_s=0.001",
                                                         "run.control_dt_s=0.01"});
  const auto r = sim::run_scenario(fine);
  EXPECT_FALSE(r.failed) << r.failure;
}

}  // namespace
}  // namespace leeway::boat
