// Tests for leeway/io/fixed_format.hpp: write_fixed<N>, with append_fixed_fmt where it declines
// (as trajectory.csv uses them), gives fmt's "{:.Nf}" bytes.

#include "leeway/io/fixed_format.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

template <int N>
std::string fixed(double x) {
  char buf[leeway::io::kMaxFastFixedChars];
  if (const char* end = leeway::io::write_fixed<N>(buf, x)) return std::string(static_cast<const char*>(buf), end);
  std::string s;
  leeway::io::append_fixed_fmt(s, x, N);
  return s;
}

template <int N>
void expect_as_fmt(double x) {
  ASSERT_EQ(fixed<N>(x), fmt::format("{:.{}f}", x, N)) << fmt::format("{:.17g}", x);
}

TEST(WriteFixed, EdgeCases) {
  for (double x : {0.0, -0.0, 1.0, -1.0, 0.5, 0.05, 0.0005, 0.00005, 0.00015, 0.125, 0.0625,
                   1e-300, -1e-300, -0.00001, 359.99995, 359.99994999, 999.99995, 2147.4836475,
                   214748.3647, 214748.36475, 1e9, -1e9, 1e20, 123456789012.5,
                   std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min()}) {
    expect_as_fmt<3>(x);
    expect_as_fmt<4>(x);
    expect_as_fmt<5>(x);
  }
  EXPECT_EQ(fixed<4>(-0.0), "-0.0000");  // fmt keeps the sign of zero
  EXPECT_EQ(fixed<3>(12.3456), "12.346");
}

TEST(WriteFixed, RandomValuesOfEveryMagnitudeMatchFmt) {
  // Values as trajectory.csv holds them (positions up to 1e5 m, angles, speeds, forces up to
  // 1e7 N), uniformly in log scale and sign, plus exact decimal ties k / 2^j and values one ulp
  // either side of them, where the rounding is decided by the last bit.
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> exponent(-8.0, 8.0), unit(0.0, 1.0);
  for (int i = 0; i < 150000; ++i) {
    const double x = (unit(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng));
    expect_as_fmt<3>(x);
    expect_as_fmt<4>(x);
    expect_as_fmt<5>(x);
  }
  for (int i = 0; i < 50000; ++i) {
    const double tie = static_cast<double>(rng() % 20000000) / 32.0 + 0.5 / 1e4;
    for (double x : {tie, std::nextafter(tie, 0.0), std::nextafter(tie, 1e300), -tie,
                     static_cast<double>(rng() % 2000000) / 16.0}) {
      expect_as_fmt<3>(x);
      expect_as_fmt<4>(x);
      expect_as_fmt<5>(x);
    }
  }
}

}  // namespace
