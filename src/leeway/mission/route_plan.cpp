#include "leeway/mission/route_plan.hpp"

#include <cmath>
#include <numbers>

#include "leeway/mission/geometry.hpp"

namespace leeway::mission {

namespace {

constexpr double kPi = std::numbers::pi;

Point from_bearing(double b) { return {std::cos(b), std::sin(b)}; }

}  // namespace

std::vector<Target> plan_route(const Mission& m, Point start, double rho, double wind_from_rad) {
  std::vector<Target> out;
  Point from = start;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const Leg& l = m.legs[i];
    const int leg = static_cast<int>(i);
    switch (l.kind) {
      case Leg::Kind::kWaypoint:
        out.push_back({l.at, m.acceptance_radius_m, false, {}, leg});
        break;
      case Leg::Kind::kLine: {
        // Through the middle, toward the side the route goes on to (away from where it came
        // from for the last line).
        const Point mid = leg_point(l);
        Point n = unit(right_of(l.line.b - l.line.a));
        const Point toward = i + 1 < m.legs.size() ? leg_point(m.legs[i + 1]) - mid : mid - from;
        if (dot(n, toward) < 0) n = -1.0 * n;
        out.push_back({mid + rho * n, 0.0, true, l.line, leg});
        break;
      }
      case Leg::Kind::kMark: {
        const RoundingArc a = rounding_arc(m, i, from);
        const bool port = a.port;
        const double b_in = a.b_in, sweep = a.sweep;
        if (a.passed()) {
          out.push_back({l.at + rho * from_bearing(a.across), rho, false, {}, leg});
          break;
        }
        const int n = std::max(1, static_cast<int>(std::ceil(sweep / (kPi / 4) - 1e-9)));
        for (int k = 0; k <= n; ++k) {
          const double b = b_in + (port ? -1.0 : 1.0) * sweep * k / n;
          const Point at = l.at + rho * from_bearing(b);
          bool reach = k == 0;
          if (k > 0 && !std::isnan(wind_from_rad))
            reach = std::cos(bearing(at - out.back().at) - wind_from_rad) > std::cos(kUpwindChord);
          out.push_back({at, reach ? rho : 0.0, false, {}, leg});
        }
        break;
      }
    }
    from = leg_point(l);
  }
  return out;
}

bool scan_along_east(double wind_from_rad) { return std::abs(std::cos(wind_from_rad)) >= std::abs(std::sin(wind_from_rad)); }

std::vector<Target> plan_scan(const ScanArea& a, double wind_from_rad, Point start, double overrun_m) {
  const bool along_east = scan_along_east(wind_from_rad);
  const int rows = along_east ? a.rows : a.columns;
  const double across = along_east ? a.north_size_m : a.east_size_m;  // the rows are spaced along this
  const double along = along_east ? a.east_size_m : a.north_size_m;
  const double across0 = along_east ? a.corner.north_m : a.corner.east_m;
  const double along0 = along_east ? a.corner.east_m : a.corner.north_m;
  auto point = [&](double u_along, double v_across) {
    return along_east ? Point{v_across, u_along} : Point{u_along, v_across};
  };
  // The upwind row first (the wind from the north is upwind of the northmost row), from its end
  // nearer the start.
  const double s_along = along_east ? start.east_m : start.north_m;
  const bool from_low_row = (along_east ? std::cos(wind_from_rad) : std::sin(wind_from_rad)) < 0.0;
  bool forward = std::abs(s_along - along0) <= std::abs(s_along - (along0 + along));
  std::vector<Target> out;
  for (int k = 0; k < rows; ++k) {
    const int row = from_low_row ? k : rows - 1 - k;
    const double v = across0 + (row + 0.5) * across / rows;
    const double u0 = forward ? along0 - overrun_m : along0 + along + overrun_m;
    const double u1 = forward ? along0 + along + overrun_m : along0 - overrun_m;
    const double corridor = 0.5 * across / rows;
    out.push_back({point(u0, v), 0.0, false, {}, row, corridor});
    out.push_back({point(u1, v), 0.0, false, {}, row, corridor});
    forward = !forward;
  }
  return out;
}

}  // namespace leeway::mission
