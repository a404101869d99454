#include "leeway/sim/run_settings.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::sim {

namespace {

void require_multiple(double period, double dt, const char* key) {
  const double n = period / dt;
  if (std::abs(n - std::round(n)) > 1e-9 * n || std::round(n) < 1)
    throw core::InputError(fmt::format("run.{} = {} s must be a whole multiple (>= 1) of run.dt_s = {} s",
                                       key, period, dt));
}
}  // namespace

void validate(const RunSettings& s) {
  if (!(s.dt_s > 0.0 && s.dt_s <= 1.0))
    throw core::InputError(fmt::format("run.dt_s = {} s is outside (0, 1]", s.dt_s));
  if (!(s.duration_s > 0.0 && s.duration_s <= kMaxDurationS))
    throw core::InputError(fmt::format("run.duration_s = {} s is outside (0, {}] s", s.duration_s, kMaxDurationS));
  require_multiple(s.duration_s, s.dt_s, "duration_s");
  require_multiple(s.control_dt_s, s.dt_s, "control_dt_s");
  require_multiple(s.record_dt_s, s.dt_s, "record_dt_s");
  // The recording is kept in memory: at most kMaxRecordedRows rows (about 2 GB).
  if (s.duration_s / s.record_dt_s > kMaxRecordedRows)
    throw core::InputError(fmt::format("run.duration_s / run.record_dt_s = {:.0f} rows exceeds {:.0f}: "
                                       "record less often", s.duration_s / s.record_dt_s, kMaxRecordedRows));
}

}  // namespace leeway::sim
