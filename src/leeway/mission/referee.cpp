#include "leeway/mission/referee.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

}  // namespace

Referee::Referee(const Mission& mission) : m_(mission) {
  s_.task = m_.task;
  if (m_.task == Task::kAreaScanning)
    s_.cells_visited.assign(static_cast<std::size_t>(m_.area.rows) * static_cast<std::size_t>(m_.area.columns), false);
}

void Referee::add(const boat::Observation& obs) {
  if (done_ || (m_.time_limit_s > 0.0 && obs.t_s > m_.time_limit_s + 1e-9)) return;
  const Point p{obs.north_m, obs.east_m};
  if (first_) {
    p_prev_ = p;
    t_prev_ = obs.t_s;
    if (m_.task == Task::kUpwindBeat && !m_.legs.empty()) d0_ = distance(p, leg_point(m_.legs[0]));
    if (is_route(m_.task) && !starts_on_a_line()) s_.start_s = obs.t_s;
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
  const std::size_t i = static_cast<std::size_t>(legs_.legs_done());
  const double done_at = legs_.add(m_, p);  // fraction of this step at which leg i was done
  if (done_at < 0.0) return;
  const double t = first_ ? obs.t_s : t_prev_ + done_at * (obs.t_s - t_prev_);
  s_.leg_times_s.push_back(t);
  if (i == 0 && starts_on_a_line()) s_.start_s = t;
  s_.legs_done = legs_.legs_done();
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
      head = !std::isfinite(s.mean_distance_m) ? s.status
                             : fmt::format("{}; mean distance {:.2f} m, {:.0f} % of the window outside",
                                           s.completed ? "completed" : s.status, s.mean_distance_m, 100.0 * s.outside_share);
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
      // Never within the radius: no window, so no mean (NaN, not a perfect-looking 0).
      s.mean_distance_m = station_rows_ > 0 ? station_sum_ / station_rows_ : std::numeric_limits<double>::quiet_NaN();
      s.outside_share = station_rows_ > 0 ? static_cast<double>(station_outside_) / station_rows_
                                          : std::numeric_limits<double>::quiet_NaN();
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
