// The boats and controllers Leeway ships, registered by the names scenarios use. A new boat or
// controller is its own folder plus one line here.

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/course_control.hpp"
#include "leeway/control/line_follower.hpp"
#include "leeway/control/mission_follower.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/control/position_keeping.hpp"
#include "leeway/control/station_keeper.hpp"
#include "leeway/sim/registry.hpp"

namespace leeway::sim {

namespace {

// A reader that does not need the plant.
template <class P>
std::function<P(core::ParamReader&, const core::AnyParams&)> plant_free(P (*read)(core::ParamReader&)) {
  return [read](core::ParamReader& r, const core::AnyParams&) { return read(r); };
}

// Paper 1's parameters, then the optional [boat.residuary] section's keys.
static std::vector<boat::ParamInfo> wille4dof_parameters() {
  auto out = boat::describe(boat::wille4dof::param_specs());
  for (auto& p : boat::dsyhs::option_info()) out.push_back(std::move(p));
  return out;
}

Registry make_builtin_registry() {
  Registry r;
  r.add(boat_entry<boat::wille4dof::Model>("wille4dof", "wille2017", "paper 1's 4-DOF boat (surge, sway, roll, yaw)",
                                           boat::wille4dof::read_params, wille4dof_parameters()));
  r.add(boat_entry<boat::melin3dof::Model>("melin3dof", "viel2018", "paper 2's 3-DOF boat (surge, sway, yaw)",
                                           boat::melin3dof::read_params, boat::describe(boat::melin3dof::param_specs())));
  r.add(controller_entry<control::OpenLoop, control::OpenLoopParams>(
      "open_loop", "fixed rudder and sail setpoints", plant_free(control::read_open_loop_params)));
  r.add(controller_entry<control::PdHeading, control::PdHeadingParams>(
      "pd_heading", "PD heading autopilot, sail at a fixed angle to leeward", plant_free(control::read_pd_heading_params)));
  r.add(controller_entry<control::CourseControl, control::CourseControlParams>(
      "course_control", "paper 1's heading and course controllers", control::read_course_control_params));
  r.add(controller_entry<control::PositionKeeping, control::PositionKeepingParams>(
      "position_keeping", "paper 2's strategy to reach a point and keep it", control::read_position_keeping_params));
  r.add(controller_entry<control::LineFollower, control::LineFollowerParams>(
      "line_follower", "Jaulin and Le Bars' line follower, with tacks and gybes", control::read_line_follower_params));
  r.add(controller_entry<control::StationKeeper, control::StationKeeperParams>(
      "station_keeper", "Leeway's station keeper: beam-reach racetrack through the point", control::read_station_keeper_params));
  {
    auto e = controller_entry<control::MissionFollower, control::MissionFollowerParams>(
        "mission_follower", "sails the scenario's [mission]: line following with tacks and gybes, station keeping",
        control::read_mission_follower_params);
    e.needs_mission = true;
    r.add(std::move(e));
  }
  return r;
}

}  // namespace

Registry& registry() {
  static Registry r = make_builtin_registry();
  return r;
}

}  // namespace leeway::sim
