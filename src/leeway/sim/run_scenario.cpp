#include "leeway/sim/run_scenario.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/sim/simulation.hpp"

namespace leeway::sim {

namespace {

// The actuators start within their limits (paper 1: |sigma| <= sigma_sat always).
void check_actuator_start(const InitialConditions& ic, double rudder_limit, double sail_limit,
                          const char* rudder_key, const char* sail_key) {
  const auto check = [](double v, double limit, const char* key, const char* limit_key) {
    if (std::abs(v) > limit + 1e-12)
      throw core::InputError(fmt::format("initial.{} = {:g} is outside the boat's range [-{:g}, {:g}] (boat.{})",
                                         key, core::rad2deg(v), core::rad2deg(limit),
                                         core::rad2deg(limit), limit_key));
  };
  check(ic.rudder_rad, rudder_limit, "rudder_deg", rudder_key);
  check(ic.sail_rad, sail_limit, "sail_deg", sail_key);
}

// Each boat's model, start state and wind heights from the shared scenario terms.
struct Wille4Dof {
  using Model = boat::wille4dof::Model;
  static Model model(const boat::wille4dof::Params& p, const InitialConditions& ic) {
    Model m(p);
    check_actuator_start(ic, m.params().sigma_sat, m.params().lambda_sat, "sigma_sat_deg", "lambda_sat_deg");
    if (std::abs(ic.roll_rad) > m.params().capsize_roll)
      throw core::InputError(fmt::format("initial.roll_deg = {:g} is beyond the boat's capsize limit of {:g} deg (boat.capsize_roll_deg)",
                                         core::rad2deg(ic.roll_rad), core::rad2deg(m.params().capsize_roll)));
    return m;
  }
  static boat::wille4dof::State start(const InitialConditions& ic, const env::Environment&) {
    return {ic.north_m,  ic.east_m,        ic.roll_rad,     ic.heading_rad, ic.surge_mps,
            ic.sway_mps, ic.roll_rate_rps, ic.yaw_rate_rps, ic.rudder_rad,  ic.sail_rad};
  }
  static std::vector<double> heights(const Model& m) { return boat::wille4dof::wind_heights(m); }
};

struct Melin3Dof {
  using Model = boat::melin3dof::Model;
  static Model model(const boat::melin3dof::Params& p, const InitialConditions& ic) {
    Model m(p);
    check_actuator_start(ic, m.params().rudder_max, m.params().sail_max, "rudder_max_deg", "sail_max_deg");
    return m;
  }
  // Paper 2's letters: v forward, u lateral, through the water, so the start's velocities over
  // ground lose the current; roll is ignored (the boat has none).
  static boat::melin3dof::State start(const InitialConditions& ic, const env::Environment& env) {
    const core::Vec2 current_b = core::earth_to_body(ic.heading_rad, 0.0, env.current_n());
    return {ic.north_m,
            ic.east_m,
            ic.heading_rad,
            ic.surge_mps - current_b.x(),
            ic.sway_mps - current_b.y(),
            ic.yaw_rate_rps};
  }
  static std::vector<double> heights(const Model& m) { return boat::melin3dof::wind_heights(m); }
};

template <class P> struct BoatFor;
template <> struct BoatFor<boat::wille4dof::Params> { using type = Wille4Dof; };
template <> struct BoatFor<boat::melin3dof::Params> { using type = Melin3Dof; };

template <class State>
ScenarioResult to_scenario_result(RunResult<State>&& r) {
  return {std::move(r.recording), r.final_observation, r.failed, r.failure_time_s,
          std::move(r.failure)};
}

}  // namespace

ScenarioResult run_scenario(const Scenario& sc) {
  return std::visit(
      [&](const auto& boat_params) {
        using Boat = typename BoatFor<std::decay_t<decltype(boat_params)>>::type;
        const auto model = Boat::model(boat_params, sc.initial);
        const env::Environment env(sc.wind, sc.current, sc.run.t0_s + sc.run.duration_s,
                                   Boat::heights(model), sc.seed);
        const auto x0 = Boat::start(sc.initial, env);
        return std::visit(
            [&](const auto& ctl_params) {
              using Ctl = typename control::ControllerFor<std::decay_t<decltype(ctl_params)>>::type;
              Ctl controller(ctl_params);
              return to_scenario_result(simulate(model, x0, controller, env, sc.run));
            },
            sc.controller);
      },
      sc.boat);
}

}  // namespace leeway::sim
