#include "leeway/mission/referee.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/mission/geometry.hpp"

namespace leeway::mission {

namespace {

constexpr double kPi = std::numbers::pi;
// The side the wind comes from is taken as changed once it is this far past the bow or the
// stern (rad): a boat yawing a few degrees either side of a dead run has not gybed.
constexpr double kSideBand = 10.0 * kPi / 180.0;

bool is_route(Task t) { return t == Task::kRoute || t == Task::kFleetRace || t == Task::kUpwindBeat; }

}  // namespace

double rounding_sweep(double from_rad, double to_rad, bool port) {
  const double d = port ? from_rad - to_rad : to_rad - from_rad;
  const double w = std::fmod(d, 2 * kPi);
  return w < 0 ? w + 2 * kPi : w;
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

Referee::Referee(const Mission& mission) : m_(mission) {
  s_.task = m_.task;
  if (m_.task == Task::kAreaScanning)
    s_.cells_visited.assign(static_cast<std::size_t>(m_.area.rows) * static_cast<std::size_t>(m_.area.columns), false);
}

Point Referee::rounding_direction(std::size_t i) const {
  // The string rule, checked at one half-line from the mark: the boat passes abeam of the mark on
  // the side that keeps it to port (or starboard) on the way in and on the way out, and goes
  // round from the one to the other; the half-line is half way round that arc (abeam for a mark
  // sailed straight past, beyond it for one turned back from). Bearings from the mark fall going
  // round counter-clockwise, the way round a mark kept to port.
  const Leg& l = m_.legs[i];
  const double in = bearing(l.at - leg_from_);
  const double out = i + 1 < m_.legs.size() ? bearing(leg_point(m_.legs[i + 1]) - l.at) : in + kPi;
  const bool port = l.side == Side::kPort;
  const double b_in = in + (port ? kPi / 2 : -kPi / 2);
  const double b_out = out + (port ? kPi / 2 : -kPi / 2);
  const double sweep = rounding_sweep(b_in, b_out, port);
  // A course bending against the side by less than 90 deg: the mark is passed, not wound round
  // (the taut string from the way in to the way out already leaves it on its side), abeam of
  // the straight line between them.
  if (sweep > kPassingSweep) {
    const Point next = i + 1 < m_.legs.size() ? leg_point(m_.legs[i + 1]) : l.at;
    const double across = bearing(next - leg_from_) + (port ? kPi / 2 : -kPi / 2);
    return {std::cos(across), std::sin(across)};
  }
  const double mid = b_in + (port ? -0.5 : 0.5) * sweep;
  return {std::cos(mid), std::sin(mid)};
}

void Referee::add(const boat::Observation& obs) {
  if (done_ || (m_.time_limit_s > 0.0 && obs.t_s > m_.time_limit_s + 1e-9)) return;
  const Point p{obs.north_m, obs.east_m};
  if (first_) {
    leg_from_ = p;
    p_prev_ = p;
    t_prev_ = obs.t_s;
    if (m_.task == Task::kUpwindBeat && !m_.legs.empty()) d0_ = distance(p, leg_point(m_.legs[0]));
    if (is_route(m_.task) && (m_.legs.empty() || m_.legs[0].kind != Leg::Kind::kLine)) s_.start_s = obs.t_s;
  }
  if (is_route(m_.task)) add_leg_progress(obs, p);
  if (m_.task == Task::kStationKeeping) add_station(obs, p);
  if (m_.task == Task::kAreaScanning) add_area(p);
  add_manoeuvres(obs, p);
  first_ = false;
  p_prev_ = p;
  t_prev_ = obs.t_s;
}

void Referee::add_leg_progress(const boat::Observation& obs, Point p) {
  const std::size_t i = static_cast<std::size_t>(s_.legs_done);
  if (i >= m_.legs.size()) return;
  const Leg& leg = m_.legs[i];
  double done_at = -1.0;  // fraction of this step at which the leg was done
  switch (leg.kind) {
    case Leg::Kind::kWaypoint:
      if (distance(p, leg.at) <= m_.acceptance_radius_m) done_at = 1.0;
      break;
    case Leg::Kind::kMark: {
      if (first_) break;
      const Point dir = rounding_direction(i);
      const double f = ray_crossing_fraction(p_prev_, p, leg.at, dir);
      if (f >= 0.0) {
        // Counter-clockwise on the chart is the sense of a mark kept to port.
        const double turn = cross_chart(p_prev_ - leg.at, p - leg.at);
        const int sense = (turn > 0.0) == (leg.side == Side::kPort) ? 1 : -1;
        winding_ += sense;
        if (winding_ >= 1) done_at = f;
      }
      break;
    }
    case Leg::Kind::kLine: {
      if (first_) break;
      const double f = crossing_fraction(p_prev_, p, leg.line);
      if (f < 0.0) break;
      // The side the route goes on to: the next leg's, else away from where this one began.
      const double want = i + 1 < m_.legs.size() ? signed_distance(leg.line, leg_point(m_.legs[i + 1]))
                                                 : -signed_distance(leg.line, leg_from_);
      const double now = signed_distance(leg.line, p);
      if (now != 0.0 && (now > 0.0) == (want > 0.0)) done_at = f;
      break;
    }
  }
  if (done_at < 0.0) return;
  const double t = first_ ? obs.t_s : t_prev_ + done_at * (obs.t_s - t_prev_);
  s_.leg_times_s.push_back(t);
  if (i == 0 && leg.kind == Leg::Kind::kLine) s_.start_s = t;
  ++s_.legs_done;
  leg_from_ = leg_point(leg);
  winding_ = 0;
  if (static_cast<std::size_t>(s_.legs_done) == m_.legs.size()) {
    s_.elapsed_s = t - s_.start_s;
    done_ = true;
  }
}

void Referee::add_station(const boat::Observation& obs, Point p) {
  const double d = distance(p, m_.station.anchor);
  if (s_.start_s < 0.0) {
    if (d > m_.station.radius_m) return;
    s_.start_s = obs.t_s;
  }
  station_sum_ += d;
  ++station_rows_;
  if (d > m_.station.radius_m) ++station_outside_;
  station_end_ = obs.t_s;
  if (obs.t_s >= s_.start_s + m_.station.window_s - 1e-6) done_ = true;
}

void Referee::add_area(Point p) {
  const ScanArea& a = m_.area;
  const double rn = (p.north_m - a.corner.north_m) / a.north_size_m * a.rows;
  const double ce = (p.east_m - a.corner.east_m) / a.east_size_m * a.columns;
  if (!(rn >= 0.0 && rn < a.rows && ce >= 0.0 && ce < a.columns)) return;
  const std::size_t k = static_cast<std::size_t>(rn) * static_cast<std::size_t>(a.columns) + static_cast<std::size_t>(ce);
  if (!s_.cells_visited[k]) {
    s_.cells_visited[k] = true;
    done_ = std::find(s_.cells_visited.begin(), s_.cells_visited.end(), false) == s_.cells_visited.end();
  }
}

void Referee::add_manoeuvres(const boat::Observation& obs, Point p) {
  const double twa = core::wrap_pi(obs.true_wind_from_rad - obs.heading_rad);  // + from starboard
  const double from_ends = std::min(std::abs(twa), kPi - std::abs(twa));
  const int side = twa >= 0.0 ? 1 : -1;
  if (from_ends >= kSideBand) {
    if (wind_side_ != 0 && side != wind_side_) {
      // Just past the bow the wind is forward of the beam; just past the stern, abaft it.
      const Manoeuvre::Kind kind = std::abs(twa) < kPi / 2 ? Manoeuvre::Kind::kTack : Manoeuvre::Kind::kGybe;
      s_.manoeuvres.push_back({kind, obs.t_s, p});
      ++(kind == Manoeuvre::Kind::kTack ? s_.tacks : s_.gybes);
    }
    wind_side_ = side;
  }
  const bool in_no_go = std::abs(twa) < m_.no_go_deg * kPi / 180.0;
  if (in_no_go) {
    if (no_go_since_ < 0.0) no_go_since_ = obs.t_s;
    s_.longest_no_go_s = std::max(s_.longest_no_go_s, obs.t_s - no_go_since_);
  } else {
    no_go_since_ = -1.0;
  }
}

std::string describe(const Score& s) {
  std::string head;
  switch (s.task) {
    case Task::kNone:
      return s.status;
    case Task::kRoute:
    case Task::kFleetRace:
      head = s.completed ? fmt::format("{:.1f} s from start to finish", s.elapsed_s) : s.status;
      break;
    case Task::kUpwindBeat:
      head = s.completed ? fmt::format("{:.1f} s to the mark, mean VMG {:.2f} m/s", s.elapsed_s, s.mean_vmg_mps) : s.status;
      break;
    case Task::kStationKeeping:
      head = fmt::format("{}; mean distance {:.2f} m, {:.0f} % of the window outside", s.completed ? "completed" : s.status,
                         s.mean_distance_m, 100.0 * s.outside_share);
      break;
    case Task::kAreaScanning:
      head = fmt::format("{:.0f} % of the cells ({})", 100.0 * s.cells_share, s.status);
      break;
  }
  return fmt::format("{}; {} tacks, {} gybes, longest in the no-go zone {:.1f} s", head, s.tacks, s.gybes,
                     s.longest_no_go_s);
}

Score Referee::score() const {
  Score s = s_;
  switch (m_.task) {
    case Task::kNone:
      s.status = "no mission";
      break;
    case Task::kRoute:
    case Task::kFleetRace:
    case Task::kUpwindBeat:
      s.completed = static_cast<std::size_t>(s.legs_done) == m_.legs.size() && !m_.legs.empty();
      if (s.completed) {
        s.status = "completed";
        if (m_.task == Task::kUpwindBeat && s.elapsed_s > 0.0)
          s.mean_vmg_mps = (d0_ - m_.acceptance_radius_m) / s.elapsed_s;
      } else if (s.start_s < 0.0) {
        s.status = "incomplete: the start line was never crossed";
      } else {
        s.status = fmt::format("incomplete: {} of {} legs done", s.legs_done, m_.legs.size());
      }
      break;
    case Task::kStationKeeping:
      if (station_rows_ > 0) {
        s.mean_distance_m = station_sum_ / station_rows_;
        s.outside_share = static_cast<double>(station_outside_) / station_rows_;
      }
      if (s.start_s < 0.0) {
        s.status = fmt::format("incomplete: never within {:g} m of the anchor", m_.station.radius_m);
      } else if (station_end_ < s.start_s + m_.station.window_s - 1e-6) {
        s.status = fmt::format("incomplete: the window ran {:.1f} s of {:g}", station_end_ - s.start_s, m_.station.window_s);
      } else if (s.outside_share > 0.5) {
        s.status = fmt::format("incomplete: farther than {:g} m for {:.0f} % of the window", m_.station.radius_m,
                               100.0 * s.outside_share);
      } else {
        s.completed = true;
        s.status = "completed";
      }
      break;
    case Task::kAreaScanning: {
      const auto visited = std::count(s.cells_visited.begin(), s.cells_visited.end(), true);
      s.cells_share = s.cells_visited.empty() ? 0.0 : static_cast<double>(visited) / s.cells_visited.size();
      s.start_s = 0.0;
      s.completed = visited == static_cast<long>(s.cells_visited.size());
      s.status = fmt::format("{} of {} cells visited", visited, s.cells_visited.size());
      break;
    }
  }
  return s;
}

}  // namespace leeway::mission
