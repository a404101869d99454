#pragma once
// trajectory.csv: one row per recorded step; column names carry their units.

#include <ostream>
#include <string>

#include "leeway/sim/recorder.hpp"

namespace leeway::io {

// The header line (without newline).
std::string trajectory_header();

// The force columns a recording with forces adds: PART_DOF_UNIT for every part and degree of
// freedom, e.g. "sail_surge_N", "keel_roll_N_m" (each part signed as it enters M nu_dot).
std::string force_header(const boat::ForceBreakdown& f);

// Writes the header and every row, with the force columns when the recording has forces.
// Angles in degrees, compass angles in [0, 360).
void write_trajectory_csv(std::ostream& out, const sim::Recording& rec);

// Writes to `path`; throws core::OutputError when the file cannot be written.
void write_trajectory_csv(const std::string& path, const sim::Recording& rec);

}  // namespace leeway::io
