#include "leeway/control/mission_follower.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/error.hpp"
#include "leeway/mission/geometry.hpp"

namespace leeway::control {

MissionFollower::MissionFollower(const MissionFollowerParams& params)
    : p_(params), line_(params.line), keeper_(params.keeper) {
  if (!(p_.rounding_radius_m > 0.0) || !(p_.reach_share > 0.0 && p_.reach_share <= 1.0) || !(p_.scan_overrun_m >= 0.0))
    throw core::InputError("mission_follower: rounding_radius_m must be > 0, reach_share in (0, 1], scan_overrun_m >= 0");
}

void MissionFollower::set_mission(const mission::Mission& m) {
  mission_ = m;
  plan_made_ = false;
}

void MissionFollower::make_plan() {
  using mission::Task;
  plan_.clear();
  if (mission_.task == Task::kRoute || mission_.task == Task::kFleetRace || mission_.task == Task::kUpwindBeat)
    plan_ = mission::plan_route(mission_, m_.start, p_.rounding_radius_m, m_.wind_from_at_start);
  else if (mission_.task == Task::kAreaScanning)
    plan_ = mission::plan_scan(mission_.area, m_.wind_from_at_start, m_.start, p_.scan_overrun_m);
  plan_made_ = true;
}

bool MissionFollower::reached(const mission::Target& t, mission::Point p) const {
  using mission::dot;
  if (t.through_line)
    return mission::crossing_fraction(m_.last, p, t.line) >= 0.0 &&
           (mission::signed_distance(t.line, p) > 0.0) == (mission::signed_distance(t.line, t.at) > 0.0);
  if (t.reach_m > 0.0) return mission::distance(p, t.at) <= p_.reach_share * t.reach_m;
  const mission::Point along = t.at - m_.leg_from;
  if (mission::norm(along) < 1e-9) return true;
  return dot(p - t.at, along) >= 0.0;  // abeam of it or past
}

boat::Command MissionFollower::update(const boat::Observation& obs, double dt_s) {
  const mission::Point p{obs.north_m, obs.east_m};
  if (!m_.started) {
    m_.started = true;
    m_.start = p;
    m_.leg_from = p;
    m_.last = p;
    m_.wind_from_at_start = obs.true_wind_from_rad;
    m_.target = 0;
    plan_made_ = false;
  }
  if (mission_.task == mission::Task::kStationKeeping) return keeper_.steer(obs, dt_s, mission_.station.anchor);
  if (!plan_made_) make_plan();
  if (plan_.empty()) return line_.steer(obs, dt_s, {p, {p.north_m + 1.0, p.east_m}});

  m_.judge.add(mission_, p);
  const int credited = m_.judge.legs_done();
  while (m_.target < plan_.size() && reached(plan_[m_.target], p)) {
    m_.leg_from = plan_[m_.target].at;
    ++m_.target;
  }
  m_.last = p;
  if (mission_.task != mission::Task::kAreaScanning) sail_leg(credited, p);
  if (m_.target >= plan_.size()) {
    if (mission_.task == mission::Task::kAreaScanning) {
      m_.target = 0;  // scan again, from here
      m_.leg_from = p;
    } else {
      // Done: carry on along the last line, out past the finish.
      return line_.steer(obs, dt_s, current_line());
    }
  }
  const mission::Target& t = plan_[m_.target];
  if (t.through_line) {
    // Over the line's side without having crossed the line itself (round its end): back to the
    // near side, to the mirror image of the target, then across.
    const double d = mission::signed_distance(t.line, t.at);
    if ((mission::signed_distance(t.line, p) > 0.0) == (d > 0.0)) {
      const mission::Point n = mission::unit(mission::right_of(t.line.b - t.line.a));
      const mission::Point near = t.at - (2.0 * d) * n;
      m_.leg_from = p;
      return line_.steer(obs, dt_s, {p, near});
    }
  }
  // Past a point to reach without having come close enough, or past a line's target without
  // having crossed the line: start the line to it afresh from here.
  if ((t.reach_m > 0.0 || t.through_line) && mission::dot(p - t.at, t.at - m_.leg_from) > 0.0) m_.leg_from = p;
  const mission::Segment line{m_.leg_from, t.at};
  if (t.corridor_m > 0.0) return line_.steer(obs, dt_s, line, std::min(t.corridor_m, p_.line.corridor_m));
  if (t.reach_m > 0.0 && p_.narrow_corridor) {
    const double left = mission::distance(p, t.at);
    const double corridor = std::clamp(0.5 * left, std::min(t.reach_m, p_.line.corridor_m), p_.line.corridor_m);
    return line_.steer(obs, dt_s, line, corridor);
  }
  return line_.steer(obs, dt_s, line);
}

void MissionFollower::sail_leg(int credited, mission::Point p) {
  // The referee's rules, not the plan, say when a leg is done. Past every point the plan gives
  // for a leg they do not credit (a mark wound round the wrong way, as a boat tacking round it
  // can): back to that leg's first point. A leg credited before its last point (a mark wound
  // round half way along the arc): on to the next leg.
  const std::uint32_t n = static_cast<std::uint32_t>(plan_.size());
  const int leg = m_.target < n ? plan_[m_.target].leg : static_cast<int>(mission_.legs.size());
  if (leg == credited) return;
  std::uint32_t k = 0;
  while (k < n && plan_[k].leg < credited) ++k;
  m_.target = k;
  m_.leg_from = p;
}

mission::Segment MissionFollower::current_line() const {
  if (plan_.empty()) return {m_.leg_from, m_.leg_from};
  const std::size_t k = std::min<std::size_t>(m_.target, plan_.size() - 1);
  mission::Point from = m_.leg_from;
  if (k == plan_.size() - 1 && m_.target >= plan_.size())
    from = plan_.size() >= 2 ? plan_[plan_.size() - 2].at : m_.start;
  return {from, plan_[k].at};
}

MissionFollower::Memory MissionFollower::memory() const {
  Memory m = m_;
  m.line = line_.memory();
  m.keeper = keeper_.memory();
  return m;
}

void MissionFollower::restore(const Memory& m) {
  m_ = m;
  line_.restore(m.line);
  keeper_.restore(m.keeper);
  plan_made_ = false;  // rebuilt from the mission and the restored start
}

MissionFollowerParams read_mission_follower_params(core::ParamReader& r, const core::AnyParams& plant) {
  MissionFollowerParams p;
  {
    auto line = r.section("line");
    p.line = read_line_follower_params(*line, plant);
    line->reject_unknown();
  }
  {
    auto keeper = r.section("keeper");
    p.keeper = read_station_keeper_params(*keeper, plant);
    keeper->reject_unknown();
  }
  p.rounding_radius_m = r.number("rounding_radius_m", 1.0, 500.0, "m", p.rounding_radius_m);
  p.reach_share = r.number("reach_share", 0.1, 1.0, "", p.reach_share);
  p.narrow_corridor = r.boolean("narrow_corridor", p.narrow_corridor);
  p.scan_overrun_m = r.number("scan_overrun_m", 0.0, 500.0, "m", p.scan_overrun_m);
  return p;
}

}  // namespace leeway::control
