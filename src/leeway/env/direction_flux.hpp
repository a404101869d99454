#pragma once
// Slow wandering of the wind direction (paper 1, eq 43): d(flux)/dt = w, w white noise, with the
// flux saturated at +-limit. Synthesised once per run on a time grid and interpolated.

#include <vector>

#include "leeway/core/rng.hpp"

namespace leeway::env {

struct DirectionFluxSynthesis {
  double noise_intensity = 0.0;  // sigma of w: the flux spreads as sigma sqrt(t) (rad/sqrt(s))
  double limit_rad = 0.0;        // saturation of the flux, 5 deg in paper 1 (rad)
  double grid_dt_s = 0.05;       // time step of the synthesised series (s)
  double duration_s = 200.0;     // the series covers [0, duration] (s)
};

class DirectionFlux {
 public:
  DirectionFlux() = default;
  // Euler-Maruyama: flux_{k+1} = clamp(flux_k + sigma sqrt(dt) N(0, 1)), starting at 0.
  DirectionFlux(const DirectionFluxSynthesis& synthesis, core::Rng& rng);
  // Flux (rad) at time t (s): linear between grid points, held beyond the ends.
  double operator()(double t_s) const;
  bool empty() const { return values_.empty(); }

 private:
  double inv_grid_dt_ = 1.0;  // 1 / grid step: the lookup multiplies
  std::vector<double> values_;
};

}  // namespace leeway::env
