#include "leeway/control/station_keeper.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::control {

namespace {
// Below this speed over ground (m/s) the drift angle is noise: the filtered one is held.
constexpr double kDriftMinSpeed = 0.3;
// Through the water slower than this (m/s) in the no-go zone the boat is in irons: a tack is given up.
constexpr double kStalled = 0.1;
// The hover is left only when stemming the current comes this much nearer the wind than it
// needs to begin (rad), so that the wind's wander does not switch it on and off.
constexpr double kHoverHysteresis = 5.0 * std::numbers::pi / 180;
// The turn's duration is reckoned at this speed through the water or more (m/s).
constexpr double kTurnSpeedMin = 0.5;
// A boat heading within this of the heading asked for is on its leg, its turn behind it (rad).
constexpr double kOnLeg = 20.0 * core::kPi / 180;
}  // namespace

StationKeeper::StationKeeper(const StationKeeperParams& params) : p_(params) {
  const auto& p = p_;
  if (!(p.leg_half_length_m > -p.radius_m && p.half_width_m >= 0.0 && p.radius_m > 0.0 &&
        std::hypot(p.leg_half_length_m, p.half_width_m) < p.radius_m))
    throw core::InputError(fmt::format(
        "station keeper: the racetrack's corner (leg_half_length_m = {}, half_width_m = {}) must lie "
        "inside radius_m = {}",
        p.leg_half_length_m, p.half_width_m, p.radius_m));
  if (!(p.lookahead_m > 0.0 && p.k_heading > 0.0 && p.k_yaw_rate >= 0.0 && p.rudder_max_rad > 0.0 &&
        p.corridor_ratio >= 0.0))
    throw core::InputError("station keeper: lookahead_m, k_heading and rudder_max must be positive, "
                           "k_yaw_rate and corridor_ratio not negative");
  if (!(p.hover_radius_m >= 0.0 && p.hover_exit_m >= p.hover_radius_m))
    throw core::InputError(fmt::format("station keeper: needs 0 <= hover_radius_m ({}) <= hover_exit_m ({})",
                                       p.hover_radius_m, p.hover_exit_m));
  if (!(p.turn_radius_m >= 0.0 && p.current_filter_s >= 0.0 && p.descent_lookahead_s >= 0.0))
    throw core::InputError(
        "station keeper: turn_radius_m, current_filter_s and descent_lookahead_s must not be negative");
  if (!(p.foot_speed_mps >= 0.0 && p.foot_leeway_rad >= 0.0 && p.foot_off_rad < p.run_limit_rad))
    throw core::InputError(fmt::format(
        "station keeper: needs foot_speed_mps and foot_leeway >= 0, foot_off ({:.1f} deg) < run_limit",
        core::rad2deg(p.foot_off_rad)));
  if (!(p.close_hauled_rad > 0.0 && p.close_hauled_rad < p.run_limit_rad && p.run_limit_rad <= core::kPi))
    throw core::InputError(fmt::format(
        "station keeper: needs 0 < close_hauled < run_limit <= 180 deg (close_hauled = {:.1f} deg, "
        "run_limit = {:.1f} deg)",
        core::rad2deg(p.close_hauled_rad), core::rad2deg(p.run_limit_rad)));
}

boat::Command StationKeeper::steer(const boat::Observation& obs, double dt_s, const mission::Point& target) {
  // The wind's direction and the drift angle, filtered; the wind as a unit vector so it never wraps.
  const double keep_w = m_.started && p_.wind_filter_s > 0.0 ? std::exp(-dt_s / p_.wind_filter_s) : 0.0;
  m_.wind_n = keep_w * m_.wind_n + (1.0 - keep_w) * std::cos(obs.true_wind_from_rad);
  m_.wind_e = keep_w * m_.wind_e + (1.0 - keep_w) * std::sin(obs.true_wind_from_rad);
  if (obs.speed_over_ground_mps > kDriftMinSpeed) {
    const double beta = std::clamp(boat::drift_angle(obs), -p_.drift_max_rad, p_.drift_max_rad);
    const double keep_d = m_.started && p_.drift_filter_s > 0.0 ? std::exp(-dt_s / p_.drift_filter_s) : 0.0;
    m_.drift_rad = keep_d * m_.drift_rad + (1.0 - keep_d) * beta;
  }
  track_current(obs, dt_s);
  m_.started = true;
  const double upwind = std::atan2(m_.wind_e, m_.wind_n);  // where the wind comes from
  if (p_.hover_radius_m > 0.0) {
    boat::Command held;
    if (hover(obs, target, upwind, held)) return held;
  }

  // The racetrack's frame: w points upwind, c across the wind, 90 deg clockwise of it.
  const double wn = std::cos(upwind), we = std::sin(upwind);
  const double cn = -we, ce = wn;
  const double rn = obs.north_m - target.north_m, re = obs.east_m - target.east_m;
  const double y = rn * wn + re * we;  // upwind of the target (m)
  // Leg +1 runs along c, half_width downwind of the target; leg -1 back along -c upwind of it.
  // Past a leg's end the other begins: the boat, downwind of the new line, turns up through the
  // wind (a tack) at c's end, and bears away through a gybe at the other.
  const double off_heading = core::wrap_pi(obs.heading_rad - upwind);
  if (m_.leg == 0) m_.leg = off_heading >= 0.0 ? 1 : -1;
  auto cross_track = [&] { return y + m_.leg * p_.half_width_m; };  // + upwind of the leg's line
  double e = cross_track();
  const double along = m_.leg * (rn * cn + re * ce);
  if (along > p_.leg_half_length_m + p_.corridor_ratio * std::abs(e) + turn_lead(obs, upwind)) {
    m_.leg = -m_.leg;
    ++m_.legs_sailed;
    m_.on_leg = false;
    e = cross_track();
  }

  // The course over the ground back onto the line, the heading that makes it good, kept out of
  // the no-go zone and off a dead run on the side it lies.
  const double la = lookahead(e, upwind);
  const double chi_d = std::atan2(m_.leg * ce * la - e * we, m_.leg * cn * la - e * wn);
  // The side of the wind is the course's: the drift, large and erratic on a run in a current,
  // must not flip the tack when the course lies near the wind.
  const double course_off = core::wrap_pi(chi_d - upwind);
  const double side = course_off != 0.0 ? core::sign(course_off) : m_.leg;
  double off = core::wrap_pi(chi_d - m_.drift_rad - upwind);
  if (core::sign(off) != side) off = 0.0;
  off = side * std::clamp(std::abs(off), close_hauled(obs), p_.run_limit_rad);
  // The shortest turn to it goes through the wind: a tack, begun only with way on and then held
  // until the bow is through, unless the boat stops in irons. Too slow to tack, it wears round
  // instead (turns the long way, through a gybe), which needs no way on.
  const bool through_wind = core::sign(off_heading) != side && std::abs(off_heading) + std::abs(off) < core::kPi;
  // Either manoeuvre, once begun, is held until the turn no longer goes through the wind.
  if (!through_wind) {
    m_.tacking = m_.wearing = false;
  } else if (!m_.wearing &&
             (!m_.tacking || (obs.surge_water_mps < kStalled && std::abs(off_heading) < p_.close_hauled_rad))) {
    m_.tacking = obs.surge_water_mps >= p_.tack_speed_mps;
    m_.wearing = !m_.tacking;
  }
  if (m_.wearing) off = (off_heading >= 0.0 ? 1.0 : -1.0) * p_.run_limit_rad;
  m_.heading_d_rad = core::wrap_pi(upwind + off);

  // Rudder + turns to port: a heading to starboard of the desired one, or a turn to starboard,
  // asks for port rudder.
  const double error = core::wrap_pi(obs.heading_rad - m_.heading_d_rad);
  const double rudder =
      std::clamp(p_.k_heading * error + p_.k_yaw_rate * obs.yaw_rate_rps, -p_.rudder_max_rad, p_.rudder_max_rad);
  return {rudder, sail(obs)};
}

double StationKeeper::sail(const boat::Observation& obs) {
  const double awa = obs.apparent_wind_angle_rad, a = std::abs(awa);
  double attack = std::min(p_.attack_max_rad, p_.attack_share * a);
  if (p_.speed_max_mps > 0.0 && obs.surge_water_mps > p_.speed_max_mps)
    attack *= std::max(0.0, 1.0 - p_.speed_ease_per_mps * (obs.surge_water_mps - p_.speed_max_mps));
  double boom = a - attack + p_.heel_ease_gain * std::max(0.0, std::abs(obs.roll_rad) - p_.heel_limit_rad);
  boom = std::clamp(boom, 0.0, std::min(p_.sail_max_rad, a));
  // To leeward; within the margin of dead aft the boom stays where it is.
  const int leeward = awa >= 0.0 ? 1 : -1;
  if (m_.boom_side == 0 || a < core::kPi - p_.gybe_margin_rad) m_.boom_side = leeward;
  return m_.boom_side * boom;
}

bool StationKeeper::hover(const boat::Observation& obs, const mission::Point& target, double upwind,
                          boat::Command& out) {
  const double current = std::hypot(m_.current_n, m_.current_e);
  const double to_n = target.north_m - obs.north_m, to_e = target.east_m - obs.east_m;
  const double dist = std::hypot(to_n, to_e);
  // Stemming the current must lie near enough a course out of the no-go zone for the pull to the
  // target to make up the rest: the hover holds its tack, too slow to tack.
  const double stem_signed = core::wrap_pi(std::atan2(-m_.current_e, -m_.current_n) - upwind);
  const double stem_off = std::abs(stem_signed);
  // Begun only on the tack that stems it (or any, to stem it on a run), so that the hover, slow,
  // never has to turn through the wind.
  const bool on_its_tack = stem_off >= core::kPi - p_.gybe_margin_rad ||
                           (core::wrap_pi(obs.heading_rad - upwind) >= 0.0) == (stem_signed >= 0.0);
  if (m_.hovering)
    m_.hovering = dist <= p_.hover_exit_m && current >= 0.5 * p_.hover_current_min_mps &&
                  stem_off >= p_.hover_stem_min_rad - kHoverHysteresis;
  else if (dist <= p_.hover_radius_m && current >= p_.hover_current_min_mps &&
           stem_off >= p_.hover_stem_min_rad && on_its_tack && !m_.tacking && !m_.wearing) {
    m_.hovering = true;
    m_.hover_side = 0;
  }
  if (!m_.hovering) {
    if (m_.hover_side != 0) {  // just left: the racetrack takes the leg the heading is on
      m_.leg = 0;
      m_.tacking = m_.wearing = false;
      m_.hover_side = 0;
    }
    return false;
  }
  // Over the ground toward the target, slower than the current so that the course through the
  // water stays within asin(share) of stemming it; through the water, that less the current.
  double gn = p_.hover_gain_ps * to_n, ge = p_.hover_gain_ps * to_e;
  const double g = std::hypot(gn, ge), g_max = std::min(p_.hover_speed_mps, p_.hover_speed_share * current);
  if (g > g_max) gn *= g_max / g, ge *= g_max / g;
  const double wn = gn - m_.current_n, we = ge - m_.current_e;
  const double speed_d = std::max(p_.hover_min_speed_mps, std::hypot(wn, we));
  const double off = core::wrap_pi(std::atan2(we, wn) - upwind);
  // The side changes only across the run (a gybe), and only once the course asked for is clearly
  // over: the boat is too slow to tack.
  const int side = off >= 0.0 ? 1 : -1;
  if (m_.hover_side == 0 || (side != m_.hover_side && std::abs(off) < core::kPi - p_.gybe_margin_rad &&
                             std::abs(off) > 0.5 * core::kPi))
    m_.hover_side = side;
  const double along = side == m_.hover_side ? std::abs(off) : (std::abs(off) > 0.5 * core::kPi ? core::kPi : 0.0);
  m_.heading_d_rad = core::wrap_pi(upwind + m_.hover_side * std::clamp(along, p_.close_hauled_rad, p_.run_limit_rad));
  const double error = core::wrap_pi(obs.heading_rad - m_.heading_d_rad);
  out.rudder_rad =
      std::clamp(p_.k_heading * error + p_.k_yaw_rate * obs.yaw_rate_rps, -p_.rudder_max_rad, p_.rudder_max_rad);
  // The sheet: eased toward luffing above the speed asked for, or hauled in on a run, where the
  // sail cannot be eased past square.
  const double full = sail(obs), a = std::abs(obs.apparent_wind_angle_rad);
  const double ease = std::clamp(p_.hover_ease_per_mps * (obs.surge_water_mps - speed_d), 0.0, 1.0);
  double boom = std::abs(full);
  // Eased past the apparent wind, the sail lies along it and pulls nothing; a sheet eased only to
  // it still pulls hard at a degree of attack.
  boom = a <= p_.sail_max_rad ? boom + ease * (std::min(a + p_.hover_luff_rad, p_.sail_max_rad) - boom)
                             : boom * (1.0 - ease);
  out.sail_rad = m_.boom_side * boom;
  return true;
}

// The current: the velocity over the ground less that through the water, both in body axes,
// low-pass filtered; kept only for what uses it (the hover, the turn's lead, the descent).
void StationKeeper::track_current(const boat::Observation& obs, double dt_s) {
  if (p_.hover_radius_m <= 0.0 && p_.turn_radius_m <= 0.0 && p_.descent_lookahead_s <= 0.0) return;
  const double bx = obs.surge_mps - obs.surge_water_mps, by = obs.sway_mps - obs.sway_water_mps;
  const double ch = std::cos(obs.heading_rad), sh = std::sin(obs.heading_rad);
  const double keep = m_.started && p_.current_filter_s > 0.0 ? std::exp(-dt_s / p_.current_filter_s) : 0.0;
  m_.current_n = keep * m_.current_n + (1.0 - keep) * (bx * ch - by * sh);
  m_.current_e = keep * m_.current_e + (1.0 - keep) * (bx * sh + by * ch);
}

// How much farther along the axis than leg_half_length_m the leg may run before its turn (m):
// R sin(a0) less the current's drift along the leg over the quarter turn to the farthest point,
// a0 the heading off the leg's direction toward the turn's side (upwind before the tack at leg
// +1's end, downwind before the gybe at leg -1's). 0 for a beam reach in still water, and for a
// boat headed back against the leg.
double StationKeeper::turn_lead(const boat::Observation& obs, double upwind) {
  if (p_.turn_radius_m <= 0.0) return 0.0;
  if (std::abs(core::wrap_pi(obs.heading_rad - m_.heading_d_rad)) < kOnLeg) m_.on_leg = true;
  if (!m_.on_leg) return 0.0;
  const double dn = -m_.leg * std::sin(upwind), de = m_.leg * std::cos(upwind);  // the leg's direction
  const double tn = m_.leg * std::cos(upwind), te = m_.leg * std::sin(upwind);   // the turn's side
  const double hn = std::cos(obs.heading_rad), he = std::sin(obs.heading_rad);
  if (hn * dn + he * de <= 0.0) return 0.0;  // headed back against the leg: no turn to come
  const double a0 = std::atan2(hn * tn + he * te, hn * dn + he * de);
  const double quarter_s = std::max(0.0, core::kPi / 2 - a0) * p_.turn_radius_m / std::max(obs.surge_water_mps, kTurnSpeedMin);
  return p_.turn_radius_m * std::sin(a0) - (m_.current_n * dn + m_.current_e * de) * quarter_s;
}

// The close-hauled limit: widened while footing off to build way (foot_speed_mps), which begins
// when the keel stalls (leeway past foot_leeway_rad) and lasts until the boat has way on again.
double StationKeeper::close_hauled(const boat::Observation& obs) {
  if (p_.foot_speed_mps <= 0.0) return p_.close_hauled_rad;
  const double u = obs.surge_water_mps;
  const double leeway = std::atan2(std::abs(obs.sway_water_mps), std::max(u, 1e-3));
  if (u >= p_.foot_speed_mps) m_.footing = false;
  else if (leeway > p_.foot_leeway_rad) m_.footing = true;
  if (!m_.footing) return p_.close_hauled_rad;
  const double lacking = 1.0 - std::max(0.0, u) / p_.foot_speed_mps;
  return p_.close_hauled_rad + lacking * std::max(0.0, p_.foot_off_rad - p_.close_hauled_rad);
}

double StationKeeper::lookahead(double cross_track_m, double upwind) const {
  if (p_.descent_lookahead_s <= 0.0 || cross_track_m <= 0.0) return p_.lookahead_m;
  const double downwind_mps = -(m_.current_n * std::cos(upwind) + m_.current_e * std::sin(upwind));
  return p_.lookahead_m + p_.descent_lookahead_s * std::max(0.0, downwind_mps);
}

StationKeeperParams read_station_keeper_params(core::ParamReader& r, const core::AnyParams& plant) {
  StationKeeperParams c;
  double rudder_max_deg = 45.0, sail_max_deg = 90.0;
  // Each built-in boat gets the racetrack and laws its runs were tuned with (docs/model-notes.md,
  // section 14), so that a mission follower's keeper holds as the keeper's own scenarios do.
  if (const auto* m3 = plant.get_if<boat::melin3dof::Params>()) {
    rudder_max_deg = core::rad2deg(m3->rudder_max);
    sail_max_deg = core::rad2deg(m3->sail_max);
    c.leg_half_length_m = -1.0;
    c.half_width_m = 2.0;
    c.k_heading = 2.0;
    c.speed_max_mps = 1.0;
    c.hover_radius_m = 8.0;
    c.hover_exit_m = 12.0;
  } else if (const auto* w4 = plant.get_if<boat::wille4dof::Params>()) {
    rudder_max_deg = core::rad2deg(w4->sigma_sat);
    sail_max_deg = core::rad2deg(w4->lambda_sat);
    c.leg_half_length_m = -3.0;
    c.half_width_m = 4.0;
    c.attack_share = 1.0;
    c.attack_max_rad = core::deg2rad(35.0);
    c.tack_speed_mps = 1.0;
    // Its turning circle at full rudder: the rudder's lever over the sine of its limit (6.45 m).
    c.turn_radius_m = w4->l4 / std::sin(w4->sigma_sat);
    c.descent_lookahead_s = 45.0;
    // Foot off until it makes 2 m/s, a little under its speed close hauled in 5 m/s (model-notes 14).
    c.foot_speed_mps = 2.0;
  }
  c.target.north_m = r.number("target_north_m", -1e7, 1e7, "m", 0.0);
  c.target.east_m = r.number("target_east_m", -1e7, 1e7, "m", 0.0);
  c.radius_m = r.number("radius_m", 0.1, 1e5, "m", c.radius_m);
  c.leg_half_length_m = r.number("leg_half_length_m", -1e5, 1e5, "m", c.leg_half_length_m);
  c.half_width_m = r.number("half_width_m", 0, 1e5, "m", c.half_width_m);
  c.corridor_ratio = r.number("corridor_ratio", 0, 100, "", c.corridor_ratio);
  c.turn_radius_m = r.number("turn_radius_m", 0, 1e3, "m", c.turn_radius_m);
  c.descent_lookahead_s = r.number("descent_lookahead_s", 0, 1e4, "s", c.descent_lookahead_s);
  c.foot_speed_mps = r.number("foot_speed_mps", 0, 100, "m/s", c.foot_speed_mps);
  c.foot_leeway_rad = r.degrees("foot_leeway_deg", 0, 90, core::rad2deg(c.foot_leeway_rad));
  c.foot_off_rad = r.degrees("foot_off_deg", 1, 180, core::rad2deg(c.foot_off_rad));
  c.current_filter_s = r.number("current_filter_s", 0, 1000, "s", c.current_filter_s);
  c.lookahead_m = r.number("lookahead_m", 0.1, 1e5, "m", c.lookahead_m);
  c.close_hauled_rad = r.degrees("close_hauled_deg", 1, 179, core::rad2deg(c.close_hauled_rad));
  c.run_limit_rad = r.degrees("run_limit_deg", 2, 180, core::rad2deg(c.run_limit_rad));
  c.tack_speed_mps = r.number("tack_speed_mps", 0, 100, "m/s", c.tack_speed_mps);
  c.k_heading = r.number("k_heading", 1e-6, 1e3, "rad/rad", c.k_heading);
  c.k_yaw_rate = r.number("k_yaw_rate", 0, 1e3, "s", c.k_yaw_rate);
  c.rudder_max_rad = r.degrees("rudder_max_deg", 1, 90, rudder_max_deg);
  c.wind_filter_s = r.number("wind_filter_s", 0, 1000, "s", c.wind_filter_s);
  c.drift_filter_s = r.number("drift_filter_s", 0, 1000, "s", c.drift_filter_s);
  c.drift_max_rad = r.degrees("drift_max_deg", 0, 90, core::rad2deg(c.drift_max_rad));
  c.attack_share = r.number("attack_share", 0, 1, "", c.attack_share);
  c.attack_max_rad = r.degrees("attack_max_deg", 0, 90, core::rad2deg(c.attack_max_rad));
  c.sail_max_rad = r.degrees("sail_max_deg", 1, 180, sail_max_deg);
  c.speed_max_mps = r.number("speed_max_mps", 0, 100, "m/s", c.speed_max_mps);
  c.speed_ease_per_mps = r.number("speed_ease_per_mps", 0, 100, "s/m", c.speed_ease_per_mps);
  c.heel_limit_rad = r.degrees("heel_limit_deg", 0, 90, core::rad2deg(c.heel_limit_rad));
  c.heel_ease_gain = r.number("heel_ease_gain", 0, 100, "rad/rad", c.heel_ease_gain);
  c.gybe_margin_rad = r.degrees("gybe_margin_deg", 0, 90, core::rad2deg(c.gybe_margin_rad));
  c.hover_radius_m = r.number("hover_radius_m", 0, 1e5, "m", c.hover_radius_m);
  c.hover_exit_m = r.number("hover_exit_m", 0, 1e5, "m", std::max(c.hover_exit_m, c.hover_radius_m));
  c.hover_current_min_mps = r.number("hover_current_min_mps", 0, 100, "m/s", c.hover_current_min_mps);
  c.hover_stem_min_rad = r.degrees("hover_stem_min_deg", 0, 180, core::rad2deg(c.hover_stem_min_rad));
  c.hover_gain_ps = r.number("hover_gain_ps", 0, 100, "1/s", c.hover_gain_ps);
  c.hover_speed_mps = r.number("hover_speed_mps", 0, 100, "m/s", c.hover_speed_mps);
  c.hover_speed_share = r.number("hover_speed_share", 0, 1, "", c.hover_speed_share);
  c.hover_min_speed_mps = r.number("hover_min_speed_mps", 0, 100, "m/s", c.hover_min_speed_mps);
  c.hover_ease_per_mps = r.number("hover_ease_per_mps", 0, 1000, "s/m", c.hover_ease_per_mps);
  c.hover_luff_rad = r.degrees("hover_luff_deg", 0, 90, core::rad2deg(c.hover_luff_rad));
  try {
    StationKeeper check(c);
  } catch (const core::InputError& e) {
    throw core::InputError(r.where("") + ": " + e.what());
  }
  return c;
}

}  // namespace leeway::control
