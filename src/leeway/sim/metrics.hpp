#pragma once
// Figures of merit of a run, from its recording or online as it goes (the same numbers, bit for
// bit: both add the same terms in the same order), so a run that streams its trajectory to disk
// need not keep it in memory to summarise it.

#include <cstddef>

#include "leeway/boat/observation.hpp"
#include "leeway/sim/observer.hpp"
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

// The metrics of the rows shown so far, in time order; as an Observer it sees the rows a
// Recorder at the same period would keep. Memory is constant whatever the run's length.
class MetricsAccumulator final : public Observer {
 public:
  explicit MetricsAccumulator(double from_s);
  void add(const boat::Observation& o);
  void on_step(const StepView& s) override { add(s.observation); }
  bool needs_forces() const override { return false; }
  // The metrics of everything added (means divided out); the accumulator can go on after it.
  RunMetrics result() const;
  std::size_t rows() const { return rows_; }
  // The last row added (default-constructed before the first).
  const boat::Observation& last() const { return last_; }

 private:
  RunMetrics sums_;
  boat::Observation first_, last_;
  std::size_t rows_ = 0;
};

// Statistics of the rows recorded at or after from_s.
RunMetrics compute_metrics(const Recording& rec, double from_s);

}  // namespace leeway::sim
