#include "leeway/boat/force_breakdown.hpp"

#include <gtest/gtest.h>

namespace leeway::boat {
namespace {

ForceBreakdown two_parts() {
  ForceBreakdown b;
  b.n_dof = 3;
  b.dofs = {{{"surge", "N"}, {"sway", "N"}, {"yaw", "N_m"}}};
  b.add("sail", {1.0, 2.0, 3.0, 99.0});   // the 4th entry lies beyond n_dof
  b.add("hull", {-0.5, -2.0, 1.0, 99.0});
  return b;
}

TEST(ForceBreakdown, PartsAndDegreesOfFreedomAreFoundByName) {
  const ForceBreakdown b = two_parts();
  ASSERT_NE(b.part("hull"), nullptr);
  EXPECT_EQ((*b.part("hull"))[b.dof("sway")], -2.0);
  EXPECT_EQ(b.part("keel"), nullptr);
  EXPECT_EQ(b.dof("yaw"), 2u);
  EXPECT_EQ(b.dof("roll"), b.n_dof);  // a 3-DOF boat has no roll
}

TEST(ForceBreakdown, TotalAddsEveryPartInOneDegreeOfFreedom) {
  const ForceBreakdown b = two_parts();
  EXPECT_EQ(b.total(0), 0.5);
  EXPECT_EQ(b.total(1), 0.0);
  EXPECT_EQ(b.total(2), 4.0);
}

}  // namespace
}  // namespace leeway::boat
