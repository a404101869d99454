#include "leeway/control/line_follower.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::control {

using core::kPi;
using core::wrap_pi;

const char* to_string(Manoeuvre m) {
  switch (m) {
    case Manoeuvre::kSail: return "sail";
    case Manoeuvre::kTack: return "tack";
    case Manoeuvre::kGybeSheetIn: return "gybe_sheet_in";
    case Manoeuvre::kGybeTurn: return "gybe_turn";
    case Manoeuvre::kRecover: return "recover";
  }
  return "?";
}

double cross_track_error(const mission::Segment& line, double north_m, double east_m) {
  const double bn = line.b.north_m - line.a.north_m, be = line.b.east_m - line.a.east_m;
  const double len = std::hypot(bn, be);
  if (len == 0.0) return 0.0;
  // Step 1, det(b - a, m - a) / |b - a| with x north and y east: the formula keeps its printed
  // form in the NED frame, whose angles run clockwise, so e > 0 is to starboard of a -> b.
  return (bn * (east_m - line.a.east_m) - be * (north_m - line.a.north_m)) / len;
}

namespace {

// Does the shortest turn from heading theta by delta pass the direction dir?
bool turn_passes(double theta, double delta, double dir) {
  const double a = wrap_pi(dir - theta);
  return a != 0.0 && core::sign(a) == core::sign(delta) && std::abs(a) < std::abs(delta);
}

void require(bool ok, const char* what, double value) {
  if (!ok) throw core::InputError(fmt::format("line follower: {} (got {})", what, value));
}

}  // namespace

LineFollower::LineFollower(const LineFollowerParams& params) : p_(params) {
  const double len = std::hypot(p_.line.b.north_m - p_.line.a.north_m, p_.line.b.east_m - p_.line.a.east_m);
  require(len > 0.0, "the line needs two distinct points a and b", len);
  require(p_.corridor_m > 0.0, "corridor_m must be > 0", p_.corridor_m);
  require(p_.incidence_rad > 0.0 && p_.incidence_rad <= kPi / 2, "the incidence must be in (0, 90] deg",
          core::rad2deg(p_.incidence_rad));
  require(p_.close_hauled_rad > 0.0 && p_.close_hauled_rad < kPi / 2, "the close-hauled angle must be in (0, 90) deg",
          core::rad2deg(p_.close_hauled_rad));
  require(p_.downwind_rad >= 0.0 && p_.downwind_rad < kPi / 2, "the downwind angle must be in [0, 90) deg",
          core::rad2deg(p_.downwind_rad));
  require(p_.rudder_max_rad > 0.0, "rudder_max must be > 0", p_.rudder_max_rad);
  require(p_.yaw_damping_s >= 0.0, "yaw_damping_s must be >= 0", p_.yaw_damping_s);
  require(p_.sail_max_rad > 0.0, "sail_max must be > 0", p_.sail_max_rad);
  require(p_.gybe_sheet_rad >= 0.0 && p_.gybe_sheet_rad <= p_.sail_max_rad,
          "the gybe sheet must be in [0, sail_max]", core::rad2deg(p_.gybe_sheet_rad));
  require(p_.by_the_lee_rad >= 0.0 && p_.by_the_lee_rad < kPi / 2, "by_the_lee must be in [0, 90) deg",
          core::rad2deg(p_.by_the_lee_rad));
  require(p_.manoeuvre_done_rad > 0.0 && p_.manoeuvre_done_rad < kPi / 2,
          "the manoeuvre tolerance must be in (0, 90) deg", core::rad2deg(p_.manoeuvre_done_rad));
  require(p_.in_irons_rad > 0.0 && p_.in_irons_rad < kPi / 2, "in_irons must be in (0, 90) deg",
          core::rad2deg(p_.in_irons_rad));
  require(p_.gybe_sheet_wait_s >= 0.0, "gybe_sheet_wait_s must be >= 0", p_.gybe_sheet_wait_s);
  require(p_.gybe_timeout_s > 0.0, "gybe_timeout_s must be > 0", p_.gybe_timeout_s);
  require(p_.in_irons_timeout_s > 0.0, "in_irons_timeout_s must be > 0", p_.in_irons_timeout_s);
  require(p_.recover_s > 0.0, "recover_s must be > 0", p_.recover_s);
  require(p_.recover_speed_ratio >= 0.0, "recover_speed_ratio must be >= 0", p_.recover_speed_ratio);
  require(p_.tack_speed_mps >= 0.0, "tack_speed_mps must be >= 0", p_.tack_speed_mps);
  require(p_.irons_boom_rad >= 0.0 && p_.irons_boom_rad <= p_.sail_max_rad, "the boom in irons must be in [0, sail_max]",
          core::rad2deg(p_.irons_boom_rad));
  require(p_.irons_out_rad >= p_.in_irons_rad && p_.irons_out_rad < kPi, "irons_out must be in [in_irons, 180) deg",
          core::rad2deg(p_.irons_out_rad));
  require(p_.foot_rad >= 0.0 && p_.close_hauled_rad + p_.foot_rad < kPi, "foot must be >= 0, close_hauled + foot < 180 deg",
          core::rad2deg(p_.foot_rad));
  require(p_.foot_speed_ratio >= 0.0, "foot_speed_ratio must be >= 0", p_.foot_speed_ratio);
}

boat::Command LineFollower::steer(const boat::Observation& obs, double dt_s, const mission::Segment& line) {
  return steer(obs, dt_s, line, p_.corridor_m);
}

boat::Command LineFollower::steer(const boat::Observation& obs, double dt_s, const mission::Segment& line,
                                  double corridor_m) {
  const double wind_from = obs.true_wind_from_rad;
  const double psi = wind_from + kPi;  // psi: where the true wind blows toward
  const double theta = obs.heading_rad;
  const double twa = wrap_pi(wind_from - theta);  // true wind off the bow, + from starboard

  // Steps 1, 3, 4: the distance to the line, its direction and the heading attracted to it.
  const double bn = line.b.north_m - line.a.north_m, be = line.b.east_m - line.a.east_m;
  const double e = cross_track_error(line, obs.north_m, obs.east_m);
  const double phi = bn == 0.0 && be == 0.0 ? std::atan2(line.b.east_m - obs.east_m, line.b.north_m - obs.north_m)
                                            : std::atan2(be, bn);
  const double r = corridor_m;
  const double theta_star = phi - (2.0 * p_.incidence_rad / kPi) * std::atan(e / r);

  // Step 5 and its downwind mirror: which zone the course or the line lies in.
  const auto no_go = [&](double h) { return std::cos(psi - h) + std::cos(p_.close_hauled_rad) < 0.0; };
  const auto dead_run = [&](double h) { return std::cos(psi - h) > std::cos(p_.downwind_rad); };
  const bool inside = std::abs(e) < r;
  const bool upwind = no_go(theta_star) || (inside && no_go(phi));
  const bool downwind = !upwind && (dead_run(theta_star) || (inside && dead_run(phi)));

  // Step 2: the tack, switched only beyond r / 2 from the line; first set to the tack the boat
  // is nearer (close hauled on q has the wind from starboard for q = +1; on a run from port).
  if (std::abs(e) > r / 2.0) {
    m_.q = e > 0.0 ? 1 : -1;
  } else if (m_.q == 0) {
    const int starboard = twa >= 0.0 ? 1 : -1;
    m_.q = downwind ? -starboard : starboard;
  }
  // Slower than a tack needs, foot off for speed (a boat that rounds up when slow gathers way).
  const bool slow = obs.surge_water_mps < p_.foot_speed_ratio * obs.true_wind_speed_mps;
  const double closest = p_.close_hauled_rad + (slow ? p_.foot_rad : 0.0);
  const double target = upwind     ? wind_from - m_.q * closest
                        : downwind ? psi - m_.q * p_.downwind_rad
                                   : theta_star;
  if (!m_.started) {
    m_.theta_bar = target;
    m_.boom_side = static_cast<int>(boat::leeward_boom_sign(obs));
    m_.started = true;
  }

  // The boom's side (boom actuator): leeward, but changed only when the apparent wind is more
  // than by_the_lee on the boom's side, so that a dead run's yaw does not swing it across at
  // every wave of the wind; in a gybe, sheeted in, as soon as the wind is on its side, once.
  const double awa = obs.apparent_wind_angle_rad;
  const int leeward = static_cast<int>(boat::leeward_boom_sign(obs));
  const bool gybe_turn = m_.manoeuvre == Manoeuvre::kGybeTurn;
  if (leeward != m_.boom_side && (gybe_turn ? !m_.boom_crossed : std::abs(awa) < kPi - p_.by_the_lee_rad)) {
    m_.boom_side = leeward;
    m_.boom_crossed = gybe_turn;
  }

  // The manoeuvre: a change of heading through the wind is a tack, through dead downwind a gybe.
  m_.timer_s += dt_s;
  m_.in_irons_s = std::abs(twa) < p_.in_irons_rad ? m_.in_irons_s + dt_s : 0.0;
  const auto enter = [&](Manoeuvre m) {
    m_.manoeuvre = m;
    m_.timer_s = 0.0;
    m_.boom_crossed = false;
  };
  const double to_target = wrap_pi(target - theta);
  double theta_bar = target;
  switch (m_.manoeuvre) {
    case Manoeuvre::kSail:
      if (!turn_passes(theta, to_target, wind_from)) {
        m_.tack_held_s = 0.0;
        if (turn_passes(theta, to_target, psi)) {
          enter(Manoeuvre::kGybeSheetIn);
          theta_bar = m_.theta_bar;
        }
      } else if (obs.surge_water_mps < p_.tack_speed_mps && m_.tack_held_s < 3.0 * p_.recover_s) {
        // Too slow to come through the wind (a heavy boat out of a failed tack, or started head
        // to wind): close hauled on this tack until it has way on.
        m_.tack_held_s += dt_s;
        theta_bar = wind_from - (twa >= 0.0 ? 1.0 : -1.0) * closest;
      } else {
        m_.tack_held_s = 0.0;
        enter(Manoeuvre::kTack);
      }
      break;
    case Manoeuvre::kTack:
      if (std::abs(to_target) < p_.manoeuvre_done_rad) {
        ++m_.tacks;
        enter(Manoeuvre::kSail);
      }
      break;
    case Manoeuvre::kGybeSheetIn:
      // Hold the old course until the sail is in; give up the gybe if it is no longer wanted.
      if (!turn_passes(theta, to_target, psi)) {
        enter(Manoeuvre::kSail);
      } else if (m_.timer_s >= p_.gybe_sheet_wait_s ||
                 std::abs(obs.sail_rad) <= p_.gybe_sheet_rad + core::deg2rad(2.0)) {
        enter(Manoeuvre::kGybeTurn);
      } else {
        theta_bar = m_.theta_bar;
      }
      break;
    case Manoeuvre::kGybeTurn:
      // Done on the new course with the boom across: easing out before it crossed would let the
      // wind slam it over.
      if (std::abs(to_target) < p_.manoeuvre_done_rad && m_.boom_side == leeward) {
        ++m_.gybes;
        enter(Manoeuvre::kSail);
      } else if (m_.timer_s >= p_.gybe_timeout_s) {
        enter(Manoeuvre::kSail);
      }
      break;
    case Manoeuvre::kRecover:
      // Retry with way on: a heavy boat needs more than recover_s to gather it from rest, timed
      // from when the bow is out of irons (the turn out, astern, takes its own time).
      if (p_.slow_recovery && std::abs(twa) < p_.in_irons_rad) m_.timer_s = 0.0;
      if (m_.timer_s >= p_.recover_s && (obs.surge_water_mps >= p_.recover_speed_ratio * obs.true_wind_speed_mps ||
                                         m_.timer_s >= 3.0 * p_.recover_s))
        enter(Manoeuvre::kSail);
      break;
  }
  // A failed tack (not done in the timeout, too slow to come round) or any stall head to wind:
  // bear away on the side the wind is on now, to a beam reach, regain way, then try again.
  const bool tack_failed = m_.manoeuvre == Manoeuvre::kTack && m_.timer_s >= p_.in_irons_timeout_s;
  if (m_.manoeuvre != Manoeuvre::kRecover && (tack_failed || m_.in_irons_s >= p_.in_irons_timeout_s)) {
    if (m_.manoeuvre == Manoeuvre::kTack) ++m_.failed_tacks;
    enter(Manoeuvre::kRecover);
    m_.recover_side = twa >= 0.0 ? 1 : -1;
    m_.irons_cleared = false;
    m_.tack_held_s = 0.0;
  }
  if (m_.manoeuvre == Manoeuvre::kRecover) theta_bar = wind_from - m_.recover_side * kPi / 2;
  m_.theta_bar = theta_bar;
  const bool gybing = m_.manoeuvre == Manoeuvre::kGybeSheetIn || m_.manoeuvre == Manoeuvre::kGybeTurn;

  // Step 6: the rudder. Positive rudder turns the boat to port, so a heading to starboard of
  // theta_bar (theta - theta_bar > 0) takes positive rudder: the printed sign carries over.
  const double err = wrap_pi(theta - theta_bar);
  // Out of irons once the bow has come irons_out off the wind; back in only within in_irons.
  if (std::abs(twa) < p_.in_irons_rad) m_.irons_cleared = false;
  if (std::abs(twa) >= p_.irons_out_rad) m_.irons_cleared = true;
  const bool in_irons = m_.manoeuvre == Manoeuvre::kRecover && !m_.irons_cleared;
  // Recovering (slow: the rudder's force goes with the speed squared) full rudder until near the
  // heading wanted.
  const bool full = in_irons || (p_.slow_recovery && m_.manoeuvre == Manoeuvre::kRecover &&
                                  std::abs(err) > p_.manoeuvre_done_rad);
  double rudder = std::cos(err) >= 0.0 && !full ? p_.rudder_max_rad * std::sin(err)
                                                    : p_.rudder_max_rad * core::sign(std::sin(err));
  rudder = std::clamp(rudder + p_.yaw_damping_s * obs.yaw_rate_rps, -p_.rudder_max_rad, p_.rudder_max_rad);
  // Going astern (blown back in irons) the water meets the rudder from aft and turns the boat
  // the other way.
  if (p_.astern_rudder_reversal && obs.surge_water_mps < 0.0) rudder = -rudder;

  // Step 7: the sheet, in close hauled and out running; sheeted in through a gybe.
  double sheet = std::min(kPi / 2 * (std::cos(psi - theta_bar) + 1.0) / 2.0, p_.sail_max_rad);
  if (gybing) sheet = std::min(sheet, p_.gybe_sheet_rad);
  double sail;
  if (p_.sail_actuator == SailActuator::kSheet) {
    // Tacking or in irons, a sheet eased to the new course's length lets the sail lie along the
    // wind, slack: no drive, the boat stops, and the rudder (whose force goes with the speed) has
    // nothing to turn with. Held to half the apparent wind's angle off the bow the sail draws
    // (the most drive for that angle) and the boat keeps or gathers way.
    if (in_irons || m_.manoeuvre == Manoeuvre::kTack) sheet = std::min(sheet, std::abs(awa) / 2.0);
    sail = leeward * sheet;  // the plant takes |sheet| and lets the wind choose the side
  } else {
    // A boom servo: the sheet's length as a boom angle on the boom's side, never wider than the
    // apparent wind (where a slack sheet would let the sail lie, so never backed), less the
    // angle of attack boom_attack when one is set.
    const double widest = std::max(std::abs(awa) - p_.boom_attack_rad, 0.0);
    // Out of irons, gathering way: the sail luffs closer than a beam reach (its yaw moment, which
    // the rudder cannot yet match, gone) and draws from there out.
    const double ease = m_.manoeuvre == Manoeuvre::kRecover
                            ? std::clamp((kPi / 2 - std::abs(twa)) / (kPi / 2 - p_.in_irons_rad), 0.0, 1.0)
                            : 0.0;
    double boom = std::min(sheet, widest);
    boom += ease * std::max(std::abs(awa) - boom, 0.0);
    sail = m_.boom_side * std::min(boom, p_.sail_max_rad);
    // In irons, the sheet let go and the boom pushed out on the side it takes on the tack to come
    // (to port for recover_side = +1, the wind to come from starboard): the wind on it pushes the
    // boat astern and its drag, far out on that side, the bow off. Backed to windward instead, a
    // sail plan aft of the pivot turns the bow back into the wind (docs/model-notes.md).
    if (in_irons) sail = m_.recover_side * p_.irons_boom_rad;
  }
  return {rudder, sail};
}

LineFollowerParams read_line_follower_params(core::ParamReader& r, const core::AnyParams& plant) {
  LineFollowerParams c;
  c.line.a.north_m = r.number("a_north_m", -1e7, 1e7, "m", 0.0);
  c.line.a.east_m = r.number("a_east_m", -1e7, 1e7, "m", 0.0);
  c.line.b.north_m = r.number("b_north_m", -1e7, 1e7, "m", 100.0);
  c.line.b.east_m = r.number("b_east_m", -1e7, 1e7, "m", 0.0);
  c.corridor_m = r.number("corridor_m", 0.1, 1e5, "m", 40.0);
  c.incidence_rad = r.degrees("incidence_deg", 1, 90, 45.0);
  const auto* m3 = plant.get_if<boat::melin3dof::Params>();
  const auto* w4 = plant.get_if<boat::wille4dof::Params>();
  // Defaults from the boat: its actuator limits; the boom of paper 1's boat no wider than 85 deg,
  // where a real boom meets the shrouds (its lambda_sat is 110 deg).
  const double rudder_max = m3 ? m3->rudder_max : w4 ? w4->sigma_sat : kPi / 4;
  const double sail_max = m3 ? m3->sail_max : w4 ? std::min(w4->lambda_sat, core::deg2rad(85.0)) : kPi / 2;
  // Close hauled: paper 1's boat makes its best VMG at 45 deg (its polar); paper 2's boat beats
  // fastest at 40 deg (docs/missions.md).
  c.close_hauled_rad = r.degrees("close_hauled_deg", 1, 89, m3 ? 40.0 : 45.0);
  c.downwind_rad = r.degrees("downwind_deg", 0, 89, 20.0);
  c.rudder_max_rad = r.degrees("rudder_max_deg", 1, 90, core::rad2deg(rudder_max));
  c.yaw_damping_s = r.number("yaw_damping_s", 0, 100, "s", 0.0);
  c.sail_max_rad = r.degrees("sail_max_deg", 1, 180, core::rad2deg(sail_max));
  const bool sheeted = m3 != nullptr;
  c.sail_actuator = read_sail_actuator(r, plant);
  c.gybe_sheet_rad = r.degrees("gybe_sheet_deg", 0, 90, 10.0);
  c.gybe_sheet_wait_s = r.number("gybe_sheet_wait_s", 0, 60, "s", 3.0);
  c.gybe_timeout_s = r.number("gybe_timeout_s", 0.1, 600, "s", 30.0);
  c.by_the_lee_rad = r.degrees("by_the_lee_deg", 0, 45, 10.0);
  c.manoeuvre_done_rad = r.degrees("manoeuvre_done_deg", 0.1, 89, 15.0);
  c.in_irons_rad = r.degrees("in_irons_deg", 1, 89, 30.0);
  c.in_irons_timeout_s = r.number("in_irons_timeout_s", 0.1, 600, "s", 14.0);
  c.recover_s = r.number("recover_s", 0.1, 600, "s", 10.0);
  // Paper 1's sail (its foil table) drives best close hauled at about 30 deg of attack, where the
  // trim law holds the boom near 0 deg; step 7 alone sheets it to 13 deg there (docs/model-notes.md).
  c.boom_attack_rad = r.degrees("boom_attack_deg", 0, 90, w4 ? 30.0 : 0.0);
  // Paper 1's boat keeps the boom out until the bow is on a beam reach: its realistic preset,
  // slow, rounds up under any drawing sail faster than the rudder holds it (docs/model-notes.md,
  // "Getting out of irons"); paper 2's light boat draws again from 30 deg.
  c.irons_out_rad = r.degrees("irons_out_deg", 1, 150, w4 ? 90.0 : 30.0);
  c.slow_recovery = r.boolean("slow_recovery", w4 != nullptr);
  c.recover_speed_ratio = r.number("recover_speed_ratio", 0, 2, "", 0.2);
  // Paper 1's boat (5.3 t) stalls in tacks begun below about 1.5 m/s in 5 m/s of wind (the area scan
  // started head to wind, docs/model-notes.md 13); paper 2's light boat tacks from 0.5 m/s.
  c.tack_speed_mps = r.number("tack_speed_mps", 0, 100, "m/s", w4 ? 1.5 : m3 ? 0.5 : 0.0);
  // Slow, paper 1's boat foots off to a beam reach for speed: its realistic preset, slow and close
  // hauled, rounds up faster than its rudder holds it (docs/model-notes.md, "Getting out of irons").
  c.foot_rad = r.degrees("foot_deg", 0, 60, w4 ? 45.0 : 0.0);
  c.foot_speed_ratio = r.number("foot_speed_ratio", 0, 2, "", 0.25);
  c.irons_boom_rad = r.degrees("irons_boom_deg", 0, 90, std::min(85.0, core::rad2deg(c.sail_max_rad)));
  // Paper 1's rudder meets the water's own inflow, which turns it round going astern; paper 2's
  // eq 7 gives the same moment with v^2 either way, so there the rudder is not reversed.
  c.astern_rudder_reversal = r.boolean("astern_rudder_reversal", !sheeted);
  try {
    LineFollower check(c);
  } catch (const core::InputError& e) {
    throw core::InputError(r.where("") + ": " + e.what());
  }
  return c;
}

}  // namespace leeway::control
