#pragma once
// atan2 to within 2 ulp of the correctly rounded value, about a third cheaper than glibc's: the
// foils' inflow angles (paper 1, eqs 27, 31, 35) take three per integration stage.
//
// The ratio t = min(|x|, |y|) / max(|x|, |y|) in [0, 1] is split at the nearest sixteenth c:
// atan t = atan c + atan u with u = (t - c) / (1 + t c) = (n - c d) / (d + c n), |u| <= 1/32,
// where the odd series to u^9 leaves less than 3e-18. Octant and quadrant follow from the signs,
// with pi/2 and pi carried in two parts. Zeros, infinities and NaN go to std::atan2.

#include <array>
#include <cmath>

namespace leeway::core {

namespace detail {
// atan(j / 16) for j = 0..16, correctly rounded (tests/core/atan2_test.cpp checks each against
// the library). Literal, so a lookup is one load with no initialisation guard.
inline constexpr std::array<double, 17> kAtanSixteenths = {
    0x0p+0,                0x1.ff55bb72cfdeap-5, 0x1.fd5ba9aac2f6ep-4, 0x1.7b97b4bce5b02p-3,
    0x1.f5b75f92c80ddp-3, 0x1.362773707ebccp-2, 0x1.6f61941e4def1p-2, 0x1.a64eec3cc23fdp-2,
    0x1.dac670561bb4fp-2, 0x1.0657e94db30dp-1,  0x1.1e00babdefeb4p-1, 0x1.345f01cce37bbp-1,
    0x1.4978fa3269ee1p-1, 0x1.5d58987169b18p-1, 0x1.700a7c5784634p-1, 0x1.819d0b7158a4dp-1,
    0x1.921fb54442d18p-1};
}  // namespace detail

inline double fast_atan2(double y, double x) {
  constexpr double kHalfPiHi = 1.5707963267948966192, kHalfPiLo = 6.123233995736766036e-17;
  constexpr double kPiHi = 3.1415926535897932385, kPiLo = 1.2246467991473532072e-16;
  const double ax = std::fabs(x), ay = std::fabs(y);
  const bool steep = ay > ax;
  const double n = steep ? ax : ay, d = steep ? ay : ax;
  if (!(d > 0.0 && d < HUGE_VAL) || !(n == n)) return std::atan2(y, x);
  const int j = static_cast<int>(n / d * 16.0 + 0.5);
  const double c = j * (1.0 / 16.0);
  const double u = (n - c * d) / (d + c * n);
  // Estrin's scheme: the two pairs of terms evaluate side by side.
  const double u2 = u * u, u4 = u2 * u2;
  const double series = u + (u * u2) * ((-1.0 / 3 + u2 * (1.0 / 5)) + u4 * (-1.0 / 7 + u2 * (1.0 / 9)));
  double r = detail::kAtanSixteenths[j] + series;  // atan(n / d), in [0, pi/4]
  if (steep) r = (kHalfPiHi - r) + kHalfPiLo;
  if (x < 0.0) r = (kPiHi - r) + kPiLo;
  return std::copysign(r, y);
}

}  // namespace leeway::core
