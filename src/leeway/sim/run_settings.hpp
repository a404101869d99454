#pragma once
// How long and how finely a run is integrated, controlled and recorded.

namespace leeway::sim {

struct RunSettings {
  double t0_s = 0.0;          // start time (s)
  double duration_s = 200.0;  // (s)
  double dt_s = 0.01;         // integration step (s)
  double control_dt_s = 0.1;  // controller period, a whole multiple of dt (s)
  double record_dt_s = 0.1;   // recording period, a whole multiple of dt (s)
};

// Throws InputError unless every period is positive, the duration and the control and record
// periods are whole multiples of dt, and the recording stays below 1e7 rows.
void validate(const RunSettings& s);

}  // namespace leeway::sim
