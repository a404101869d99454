#include "leeway/mission/leg_judge.hpp"

#include <cmath>

#include "leeway/mission/geometry.hpp"

namespace leeway::mission {

Point LegJudge::rounding_direction(const Mission& m, std::size_t i) const {
  // The string rule, checked at one half-line from the mark: half way round the arc from abeam of
  // the way in to abeam of the way out (abeam for a mark sailed straight past, beyond it for one
  // turned back from).
  const RoundingArc a = rounding_arc(m, i, leg_from_);
  const double dir = a.passed() ? a.across : a.b_in + (a.port ? -0.5 : 0.5) * a.sweep;
  return {std::cos(dir), std::sin(dir)};
}

double LegJudge::add(const Mission& m, Point p) {
  const bool first = first_;
  if (first_) {
    leg_from_ = p;
    p_prev_ = p;
    first_ = false;
  }
  const std::size_t i = static_cast<std::size_t>(legs_done_);
  double done_at = -1.0;
  if (i < m.legs.size()) {
    const Leg& leg = m.legs[i];
    switch (leg.kind) {
      case Leg::Kind::kWaypoint:
        if (distance(p, leg.at) <= m.acceptance_radius_m) done_at = 1.0;
        break;
      case Leg::Kind::kMark: {
        if (first) break;
        const double f = ray_crossing_fraction(p_prev_, p, leg.at, rounding_direction(m, i));
        if (f >= 0.0) {
          // Counter-clockwise on the chart is the sense of a mark kept to port.
          const double turn = cross_chart(p_prev_ - leg.at, p - leg.at);
          winding_ += (turn > 0.0) == (leg.side == Side::kPort) ? 1 : -1;
          if (winding_ >= 1) done_at = f;
        }
        break;
      }
      case Leg::Kind::kLine: {
        if (first) break;
        const double f = crossing_fraction(p_prev_, p, leg.line);
        if (f < 0.0) break;
        // The side the route goes on to: the next leg's, else away from where this one began.
        const double want = i + 1 < m.legs.size() ? signed_distance(leg.line, leg_point(m.legs[i + 1]))
                                                  : -signed_distance(leg.line, leg_from_);
        const double now = signed_distance(leg.line, p);
        if (now != 0.0 && (now > 0.0) == (want > 0.0)) done_at = f;
        break;
      }
    }
    if (done_at >= 0.0) {
      ++legs_done_;
      leg_from_ = leg_point(leg);
      winding_ = 0;
    }
  }
  p_prev_ = p;
  return done_at;
}

}  // namespace leeway::mission
