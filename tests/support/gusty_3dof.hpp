#pragma once
// Paper 2's boat in NORSOK gusts (its built-in scenario has a scripted, seed-free wind), so that
// the seed matters: the scenario of the batch and group-step tests, each choosing the run's
// length and control period. Bitwise comparisons in those tests need their own same_bits.

#include <cstring>
#include <string>

#include <fmt/format.h>

#include "leeway/io/scenario_loader.hpp"

namespace leeway::testing {

inline constexpr const char* kGusty3Dof = R"(
[run]
dt_s = 0.01
record_dt_s = 0.1
[boat]
model = "melin3dof"
preset = "viel2018"
[initial]
heading_deg = 270.0
[wind]
model = "norsok"
speed_10m_mps = 6.0
from_deg = 270.0
gusts = true
[controller]
type = "open_loop"
sail_deg = 30.0
)";

inline sim::Scenario gusty_3dof(double duration_s, double control_dt_s) {
  return io::parse_scenario(kGusty3Dof, "gusty3dof",
                            {fmt::format("run.duration_s={}", duration_s), fmt::format("run.control_dt_s={}", control_dt_s)});
}

// Bitwise equality: the batch promises the same bytes, not values within a tolerance.
inline bool same_bits(const double* a, const double* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

}  // namespace leeway::testing
