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

RoundingArc rounding_arc(const Mission& m, std::size_t i, Point from) {
  constexpr double kPi = std::numbers::pi;
  const Leg& l = m.legs[i];
  RoundingArc a;
  a.port = l.side == Side::kPort;
  const double abeam = a.port ? kPi / 2 : -kPi / 2;
  const double in = bearing(l.at - from);
  const double out = i + 1 < m.legs.size() ? bearing(leg_point(m.legs[i + 1]) - l.at) : in + kPi;
  a.b_in = in + abeam;
  a.b_out = out + abeam;
  a.sweep = rounding_sweep(a.b_in, a.b_out, a.port);
  const Point next = i + 1 < m.legs.size() ? leg_point(m.legs[i + 1]) : l.at;
  a.across = bearing(next - from) + abeam;
  return a;
}

}  // namespace leeway::mission
