#pragma once
// What a boat is to the rest of Leeway: the interface paper 1's 4-DOF boat and paper 2's 3-DOF
// boat both meet, as a concept. The simulator (sim/boat_simulator.hpp) works for any type that
// models it; a new boat is a new folder whose Model meets it, plus one registration line
// (src/leeway/builtin/builtin.cpp, or the user's own code).
//
// A boat is a `Model` class (validated parameters and what is derived from them once; no mutable
// state) with nested `Params` and `State` types, and free functions in its namespace found by
// argument-dependent lookup:
//   deriv(model, state, command, environment, t)  the state's time derivative (what is integrated)
//   observe(model, t, state, command, sample)      what the sensors report (boat/observation.hpp)
//   force_breakdown(model, state, command, sample) the forces part by part (force_breakdown.hpp)
//   wind_height(model, state), wind_heights(model) where the boat takes its wind
//   initial_state(model, initial, current_n)       the start from the shared initial conditions
//   check(model, state)                            empty while sound, else why the run must stop
//   state_fields(model)                            each State member's name and unit, in order

#include <concepts>
#include <span>
#include <string>
#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/initial_conditions.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/state_vector.hpp"
#include "leeway/core/vec.hpp"
#include "leeway/env/environment.hpp"

namespace leeway::boat {

// One member of a boat's State, for output and bindings.
struct StateField {
  const char* name;  // column name with its unit: "u_mps", "phi_rad"
  const char* meaning;
};

template <class M>
concept BoatModel =
    core::DoubleStruct<typename M::State> &&
    requires(const M& m, const typename M::State& s, const Command& c, const env::Environment& env,
             const env::EnvSample& e, const InitialConditions& ic, const core::Vec2& current_n,
             double t) {
      typename M::Params;
      { M(std::declval<typename M::Params>()) };
      { m.params() } -> std::convertible_to<const typename M::Params&>;
      { deriv(m, s, c, env, t) } -> std::same_as<typename M::State>;
      { observe(m, t, s, c, e) } -> std::same_as<Observation>;
      { force_breakdown(m, s, c, e) } -> std::same_as<ForceBreakdown>;
      { wind_height(m, s) } -> std::convertible_to<double>;
      { wind_heights(m) } -> std::convertible_to<std::vector<double>>;
      { initial_state(m, ic, current_n) } -> std::same_as<typename M::State>;
      { check(m, s) } -> std::convertible_to<std::string>;
      { state_fields(m) } -> std::convertible_to<std::span<const StateField>>;
    };

}  // namespace leeway::boat
