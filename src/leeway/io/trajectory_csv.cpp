#include "leeway/io/trajectory_csv.hpp"

#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/fixed_format.hpp"

namespace leeway::io {

using core::rad2deg;

namespace {

// A row's numbers written straight into a block that goes into the row when full or done: one
// string append a block, not one a number. Values the fast path refuses go through fmt.
class RowWriter {
 public:
  explicit RowWriter(std::string& line) : line_(line) {}
  template <int Decimals>
  void put(double v, bool comma = true) {
    if (end_ - p_ < kMaxFastFixedChars + 2) flush();  // a comma, the number, a newline
    if (comma) *p_++ = ',';
    if (char* e = write_fixed<Decimals>(p_, v)) {
      p_ = e;
      return;
    }
    flush();
    append_fixed_fmt(line_, v, Decimals);
  }
  void finish() {
    *p_++ = '\n';  // put() left room for it
    flush();
  }

 private:
  void flush() {
    line_.append(block_, p_);
    p_ = block_;
  }
  std::string& line_;
  char block_[512];
  char* p_ = block_;
  char* const end_ = block_ + sizeof block_;
};

// One row, newline included, appended to `line`: the bytes of the format string
// "{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{:.4f},...,{:.4f}" (and
// ",{:.3f}" per force) that fmt parsed at run time for every row, from write_fixed.
void append_row(std::string& line, const boat::Observation& o, const boat::Command& command,
                const boat::ForceBreakdown* f) {
  RowWriter w(line);
  w.put<3>(o.t_s, false);
  w.put<4>(o.north_m);
  w.put<4>(o.east_m);
  w.put<4>(core::compass_deg(o.heading_rad, 4));
  w.put<4>(core::compass_deg(o.course_rad, 4));
  w.put<4>(rad2deg(boat::drift_angle(o)));
  w.put<5>(o.speed_over_ground_mps);
  w.put<5>(o.surge_mps);
  w.put<5>(o.sway_mps);
  w.put<5>(std::hypot(o.surge_water_mps, o.sway_water_mps));
  w.put<4>(rad2deg(o.roll_rad));
  w.put<4>(rad2deg(o.roll_rate_rps));
  w.put<4>(rad2deg(o.yaw_rate_rps));
  w.put<4>(rad2deg(o.rudder_rad));
  w.put<4>(rad2deg(o.sail_rad));
  w.put<4>(rad2deg(command.rudder_rad));
  w.put<4>(rad2deg(command.sail_rad));
  w.put<4>(o.apparent_wind_speed_mps);
  w.put<4>(rad2deg(o.apparent_wind_angle_rad));
  w.put<4>(o.true_wind_speed_mps);
  w.put<4>(core::compass_deg(o.true_wind_from_rad, 4));
  if (f)
    for (std::size_t i = 0; i < f->n_parts; ++i)
      for (std::size_t d = 0; d < f->n_dof; ++d) w.put<3>(f->values[i][d] + 0.0);  // no -0
  w.finish();
}

}  // namespace

std::string trajectory_header() {
  return "t_s,north_m,east_m,heading_deg,course_deg,drift_deg,speed_mps,surge_mps,sway_mps,"
         "speed_water_mps,roll_deg,roll_rate_dps,yaw_rate_dps,rudder_deg,sail_deg,"
         "rudder_cmd_deg,sail_cmd_deg,apparent_wind_speed_mps,apparent_wind_angle_deg,"
         "true_wind_speed_mps,true_wind_from_deg";
}

std::string force_header(const boat::ForceBreakdown& f) {
  std::string h;
  for (std::size_t i = 0; i < f.n_parts; ++i)
    for (std::size_t d = 0; d < f.n_dof; ++d)
      h += fmt::format(",{}_{}_{}", f.part_names[i], f.dofs[d].name, f.dofs[d].unit);
  return h;
}

void write_trajectory_csv(std::ostream& out, const sim::Recording& rec) {
  const bool forces = !rec.forces.empty() && rec.forces.size() == rec.rows.size();
  out << trajectory_header() << (forces ? force_header(rec.forces.front()) : std::string()) << '\n';
  std::string line;
  for (std::size_t r = 0; r < rec.rows.size(); ++r) {
    line.clear();
    append_row(line, rec.rows[r].obs, rec.rows[r].command, forces ? &rec.forces[r] : nullptr);
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

void write_trajectory_csv(const std::string& path, const sim::Recording& rec) {
  AtomicFile file(path);
  write_trajectory_csv(file.stream(), rec);
  file.publish();
}

void TrajectoryCsvWriter::on_step(const sim::StepView& s) {
  const boat::ForceBreakdown* f = with_forces_ ? s.forces : nullptr;
  line_.clear();
  if (!header_written_) {
    line_ = trajectory_header() + (f ? force_header(*f) : std::string()) + '\n';
    header_written_ = true;
  }
  append_row(line_, s.observation, s.command, f);
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  ++rows_;
}

void TrajectoryCsvWriter::finish() {
  if (!header_written_) out_ << trajectory_header() << '\n';
  header_written_ = true;
}

}  // namespace leeway::io
