#include "leeway/env/direction_flux.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/error.hpp"

namespace leeway::env {

DirectionFlux::DirectionFlux(const DirectionFluxSynthesis& s, core::Rng& rng)
    : inv_grid_dt_(1.0 / s.grid_dt_s) {
  if (!(s.grid_dt_s > 0) || !(s.duration_s >= 0) || s.noise_intensity < 0 || s.limit_rad < 0)
    throw core::InputError("direction flux: needs grid_dt_s > 0, duration_s >= 0, "
                           "noise_intensity >= 0 and limit >= 0");
  const std::size_t n = static_cast<std::size_t>(std::ceil(s.duration_s / s.grid_dt_s)) + 2;
  values_.resize(n);
  values_[0] = 0.0;
  const double step_sd = s.noise_intensity * std::sqrt(s.grid_dt_s);
  for (std::size_t k = 1; k < n; ++k)
    values_[k] = std::clamp(values_[k - 1] + step_sd * core::standard_normal(rng), -s.limit_rad,
                            s.limit_rad);  // paper 1, eq 43, saturated
}

double DirectionFlux::operator()(double t_s) const {
  const double n1 = static_cast<double>(values_.size() - 1);
  // NaN fails the first test and lands at 0, so the conversion below only sees [0, n - 1].
  const double kt = !(t_s > 0.0) ? 0.0 : std::min(t_s * inv_grid_dt_, n1);
  const std::size_t k = std::min(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(kt)), values_.size() - 2);
  const double w = kt - static_cast<double>(k);
  return values_[k] + w * (values_[k + 1] - values_[k]);
}

}  // namespace leeway::env
