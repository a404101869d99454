#include "leeway/sim/metrics.hpp"

#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::sim {

RunMetrics compute_metrics(const Recording& rec, double from_s) {
  RunMetrics m;
  m.from_s = from_s;
  if (rec.rows.empty()) return m;
  const auto& first = rec.rows.front().obs;
  const auto& last = rec.rows.back().obs;
  m.distance_north_m = last.north_m - first.north_m;
  m.distance_east_m = last.east_m - first.east_m;
  for (std::size_t i = 1; i < rec.rows.size(); ++i) {
    const auto& a = rec.rows[i - 1].obs;
    const auto& b = rec.rows[i].obs;
    m.path_length_m += std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
  }
  for (const auto& row : rec.rows) {
    const auto& o = row.obs;
    if (o.t_s < from_s - 1e-9) continue;
    const double leeward = -boat::windward_side(o);
    ++m.samples;
    m.mean_speed_over_ground_mps += o.speed_over_ground_mps;
    m.mean_speed_through_water_mps += std::hypot(o.surge_water_mps, o.sway_water_mps);
    m.mean_heel_leeward_deg += core::rad2deg(leeward * o.roll_rad);
    m.max_heel_deg = std::max(m.max_heel_deg, std::abs(core::rad2deg(o.roll_rad)));
    m.mean_drift_leeward_deg += core::rad2deg(leeward * boat::drift_angle(o));
    m.mean_abs_rudder_deg += std::abs(core::rad2deg(o.rudder_rad));
    m.mean_true_wind_angle_deg +=
        std::abs(core::rad2deg(core::wrap_pi(o.true_wind_from_rad - o.heading_rad)));
  }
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

}  // namespace leeway::sim
