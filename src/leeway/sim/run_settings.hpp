#pragma once
// How long and how finely a run is integrated, controlled and recorded.

namespace leeway::sim {

// The longest run (s), the one limit that the scenario loader and validate() both apply.
inline constexpr double kMaxDurationS = 1e6;
// The most rows a run may record, at duration_s / record_dt_s.
inline constexpr double kMaxRecordedRows = 1e7;

struct RunSettings {
  double t0_s = 0.0;          // start time (s)
  double duration_s = 200.0;  // (s)
  double dt_s = 0.01;         // integration step (s)
  double control_dt_s = 0.1;  // controller period, a whole multiple of dt (s)
  double record_dt_s = 0.1;   // recording period, a whole multiple of dt (s)
};

// Throws InputError unless every period is positive, the duration is at most kMaxDurationS, the
// duration and the control and record periods are whole multiples of dt, and the recording stays
// within kMaxRecordedRows rows.
void validate(const RunSettings& s);

}  // namespace leeway::sim
