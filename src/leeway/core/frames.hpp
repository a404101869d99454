#pragma once
// Frame transformations of paper 1: NED earth frame n, body frame b (x forward, y starboard,
// z down), heading psi clockwise from north, roll phi positive to starboard.

#include <cmath>

#include "leeway/core/vec.hpp"

namespace leeway::core {

// J_2D(psi, phi) of paper 1, eq 6: maps body-frame horizontal velocity (u, v) to (north, east)
// rates; the cos(phi) factor projects sway on a heeled boat onto the horizontal plane.
inline Eigen::Matrix2d J_2D(double psi, double phi) {
  const double c = std::cos(psi), s = std::sin(psi), cp = std::cos(phi);
  Eigen::Matrix2d J;
  J << c, -s * cp, s, c * cp;
  return J;
}

// J_2D^T(psi, phi) v_n: a horizontal earth-frame vector (wind, current) seen in the body frame
// (paper 1, eqs 5 and 25).
inline Vec2 earth_to_body(double psi, double phi, const Vec2& v_n) {
  const double c = std::cos(psi), s = std::sin(psi), cp = std::cos(phi);
  return {c * v_n.x() + s * v_n.y(), cp * (-s * v_n.x() + c * v_n.y())};
}

// A horizontal vector of given length pointing TOWARD `direction` (radians clockwise from north).
inline Vec2 polar_toward(double length, double direction) {
  return {length * std::cos(direction), length * std::sin(direction)};
}

}  // namespace leeway::core
