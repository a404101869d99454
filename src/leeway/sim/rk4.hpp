#pragma once
// The classical fourth-order Runge-Kutta step for any state made of doubles.

#include "leeway/core/state_vector.hpp"

namespace leeway::sim {

// One RK4 step of x' = f(t, x) from (t, x) over dt, with k1 = f(t, x) already known.
template <core::DoubleStruct State, class F>
State rk4_step_from(const F& f, double t, const State& x, double dt, const State& k1) {
  const State k2 = f(t + 0.5 * dt, core::axpy(0.5 * dt, k1, x));
  const State k3 = f(t + 0.5 * dt, core::axpy(0.5 * dt, k2, x));
  const State k4 = f(t + dt, core::axpy(dt, k3, x));
  auto out = core::to_array(x);
  const auto a1 = core::to_array(k1), a2 = core::to_array(k2), a3 = core::to_array(k3),
             a4 = core::to_array(k4);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] += dt / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
  return core::from_array<State>(out);
}

// One RK4 step of x' = f(t, x) from (t, x) over dt.
template <core::DoubleStruct State, class F>
State rk4_step(const F& f, double t, const State& x, double dt) {
  return rk4_step_from(f, t, x, dt, f(t, x));
}

}  // namespace leeway::sim
