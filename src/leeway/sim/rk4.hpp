#pragma once
// The classical fourth-order Runge-Kutta step for any state made of doubles.

#include <array>
#include <cstddef>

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

// rk4_step for N independent systems at once, system j from (t[j], x[j]) over dt[j], each bit for
// bit its own rk4_step: f maps (N times, N states) to the N derivatives, so that the systems'
// stages interleave and the core overlaps their dependency chains.
template <core::DoubleStruct State, std::size_t N, class F>
std::array<State, N> rk4_steps(const F& f, const std::array<double, N>& t, const std::array<State, N>& x,
                               const std::array<double, N>& dt) {
  std::array<double, N> t_half, t_end;
  for (std::size_t j = 0; j < N; ++j) {
    t_half[j] = t[j] + 0.5 * dt[j];
    t_end[j] = t[j] + dt[j];
  }
  std::array<State, N> y;
  const std::array<State, N> k1 = f(t, x);
  for (std::size_t j = 0; j < N; ++j) y[j] = core::axpy(0.5 * dt[j], k1[j], x[j]);
  const std::array<State, N> k2 = f(t_half, y);
  for (std::size_t j = 0; j < N; ++j) y[j] = core::axpy(0.5 * dt[j], k2[j], x[j]);
  const std::array<State, N> k3 = f(t_half, y);
  for (std::size_t j = 0; j < N; ++j) y[j] = core::axpy(dt[j], k3[j], x[j]);
  const std::array<State, N> k4 = f(t_end, y);
  for (std::size_t j = 0; j < N; ++j) {
    auto out = core::to_array(x[j]);
    const auto a1 = core::to_array(k1[j]), a2 = core::to_array(k2[j]), a3 = core::to_array(k3[j]),
               a4 = core::to_array(k4[j]);
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] += dt[j] / 6.0 * (a1[i] + 2.0 * a2[i] + 2.0 * a3[i] + a4[i]);
    y[j] = core::from_array<State>(out);
  }
  return y;
}

}  // namespace leeway::sim
