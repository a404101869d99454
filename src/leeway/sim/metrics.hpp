#pragma once
// Figures of merit computed from a recording.

#include "leeway/sim/recorder.hpp"

namespace leeway::sim {

struct RunMetrics {
  double from_s = 0.0;                    // statistics cover [from_s, end] (s)
  int samples = 0;                        // recorded rows in that window
  double distance_north_m = 0.0;          // displacement over the whole run (m)
  double distance_east_m = 0.0;
  double path_length_m = 0.0;             // along the recorded track, whole run (m)
  double mean_speed_over_ground_mps = 0.0;
  double mean_speed_through_water_mps = 0.0;  // sqrt(u_r^2 + v_r^2)
  double mean_heel_leeward_deg = 0.0;     // roll, positive to leeward
  double max_heel_deg = 0.0;              // largest |roll|
  double mean_drift_leeward_deg = 0.0;    // course - heading, positive to leeward
  double mean_abs_rudder_deg = 0.0;
  double mean_true_wind_angle_deg = 0.0;  // |true wind from - heading| wrapped to [0, 180]
};

// Statistics of the rows recorded at or after from_s.
RunMetrics compute_metrics(const Recording& rec, double from_s);

}  // namespace leeway::sim
