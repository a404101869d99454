#pragma once
// Small fixed-size Eigen aliases used across Leeway.

#include <Eigen/Dense>

namespace leeway::core {

using Vec2 = Eigen::Vector2d;  // a horizontal vector: (north, east) in n, (x', y') in b
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat4 = Eigen::Matrix<double, 4, 4>;

}  // namespace leeway::core
