#include "leeway/env/environment.hpp"

#include "leeway/core/frames.hpp"

namespace leeway::env {

Environment::Environment(const WindParams& wind, const CurrentParams& current, double duration_s,
                         std::vector<double> wind_heights_m, std::uint64_t seed)
    : wind_(wind, duration_s, std::move(wind_heights_m), seed),
      current_n_(core::polar_toward(current.speed_mps, current.toward_rad)) {}

}  // namespace leeway::env
