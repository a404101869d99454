#pragma once
// trajectory.csv: one row per recorded step; column names carry their units.

#include <ostream>
#include <string>

#include "leeway/sim/recorder.hpp"

namespace leeway::io {

// The header line (without newline).
std::string trajectory_header();

// Writes the header and every row. Angles in degrees, compass angles in [0, 360).
void write_trajectory_csv(std::ostream& out, const sim::Recording& rec);

// Writes to `path`; throws core::OutputError when the file cannot be written.
void write_trajectory_csv(const std::string& path, const sim::Recording& rec);

}  // namespace leeway::io
