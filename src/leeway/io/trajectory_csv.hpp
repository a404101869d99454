#pragma once
// trajectory.csv: one row per recorded step; column names carry their units.

#include <ostream>
#include <string>

#include "leeway/sim/observer.hpp"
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

// Writes to `path` (through a temporary renamed into place); throws core::OutputError when the
// file cannot be written, a full disk at the last flush included.
void write_trajectory_csv(const std::string& path, const sim::Recording& rec);

// The same bytes as write_trajectory_csv, written as the run goes: an observer to add to the
// simulator at the record period (with forces when `with_forces`). finish() writes the header
// of a run that recorded no row. The stream's state is the caller's to check.
class TrajectoryCsvWriter final : public sim::Observer {
 public:
  TrajectoryCsvWriter(std::ostream& out, bool with_forces) : out_(out), with_forces_(with_forces) {}
  void on_step(const sim::StepView& s) override;
  bool needs_forces() const override { return with_forces_; }
  void finish();
  std::size_t rows() const { return rows_; }

 private:
  std::ostream& out_;
  bool with_forces_;
  bool header_written_ = false;
  std::size_t rows_ = 0;
  std::string line_;
};

}  // namespace leeway::io
