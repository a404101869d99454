#pragma once
// Frame transformations of paper 1: NED earth frame n, body frame b (x forward, y starboard,
// z down), heading psi clockwise from north, roll phi positive to starboard.

#include <cmath>

#include "leeway/core/vec.hpp"

namespace leeway::core {

// J_2D(psi, phi) of paper 1, eq 6: maps body-frame horizontal velocity (u, v) to (north, east)
// rates; the cos(phi) factor projects sway on a heeled boat onto the horizontal plane.
inline Eigen::Matrix2d J_2D(double cos_psi, double sin_psi, double cos_phi) {
  Eigen::Matrix2d J;
  J << cos_psi, -sin_psi * cos_phi, sin_psi, cos_psi * cos_phi;
  return J;
}
inline Eigen::Matrix2d J_2D(double psi, double phi) { return J_2D(std::cos(psi), std::sin(psi), std::cos(phi)); }

// J_2D^T(psi, phi) v_n: a horizontal earth-frame vector (wind, current) seen in the body frame
// (paper 1, eqs 5 and 25). Both also from the cosines and sines at hand, to the same bits.
inline Vec2 earth_to_body(double cos_psi, double sin_psi, double cos_phi, const Vec2& v_n) {
  return {cos_psi * v_n.x() + sin_psi * v_n.y(), cos_phi * (-sin_psi * v_n.x() + cos_psi * v_n.y())};
}
inline Vec2 earth_to_body(double psi, double phi, const Vec2& v_n) {
  return earth_to_body(std::cos(psi), std::sin(psi), std::cos(phi), v_n);
}

// A horizontal vector of given length pointing TOWARD `direction` (radians clockwise from north).
inline Vec2 polar_toward(double length, double direction) {
  return {length * std::cos(direction), length * std::sin(direction)};
}

}  // namespace leeway::core
