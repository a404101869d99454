#pragma once
// Angle helpers. Radians everywhere inside Leeway; degrees only at the edges (files, CLI, CSV).

#include <cmath>
#include <numbers>

namespace leeway::core {

inline constexpr double kPi = std::numbers::pi;

// Degrees to radians.
constexpr double deg2rad(double deg) { return deg * (kPi / 180.0); }
// Radians to degrees.
constexpr double rad2deg(double rad) { return rad * (180.0 / kPi); }

// Wraps an angle to [-pi, pi). Every angle difference in Leeway goes through this one function.
inline double wrap_pi(double a) {
  if (a >= -kPi && a < kPi) return a;
  // Most callers are off by one turn (angle sums like beta - lambda + pi): no fmod needed.
  if (a >= kPi && a < 3.0 * kPi) return a - 2.0 * kPi;
  if (a < -kPi && a >= -3.0 * kPi) return a + 2.0 * kPi;
  double w = std::fmod(a + kPi, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w - kPi;
}

// Wraps an angle to [0, 2 pi): compass bearings for output.
inline double wrap_2pi(double a) {
  double w = std::fmod(a, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  // -1e-17 + 2 pi rounds to 2 pi; + 0.0 turns the -0.0 that fmod gives for -2 pi into 0
  return w < 2.0 * kPi ? w + 0.0 : 0.0;
}

// A compass bearing in degrees for printing with `decimals` decimals: in [0, 360) after
// rounding, so 359.99999 never prints as 360.
inline double compass_deg(double rad, int decimals) {
  const double d = rad2deg(wrap_2pi(rad));
  const double half_ulp = 0.5 * std::pow(10.0, -decimals);
  return d >= 360.0 - half_ulp ? 0.0 : d;
}

// Sign with sign(0) = 0, as used by the papers' control laws.
constexpr double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace leeway::core
