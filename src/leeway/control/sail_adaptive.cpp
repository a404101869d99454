#include "leeway/control/sail_adaptive.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

double apparent_wind_toward(const boat::Observation& obs) {
  return core::wrap_pi(obs.apparent_wind_angle_rad + core::kPi);
}

double true_wind_toward(const boat::Observation& obs) {
  return core::wrap_pi(obs.true_wind_from_rad + core::kPi);
}

double boom_side(double psi_aw) { return psi_aw > 0.0 ? -1.0 : 1.0; }

double sail_limit(double psi_aw, const SailAdaptiveParams& p) {
  return std::min(std::abs(core::kPi - std::abs(psi_aw)), p.sail_max_rad);  // eq 12
}

double optimal_sail(double psi_tw, double theta_bar) {
  return core::kPi / 2.0 * (std::cos(psi_tw - theta_bar) + 1.0) / 2.0;  // eq 15
}

double sail_limit_with_margin(double psi_aw, const SailAdaptiveParams& p) {
  return std::max(sail_limit(psi_aw, p) - p.eps_delta_s_rad, 0.0);
}

double adaptive_sail(const boat::Observation& obs, double vdot_star, double theta_bar, double dt,
                     const SailAdaptiveParams& p) {
  const double psi_aw = apparent_wind_toward(obs);
  const double limit = sail_limit(psi_aw, p);
  // Eq 13 read as the rate of |delta_s| (docs/model-notes.md): positive eases the sail.
  const double rate = -p.k_s * (vdot_star - obs.surge_accel_mps2);
  const double opened = std::max(std::abs(obs.sail_rad) + rate * dt, 0.0);  // eq 14
  double magnitude;
  if (rate <= 0.0)  // speed up, eq 16
    magnitude = std::max(opened, std::min(std::abs(optimal_sail(true_wind_toward(obs), theta_bar)),
                                          sail_limit_with_margin(psi_aw, p)));
  else  // slow down, eq 17
    magnitude = std::min(opened, limit);
  return boom_side(psi_aw) * std::min(magnitude, limit);  // within eq 12
}

}  // namespace leeway::control
