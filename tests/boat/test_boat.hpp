#pragma once
// Shared fixture for the 4-DOF boat tests: paper 1's preset and a few helpers.

#include "leeway/boat/wille4dof.hpp"
#include "leeway/io/scenario_loader.hpp"

namespace leeway::testing {

inline const boat::wille4dof::Model& paper1_boat() {
  static const boat::wille4dof::Model model(
      io::load_boat_preset("wille2017").get<boat::wille4dof::Params>());
  return model;
}

inline boat::wille4dof::State rest_state() { return {0, 0, 0, 0, 0, 0, 0, 0, 0, 0}; }

}  // namespace leeway::testing
