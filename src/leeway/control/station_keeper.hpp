#pragma once
// Leeway's station keeper (docs/model-notes.md, section 14): a sailboat cannot stop, so it keeps
// way on round a small racetrack through the target, two beam-reach legs across the wind joined
// by a tack at one end and a gybe at the other, re-aimed as the wind shifts. Each leg is a line
// followed over the ground (the drift angle taken out of the heading), so a current is stemmed;
// the heading never enters the no-go zone. The same law brings the boat in from afar: beating in
// a corridor round the target's cross-wind axis, or running down it. Model-free: it sees only the
// observation, so it runs on both boats. On paper 1's boat, whose turning circle is as large as the
// racetrack, each leg ends where the coming turn would reach the loop's edge, reckoned from the
// heading and the current (model-notes 14).

#include <numbers>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/mission/mission.hpp"

namespace leeway::control {

struct StationKeeperParams {
  mission::Point target;  // the point to hold (m)
  double radius_m = 15.0;  // the area to hold it within; the racetrack must fit inside (m)
  // The racetrack: legs along the cross-wind axis, half_width_m upwind and downwind of the
  // target, each ending leg_half_length_m past the target's cross-wind line (negative: before it,
  // so that the turn, which carries the boat about a turning radius on, is centred on it) (m).
  double leg_half_length_m = 6.0;
  double half_width_m = 3.0;
  // Off the leg's line the leg lengthens by corridor_ratio times the distance off it, so a beat
  // or a run from afar takes few tacks or gybes.
  double corridor_ratio = 0.5;
  double lookahead_m = 6.0;  // the line is rejoined along atan(cross-track error / lookahead) (m)
  double close_hauled_rad = 50.0 * std::numbers::pi / 180;  // the heading stays this far off the wind (rad)
  double run_limit_rad = 160.0 * std::numbers::pi / 180;    // and no farther off it than this (rad)
  // A tack is begun only at this speed through the water or more; slower, the boat wears round
  // (turns away from the wind, through a gybe) instead (m/s).
  double tack_speed_mps = 0.5;
  // Heading law: rudder = k_heading * (heading error) + k_yaw_rate * (yaw rate), within rudder_max.
  double k_heading = 1.0;     // (rad/rad)
  double k_yaw_rate = 1.0;    // (rad per rad/s)
  double rudder_max_rad = std::numbers::pi / 4;
  double wind_filter_s = 5.0;   // the true wind direction is low-pass filtered over this (s)
  double drift_filter_s = 5.0;  // and so is the drift angle (course minus heading) (s)
  double drift_max_rad = 30.0 * std::numbers::pi / 180;  // the drift angle trusted up to this (rad)
  // Sail law: the sail meets the apparent wind at attack_share of its angle off the bow (one half
  // is the best for a flat sail that pushes only normal to itself, paper 2's), at most
  // attack_max_rad (a lifting sail's stall); eased toward luffing above speed_max_mps through
  // the water (0: no limit) and in proportion to heel beyond heel_limit_rad.
  double attack_share = 0.5;
  double attack_max_rad = std::numbers::pi / 2;
  double sail_max_rad = std::numbers::pi / 2;
  double speed_max_mps = 0.0;
  double speed_ease_per_mps = 1.0;  // share of the angle of attack given up per m/s above it
  double heel_limit_rad = 20.0 * std::numbers::pi / 180;
  double heel_ease_gain = 2.0;      // (rad of boom per rad of heel)
  // The boom crosses over only when the apparent wind is this far onto the other side, so it
  // swings once per gybe (rad).
  double gybe_margin_rad = 10.0 * std::numbers::pi / 180;
  // Hove-to against a current (0: off). Within hover_radius_m of the target, when the current
  // (ground less water velocity, filtered over current_filter_s) is at least hover_current_min_mps
  // and stemming it is a course at least hover_stem_min_rad off the wind, the racetrack gives way
  // to a hover: the boat sails through the water at the current's opposite plus hover_gain_ps
  // times the offset to the target (at most hover_speed_mps over the ground, and at most
  // hover_speed_share of the current, so that the course stays near stemming it), within the
  // close-hauled and run limits and never tacking; the sheet eased past the wind (or, on a run,
  // hauled in) by hover_ease_per_mps times the speed in excess of that, which is kept to
  // hover_min_speed_mps or more for steerage. Left beyond hover_exit_m, or when stemming comes
  // 5 deg nearer the wind or the current falls to half the minimum.
  double hover_radius_m = 0.0;
  double hover_exit_m = 0.0;
  double hover_current_min_mps = 0.1;
  double hover_stem_min_rad = 65.0 * std::numbers::pi / 180;
  double hover_gain_ps = 0.1;     // (1/s)
  double hover_speed_mps = 0.4;
  double hover_speed_share = 0.8;  // and at most this share of the current's speed
  double hover_min_speed_mps = 0.1;
  double hover_ease_per_mps = 20.0;  // (s/m)
  double hover_luff_rad = 10.0 * std::numbers::pi / 180;  // eased all the way: this far past the wind (rad)
  double current_filter_s = 10.0;

  // Leeway's additions for paper 1's 4-DOF boat, whose turning circle (about 7 m) is as large as
  // the racetrack (docs/model-notes.md, section 14); each off at 0, so the racetrack above stays
  // as it was.
  // Each leg ends where the coming turn, a circle of turn_radius_m sailed from the present heading
  // and carried by the current (estimated as for the hover, over current_filter_s), would reach
  // as far along the axis as a turn begun on the leg's line at leg_half_length_m: a leg sailed
  // pointing away from the turn, or with the current along it, ends earlier; reckoned only once
  // the boat has turned onto the leg (m; 0: the leg ends at leg_half_length_m as above).
  double turn_radius_m = 0.0;
  // Upwind of its leg's line, with the current (as estimated above) setting it to leeward, the
  // boat rejoins the line along a lookahead longer by descent_lookahead_s times the current's
  // downwind speed: the current sets it down onto the line anyway. From a close-hauled leg the
  // shorter turn onto the next then goes through the wind: a tack, which gains ground to
  // windward, where a gybe would lose a turning circle to leeward (s; 0: lookahead_m on both
  // sides).
  double descent_lookahead_s = 0.0;
  // Footing off to build way. Sheeted in close hauled at low speed, paper 1's keel stalls: the
  // boat slides to leeward at 30 deg or more of leeway, too slow to tack, and wears round so slowly
  // that a current carries it 40 m off. Once the leeway angle through the water passes
  // foot_leeway_rad below foot_speed_mps, the close-hauled limit widens toward foot_off_rad off the
  // wind in proportion to the speed lacking, until the boat is at foot_speed_mps again (m/s; 0: off).
  double foot_speed_mps = 0.0;
  double foot_off_rad = 90.0 * std::numbers::pi / 180;
  double foot_leeway_rad = 25.0 * std::numbers::pi / 180;
};

class StationKeeper {
 public:
  // What the keeper remembers between updates: all that a snapshot must hold.
  struct Memory {
    bool started = false;
    double wind_n = 0.0, wind_e = 0.0;  // filtered unit vector toward where the true wind comes from
    double drift_rad = 0.0;             // filtered drift angle (rad)
    // +1: along the axis 90 deg clockwise of upwind, downwind of the target; -1 back; 0 before
    // the first update, which takes the leg the boat's heading is on.
    int leg = 0;
    bool tacking = false;               // a tack begun with way on, held until the bow is through the wind
    bool wearing = false;               // too slow to tack: turning the long way, through a gybe
    int boom_side = 0;                  // the side the boom is on, +1 port, -1 starboard, 0 not yet
    double heading_d_rad = 0.0;         // the desired heading of the last update (rad)
    int legs_sailed = 0;                // leg changes so far (each a tack or a gybe)
    double current_n = 0.0, current_e = 0.0;  // the filtered current estimate, with a hover or turn_radius_m (m/s)
    bool on_leg = false;                // the heading has come within kOnLeg of the one asked for since the leg began
    bool hovering = false;              // hove-to against the current
    int hover_side = 0;                 // the side of the wind the hover's heading lies on (+1 starboard)
    bool footing = false;               // footing off to build way (foot_speed_mps)
  };

  // Throws InputError for a racetrack that does not fit in the radius or non-positive gains.
  explicit StationKeeper(const StationKeeperParams& params);

  // The command to hold `target` (which may differ from params.target: a mission's point).
  boat::Command steer(const boat::Observation& obs, double dt_s, const mission::Point& target);
  boat::Command update(const boat::Observation& obs, double dt_s) { return steer(obs, dt_s, p_.target); }

  const StationKeeperParams& params() const { return p_; }
  const Memory& memory() const { return m_; }
  void restore(const Memory& m) { m_ = m; }

 private:
  double sail(const boat::Observation& obs);
  // The hover's command when hove-to against the current, or false (racetrack) otherwise.
  bool hover(const boat::Observation& obs, const mission::Point& target, double upwind,
             boat::Command& out);
  void track_current(const boat::Observation& obs, double dt_s);
  double turn_lead(const boat::Observation& obs, double upwind);
  double lookahead(double cross_track_m, double upwind) const;
  double close_hauled(const boat::Observation& obs);  // the close-hauled limit, widened while footing off (rad)
  StationKeeperParams p_;
  Memory m_;
};

// The [controller] section of type "station_keeper" for the boat `plant`: the rudder and sail
// limits default to the plant's.
StationKeeperParams read_station_keeper_params(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
