#pragma once
// What the sea and the air do at one point and time: true wind and current, as the boat sees them.

#include <cstdint>
#include <vector>

#include "leeway/core/vec.hpp"
#include "leeway/env/wind.hpp"

namespace leeway::env {

// Wind and current at one point and time.
struct EnvSample {
  core::Vec2 wind_n{0.0, 0.0};     // true wind, where it blows TOWARD, in n (m/s)
  core::Vec2 current_n{0.0, 0.0};  // water velocity, where it flows TOWARD, in n (m/s)
};

struct CurrentParams {
  double speed_mps = 0.0;   // (m/s)
  double toward_rad = 0.0;  // direction the current sets toward, clockwise from north (rad)
};

class Environment {
 public:
  Environment(const WindParams& wind, const CurrentParams& current, double duration_s,
              std::vector<double> wind_heights_m, std::uint64_t seed);

  // Wind at height h (m) and current at time t; uniform in the horizontal.
  EnvSample sample(double t_s, double wind_height_m) const {
    return {wind_.at(t_s, wind_height_m), current_n_};
  }
  const core::Vec2& current_n() const { return current_n_; }

 private:
  Wind wind_;
  core::Vec2 current_n_;
};

}  // namespace leeway::env
