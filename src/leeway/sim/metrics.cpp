#include "leeway/sim/metrics.hpp"

#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::sim {

MetricsAccumulator::MetricsAccumulator(double from_s) { sums_.from_s = from_s; }

void MetricsAccumulator::add(const boat::Observation& o) {
  RunMetrics& m = sums_;
  if (rows_ == 0) {
    first_ = o;
  } else {
    m.path_length_m += std::hypot(o.north_m - last_.north_m, o.east_m - last_.east_m);
  }
  last_ = o;
  ++rows_;
  if (o.t_s < m.from_s - 1e-9) return;
  const double leeward = -boat::windward_side(o);
  ++m.samples;
  m.mean_speed_over_ground_mps += o.speed_over_ground_mps;
  m.mean_speed_through_water_mps += std::hypot(o.surge_water_mps, o.sway_water_mps);
  m.mean_heel_leeward_deg += core::rad2deg(leeward * o.roll_rad);
  m.max_heel_deg = std::max(m.max_heel_deg, std::abs(core::rad2deg(o.roll_rad)));
  m.mean_drift_leeward_deg += core::rad2deg(leeward * boat::drift_angle(o));
  m.mean_abs_rudder_deg += std::abs(core::rad2deg(o.rudder_rad));
  m.mean_true_wind_angle_deg += std::abs(core::rad2deg(core::wrap_pi(o.true_wind_from_rad - o.heading_rad)));
}

RunMetrics MetricsAccumulator::result() const {
  RunMetrics m = sums_;
  if (rows_ == 0) return m;
  m.distance_north_m = last_.north_m - first_.north_m;
  m.distance_east_m = last_.east_m - first_.east_m;
  if (m.samples > 0) {
    const double n = m.samples;
    m.mean_speed_over_ground_mps /= n;
    m.mean_speed_through_water_mps /= n;
    m.mean_heel_leeward_deg /= n;
    m.mean_drift_leeward_deg /= n;
    m.mean_abs_rudder_deg /= n;
    m.mean_true_wind_angle_deg /= n;
  }
  return m;
}

RunMetrics compute_metrics(const Recording& rec, double from_s) {
  MetricsAccumulator acc(from_s);
  for (const auto& row : rec.rows) acc.add(row.obs);
  return acc.result();
}

}  // namespace leeway::sim
