#include "leeway/boat/hull_crossflow.hpp"

#include <array>
#include <cmath>

namespace leeway::boat {

namespace {

// 3-point Gauss-Legendre on [-1, 1]: exact up to degree 5 (T(x) x (v + x r)^2 has degree 5).
constexpr std::array<double, 3> kNodes = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr std::array<double, 3> kWeights = {0.5555555555555556, 0.8888888888888888,
                                            0.5555555555555556};

// `two_over_length` = 2 / L, taken out of the quadrature loop.
void add_segment(const HullCrossFlow& h, double two_over_length, double v, double r, double a,
                 double b, CrossFlowForces& out) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (std::size_t i = 0; i < kNodes.size(); ++i) {
    const double x = mid + half * kNodes[i];
    const double w = v + x * r;
    const double s = x * two_over_length;
    const double draft = h.max_draft_m * (1.0 - s * s);  // HullCrossFlow::draft
    const double f = kWeights[i] * half * h.cd_2d * draft * std::abs(w) * w;
    out.Y += f;
    out.N += f * x;
  }
}

}  // namespace

double HullCrossFlow::draft(double x) const {
  const double s = 2.0 * x / length_m;
  return max_draft_m * (1.0 - s * s);
}

CrossFlowForces cross_flow(const HullCrossFlow& hull, double rho, double v_r, double r) {
  CrossFlowForces out{0.0, 0.0};
  const double a = -0.5 * hull.length_m, b = 0.5 * hull.length_m;
  const double two_over_length = 2.0 / hull.length_m;
  const double x0 = r != 0.0 ? -v_r / r : a;  // where the local cross-flow changes sign
  if (x0 > a && x0 < b) {
    add_segment(hull, two_over_length, v_r, r, a, x0, out);
    add_segment(hull, two_over_length, v_r, r, x0, b, out);
  } else {
    add_segment(hull, two_over_length, v_r, r, a, b, out);
  }
  out.Y *= 0.5 * rho;  // eq 17
  out.N *= 0.5 * rho;  // eq 18
  return out;
}

}  // namespace leeway::boat
