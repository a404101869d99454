#pragma once
// The generalised forces on a boat at one instant, part by part (sail, keel, rudder, hull,
// restoring, Coriolis), in the body frame, one value per degree of freedom. Each part is signed
// as it enters the right-hand side of the boat's equation of motion, M nu_dot = sum of parts, so
// damping and restoring appear with their minus sign and the parts add up to what the mass
// matrix accelerates. Fixed capacity: filling one allocates nothing.

#include <array>
#include <cstddef>
#include <string_view>

namespace leeway::boat {

struct ForceBreakdown {
  static constexpr std::size_t kMaxDof = 4;
  static constexpr std::size_t kMaxParts = 8;

  struct Dof {
    const char* name;  // column stem: "surge", "sway", "roll", "yaw"
    const char* unit;  // "N" for forces, "N_m" for moments (as in CSV column names)
  };

  std::size_t n_dof = 0;
  std::array<Dof, kMaxDof> dofs{};
  std::size_t n_parts = 0;
  std::array<const char*, kMaxParts> part_names{};  // "sail", "keel", "hull_damping", ...
  std::array<std::array<double, kMaxDof>, kMaxParts> values{};  // values[part][dof]

  // Appends a part; the first n_dof entries of `v` are used.
  void add(const char* name, const std::array<double, kMaxDof>& v) {
    part_names[n_parts] = name;
    values[n_parts] = v;
    ++n_parts;
  }
  // The values of the part called `name` (per degree of freedom), or null when there is none.
  const std::array<double, kMaxDof>* part(std::string_view name) const {
    for (std::size_t i = 0; i < n_parts; ++i)
      if (name == part_names[i]) return &values[i];
    return nullptr;
  }
  // The index of the degree of freedom called `name` ("surge", "yaw"), or n_dof when none is.
  std::size_t dof(std::string_view name) const {
    for (std::size_t d = 0; d < n_dof; ++d)
      if (name == dofs[d].name) return d;
    return n_dof;
  }
  // The sum of all parts in degree of freedom `dof`.
  double total(std::size_t dof) const {
    double s = 0.0;
    for (std::size_t i = 0; i < n_parts; ++i) s += values[i][dof];
    return s;
  }
};

}  // namespace leeway::boat
