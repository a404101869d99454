#pragma once
// The simulation loop: fixed-step RK4 on the boat's state, the controller at its own rate with a
// zero-order hold, the environment sampled at every integration stage, and a guard on every step.
// Works for any boat whose namespace provides deriv (in an environment at a time), observe,
// wind_height and check. The
// controller sees the observation taken with the command in force until then.

#include <cmath>
#include <string>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/state_vector.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/rk4.hpp"
#include "leeway/sim/run_settings.hpp"

namespace leeway::sim {

template <class State>
struct RunResult {
  Recording recording;
  State final_state{};
  boat::Observation final_observation;
  bool failed = false;      // the run stopped early (NaN, capsize)
  double failure_time_s = 0.0;
  std::string failure;      // why, when failed
};

// Any controller: keeps its own state, sees only the observation.
template <class C>
concept Controller = requires(C c, const boat::Observation& o, double dt) {
  { c.update(o, dt) } -> std::same_as<boat::Command>;
};

// Runs from x0 for settings.duration_s. Never throws on a run that goes bad: the result then says
// when and why, and holds everything recorded up to the last sound state.
template <class Model, core::DoubleStruct State, Controller Ctl>
RunResult<State> simulate(const Model& model, const State& x0, Ctl& controller,
                          const env::Environment& env, const RunSettings& settings) {
  validate(settings);
  const double dt = settings.dt_s;
  const long n_steps = std::lround(settings.duration_s / dt);
  const long control_every = std::lround(settings.control_dt_s / dt);
  const long record_every = std::lround(settings.record_dt_s / dt);

  RunResult<State> result;
  result.recording.rows.reserve(static_cast<std::size_t>(n_steps / record_every + 2));
  State x = x0;
  boat::Command command;
  const auto rhs = [&](double t, const State& s) {
    return deriv(model, s, command, env, t);
  };
  auto fail = [&](double t, std::string why) {
    result.failed = true;
    result.failure_time_s = t;
    result.failure = std::move(why);
  };
  // The state and time of the last sound step, recorded if a failure cuts the run short.
  const auto keep_last = [&](double t) {
    const boat::Observation obs = observe(model, t, x, command, env.sample(t, wind_height(model, x)));
    result.final_state = x;
    result.final_observation = obs;
    auto& rows = result.recording.rows;
    if (rows.empty() || rows.back().obs.t_s < t) rows.push_back({obs, command});
  };
  if (!core::all_finite(x0)) {
    fail(settings.t0_s, "the initial state is not finite");
    result.final_state = x0;
  } else if (auto why = check(model, x0); !why.empty()) {
    fail(settings.t0_s, "initial state: " + why);
    keep_last(settings.t0_s);
  }

  for (long k = 0; !result.failed; ++k) {
    const double t = settings.t0_s + static_cast<double>(k) * dt;  // never t += dt
    const bool control = k % control_every == 0, record = k % record_every == 0;
    if (control || record || k == n_steps) {
      const boat::Observation obs =
          observe(model, t, x, command, env.sample(t, wind_height(model, x)));
      if (control) command = controller.update(obs, settings.control_dt_s);
      if (record || k == n_steps) result.recording.rows.push_back({obs, command});
      result.final_observation = obs;
    }
    result.final_state = x;
    if (k == n_steps) break;
    const State next = rk4_step(rhs, t, x, dt);
    if (!core::all_finite(next)) {
      fail(t + dt, "the state became NaN or infinite (numerical divergence; try a smaller dt_s)");
      keep_last(t);
    } else if (auto why = check(model, next); !why.empty()) {
      fail(t + dt, why);
      keep_last(t);
    } else {
      x = next;
    }
  }
  return result;
}

}  // namespace leeway::sim
