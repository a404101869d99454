#pragma once
// Leeway's controller for a mission: it sails the route of the scenario's [mission] leg after leg
// (mission/route_plan: waypoints, the arcs round marks, through lines, the rows of an area scan)
// with Jaulin and Le Bars' line follower, and holds station with Leeway's station keeper. Model-
// free like both, so it runs on either boat. The referee judges what it does against the mission,
// not against its plan; the follower moves on from a leg only when the referee's rules
// (mission/leg_judge) credit it, and sails a leg they do not credit again.

#include <cstdint>
#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/mission/leg_judge.hpp"
#include "leeway/control/line_follower.hpp"
#include "leeway/control/station_keeper.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/mission/mission.hpp"
#include "leeway/mission/route_plan.hpp"

namespace leeway::control {

struct MissionFollowerParams {
  LineFollowerParams line;         // [controller.line]
  StationKeeperParams keeper;      // [controller.keeper]; its target is the mission's anchor
  double rounding_radius_m = 10.0; // marks are rounded on an arc this far off (m)
  // A point to reach counts as reached this far inside its radius (a share of it), so that the
  // referee, judging the same track at its own period, agrees.
  double reach_share = 0.7;
  // Toward a point to reach the corridor narrows to half the distance left (no less than the
  // point's radius), so that the last tack lays it instead of passing it a corridor off.
  bool narrow_corridor = true;
  double scan_overrun_m = 15.0;    // area-scanning rows run this far past the area before turning (m)
};

class MissionFollower {
 public:
  // What the follower remembers between updates: all that a snapshot must hold. The plan itself
  // follows from the mission and the start, and is rebuilt from them when restored.
  struct Memory {
    bool started = false;
    mission::Point start;            // where the first update found the boat
    double wind_from_at_start = 0.0; // the true wind at the start (rad): it sets a scan's rows and
                                     // which points round a mark are upwind
    std::uint32_t target = 0;        // the plan's target steered for
    mission::Point leg_from;         // where the present line begins
    mission::Point last;             // where the last update found the boat
    mission::LegJudge judge;         // the legs done, by the referee's rules
    LineFollower::Memory line;
    StationKeeper::Memory keeper;
  };

  explicit MissionFollower(const MissionFollowerParams& params);
  // The mission to sail; called before the run (sim::make_simulator does it).
  void set_mission(const mission::Mission& m);
  boat::Command update(const boat::Observation& obs, double dt_s);

  // The line followed at the last update, and the plan (for figures and tests).
  mission::Segment current_line() const;
  const std::vector<mission::Target>& plan() const { return plan_; }
  const LineFollower& line_follower() const { return line_; }
  Memory memory() const;
  void restore(const Memory& m);

 private:
  void make_plan();
  bool reached(const mission::Target& t, mission::Point p) const;
  // Keeps the target within the first leg the referee has not credited.
  void sail_leg(int credited, mission::Point p);

  MissionFollowerParams p_;
  mission::Mission mission_;
  LineFollower line_;
  StationKeeper keeper_;
  Memory m_;
  std::vector<mission::Target> plan_;
  bool plan_made_ = false;
};

// The [controller] section of type "mission_follower" for the boat `plant`: the [controller.line]
// and [controller.keeper] sub-sections are read as the line_follower and station_keeper sections
// (their defaults from the plant).
MissionFollowerParams read_mission_follower_params(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
