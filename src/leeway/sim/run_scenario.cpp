#include "leeway/sim/run_scenario.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/sim/simulation.hpp"

namespace leeway::sim {

namespace {

boat::wille4dof::State initial_state(const InitialConditions& ic) {
  return {ic.north_m, ic.east_m,  ic.roll_rad,      ic.heading_rad,  ic.surge_mps,
          ic.sway_mps, ic.roll_rate_rps, ic.yaw_rate_rps, ic.rudder_rad, ic.sail_rad};
}

// The actuators start within their limits (paper 1: |sigma| <= sigma_sat always).
void check_actuator_start(const InitialConditions& ic, double rudder_limit, double sail_limit) {
  const auto check = [](double v, double limit, const char* key, const char* limit_key) {
    if (std::abs(v) > limit + 1e-12)
      throw core::InputError(fmt::format("initial.{} = {:g} is outside the boat's range [-{:g}, {:g}] (boat.{})",
                                         key, core::rad2deg(v), core::rad2deg(limit),
                                         core::rad2deg(limit), limit_key));
  };
  check(ic.rudder_rad, rudder_limit, "rudder_deg", "sigma_sat_deg");
  check(ic.sail_rad, sail_limit, "sail_deg", "lambda_sat_deg");
}

template <class State>
ScenarioResult to_scenario_result(RunResult<State>&& r) {
  return {std::move(r.recording), r.final_observation, r.failed, r.failure_time_s,
          std::move(r.failure)};
}

}  // namespace

ScenarioResult run_scenario(const Scenario& sc) {
  return std::visit(
      [&](const auto& boat_params) {
        const boat::wille4dof::Model model(boat_params);
        check_actuator_start(sc.initial, model.params().sigma_sat, model.params().lambda_sat);
        const env::Environment env(sc.wind, sc.current, sc.run.t0_s + sc.run.duration_s,
                                   boat::wille4dof::wind_heights(model), sc.seed);
        const auto x0 = initial_state(sc.initial);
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
