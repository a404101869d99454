// Tests for leeway/core/state_vector.hpp: structs of doubles as vectors.

#include "leeway/core/state_vector.hpp"

#include <cmath>
#include <limits>
#include <tuple>

#include <gtest/gtest.h>

namespace {

using leeway::core::all_finite;
using leeway::core::axpy;
using leeway::core::DoubleStruct;
using leeway::core::from_array;
using leeway::core::to_array;

struct S4 {
  double u, v, p, r;
};
struct S1 {
  double x;
};

static_assert(DoubleStruct<S4>);
static_assert(DoubleStruct<S1>);
static_assert(std::tuple_size_v<leeway::core::AsArray<S4>> == 4);

TEST(StateVector, ToFromArrayKeepsFieldOrder) {
  const S4 s{1.0, -2.0, 3.5, 1e-300};
  const auto a = to_array(s);
  EXPECT_EQ(a[0], 1.0);
  EXPECT_EQ(a[1], -2.0);
  EXPECT_EQ(a[2], 3.5);
  EXPECT_EQ(a[3], 1e-300);
  const S4 back = from_array<S4>(a);
  EXPECT_EQ(back.u, s.u);
  EXPECT_EQ(back.r, s.r);
}

TEST(StateVector, AxpyIsElementwise) {
  const S4 x{1.0, 2.0, -3.0, 0.5};
  const S4 y{10.0, -20.0, 30.0, 0.0};
  const S4 z = axpy(0.5, x, y);
  // Each field y + a x: exact in binary here (powers of two and small integers).
  EXPECT_EQ(z.u, 10.5);
  EXPECT_EQ(z.v, -19.0);
  EXPECT_EQ(z.p, 28.5);
  EXPECT_EQ(z.r, 0.25);
  // Inputs are unchanged (pass by const reference, result by value).
  EXPECT_EQ(y.u, 10.0);
  // a = 0 is the identity, a = -1 with x = y gives zero.
  const S4 id = axpy(0.0, x, y);
  EXPECT_EQ(id.v, y.v);
  const S4 zero = axpy(-1.0, y, y);
  EXPECT_EQ(zero.u, 0.0);
  EXPECT_EQ(zero.p, 0.0);
  EXPECT_EQ(axpy(3.0, S1{2.0}, S1{1.0}).x, 7.0);
}

TEST(StateVector, AllFiniteFlagsAnyBadField) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(all_finite(S4{0.0, -1e308, 1e308, 5e-324}));
  EXPECT_FALSE(all_finite(S4{nan, 0.0, 0.0, 0.0}));
  EXPECT_FALSE(all_finite(S4{0.0, inf, 0.0, 0.0}));
  EXPECT_FALSE(all_finite(S4{0.0, 0.0, -inf, 0.0}));
  EXPECT_FALSE(all_finite(S4{0.0, 0.0, 0.0, nan}));  // the last field too
  // Overflow through axpy is caught.
  EXPECT_FALSE(all_finite(axpy(10.0, S4{1e308, 0, 0, 0}, S4{0, 0, 0, 0})));
}

// A struct that is NOT made only of doubles but has double size and alignment.
struct Mixed {
  double a;
  float b;
  float c;
};

TEST(StateVector, ConceptRejectsStructsWithNonDoubleMembers) {
  EXPECT_FALSE(DoubleStruct<Mixed>);
}

}  // namespace
