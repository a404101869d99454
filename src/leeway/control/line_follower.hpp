#pragma once
// Jaulin and Le Bars' line follower (IRSC 2012; missions-notes.md): a corridor of half-width r
// around the line a -> b, the heading attracted to the line at the incidence gamma_inf, close
// hauled on the tack q when the line lies in the no-go zone, q switched with hysteresis. Leeway
// adds a downwind no-go zone (broad reaches with a gybe between them), tacks and gybes as
// manoeuvres (a gybe sheets in before the stern passes the wind and lets the boom cross once),
// and a recovery when the boat stalls head to wind. Model-free: it sees only the observation,
// so it runs on both boats (docs/model-notes.md, section 13).

#include <numbers>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/control/sail_actuator.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/mission/mission.hpp"

namespace leeway::control {

struct LineFollowerParams {
  // The line a -> b followed when the controller runs on its own (update()).
  mission::Segment line{{0.0, 0.0}, {100.0, 0.0}};
  double corridor_m = 40.0;                         // r: q switches when |e| > r / 2 (m)
  double incidence_rad = std::numbers::pi / 4;      // gamma_inf (rad)
  double close_hauled_rad = std::numbers::pi / 4;   // zeta: closest to the wind sailed (rad)
  double downwind_rad = std::numbers::pi / 9;       // closest to dead downwind sailed (rad)
  double rudder_max_rad = std::numbers::pi / 4;     // delta_r,max (rad)
  double yaw_damping_s = 0.0;                       // rudder per yaw rate, added to step 6 (s)
  double sail_max_rad = std::numbers::pi / 2;       // widest sheet or boom command (rad)
  SailActuator sail_actuator = SailActuator::kSheet;
  double gybe_sheet_rad = std::numbers::pi / 18;    // the sail sheeted in through a gybe (rad)
  double gybe_sheet_wait_s = 3.0;                   // at most this long sheeting in before the turn (s)
  double gybe_timeout_s = 30.0;                     // a gybe's turn ends after this long anyway (s)
  double by_the_lee_rad = std::numbers::pi / 18;    // the boom changes side only when the apparent
                                                    // wind is this far on its side (rad, boom only)
  double manoeuvre_done_rad = std::numbers::pi / 12;  // a tack or gybe ends this close to the new heading (rad)
  double in_irons_rad = std::numbers::pi / 6;       // the true wind this close to the bow is "in irons" (rad)
  double in_irons_timeout_s = 14.0;                 // so long in irons, or tacking: failed, recover (s)
  double recover_s = 10.0;                          // bear away on a beam reach at least this long (s),
  double recover_speed_ratio = 0.2;                 // until the speed through the water is this share of
                                                    // the true wind's (or 3 recover_s), then retry
  double tack_speed_mps = 0.0;                      // a tack begins only this fast through the water:
                                                    // slower, close hauled on this tack first (at
                                                    // most 3 recover_s) (m/s)
  double boom_attack_rad = 0.0;                     // boom only: no closer than this to the apparent
                                                    // wind (angle of attack); 0: step 7 alone (rad)
  // In irons, the boom pushed out this far on the side it takes on the tack recovered to (the
  // sheet let go): the wind on it pushes the bow off on both of paper 1's presets (rad, boom only).
  double irons_boom_rad = core::deg2rad(85.0);
  double irons_out_rad = std::numbers::pi / 6;      // ... until the true wind is this far off the bow (rad)
  bool slow_recovery = false;                       // recover_s timed from leaving irons, full rudder to
                                                    // the beam reach (a boat slow to gather way)
  // Slower through the water than foot_speed_ratio times the true wind, sail no closer to the
  // wind than close hauled plus foot (rad): a boat that rounds up when slow gathers way first.
  double foot_rad = 0.0;
  double foot_speed_ratio = 0.25;
  bool astern_rudder_reversal = true;               // reverse the rudder going astern (the water
                                                    // then meets it from aft)
};

// What the follower is doing.
enum class Manoeuvre {
  kSail,         // following the line (steps 1-7)
  kTack,         // turning through the wind to the new tack
  kGybeSheetIn,  // downwind, still on the old course, sheeting in before the gybe
  kGybeTurn,     // turning the stern through the wind, sail sheeted in, the boom crosses once
  kRecover,      // a tack failed (stalled head to wind): beam reach to regain way, then retry
};

const char* to_string(Manoeuvre m);

class LineFollower {
 public:
  // What the follower remembers between updates: all that a snapshot must hold.
  struct Memory {
    bool started = false;
    int q = 0;                         // the tack of steps 2 and 5, +1 or -1 (0 before the first update)
    Manoeuvre manoeuvre = Manoeuvre::kSail;
    double theta_bar = 0.0;            // the desired heading of the last update (rad)
    double timer_s = 0.0;              // time in the present manoeuvre (s)
    double in_irons_s = 0.0;           // time the true wind has been within in_irons_rad of the bow (s)
    int boom_side = 0;                 // +1 boom to port, -1 to starboard (boom actuator)
    bool boom_crossed = false;         // the boom has crossed in the present gybe
    int recover_side = 0;              // +1: recover with the wind from starboard, -1 from port
    double tack_held_s = 0.0;          // time a wanted tack has waited for way on (s)
    bool irons_cleared = false;        // in a recovery, the bow has come irons_out off the wind
    int tacks = 0, gybes = 0, failed_tacks = 0;  // manoeuvres completed, tacks recovered
  };

  // Throws core::InputError for a degenerate line or parameters out of range.
  explicit LineFollower(const LineFollowerParams& params);

  // The command to follow `line` (a -> b) for what the sensors report, control period dt (s).
  boat::Command steer(const boat::Observation& obs, double dt_s, const mission::Segment& line);
  // The same with the corridor's half-width r for this update instead of the parameter's (m): a
  // mission follower narrows it toward a waypoint.
  boat::Command steer(const boat::Observation& obs, double dt_s, const mission::Segment& line, double corridor_m);
  boat::Command update(const boat::Observation& obs, double dt_s) { return steer(obs, dt_s, p_.line); }

  int tack() const { return m_.q; }                          // q: +1 or -1, 0 before any update
  double desired_heading() const { return m_.theta_bar; }    // theta_bar (rad)
  Manoeuvre manoeuvre() const { return m_.manoeuvre; }
  const LineFollowerParams& params() const { return p_; }
  const Memory& memory() const { return m_; }
  void restore(const Memory& m) { m_ = m; }

 private:
  LineFollowerParams p_;
  Memory m_;
};

// Signed distance e of step 1 (m): positive with the boat to starboard of a -> b.
double cross_track_error(const mission::Segment& line, double north_m, double east_m);

// The [controller] section of type "line_follower" for the boat `plant`: the rudder and sail
// limits and the sail actuator default to the plant's (a sheet on melin3dof, a boom servo on
// wille4dof), and so does the close-hauled angle (docs/model-notes.md, section 13).
LineFollowerParams read_line_follower_params(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
