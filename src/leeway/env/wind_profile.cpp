#include "leeway/env/wind_profile.hpp"

#include <cmath>

namespace leeway::env {

double roughness_length(double k) { return 10.0 * std::exp(-2.0 / (5.0 * std::sqrt(k))); }

double mean_wind_speed(double U_m10, double height_m, double k) {
  const double z0 = roughness_length(k);
  if (height_m <= z0) return 0.0;
  return U_m10 * 2.5 * std::sqrt(k) * std::log(height_m / z0);  // paper 1, eq 40
}

}  // namespace leeway::env
