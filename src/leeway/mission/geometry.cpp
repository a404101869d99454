#include "leeway/mission/geometry.hpp"

#include <cmath>
#include <numbers>

namespace leeway::mission {

double rounding_sweep(double from_rad, double to_rad, bool port) {
  const double d = port ? from_rad - to_rad : to_rad - from_rad;
  const double w = std::fmod(d, 2 * std::numbers::pi);
  return w < 0 ? w + 2 * std::numbers::pi : w;
}

Point unit(Point p) {
  const double n = norm(p);
  return n > 0.0 ? Point{p.north_m / n, p.east_m / n} : Point{1.0, 0.0};
}

double signed_distance(const Segment& line, Point p) {
  return dot(p - line.a, unit(right_of(line.b - line.a)));
}

double crossing_fraction(Point p0, Point p1, const Segment& line) {
  const Point r = p1 - p0, s = line.b - line.a, q = line.a - p0;
  const double den = cross_chart(r, s);
  if (den == 0.0) return -1.0;
  const double t = cross_chart(q, s) / den;  // along p0 -> p1
  const double u = cross_chart(q, r) / den;  // along the line
  return (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0) ? t : -1.0;
}

double ray_crossing_fraction(Point p0, Point p1, Point origin, Point direction) {
  const Point r = p1 - p0, q = origin - p0;
  const double den = cross_chart(r, direction);
  if (den == 0.0) return -1.0;
  const double t = cross_chart(q, direction) / den;
  const double u = cross_chart(q, r) / den;
  return (t >= 0.0 && t <= 1.0 && u >= 0.0) ? t : -1.0;
}

}  // namespace leeway::mission
