#include "leeway/env/wind.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/env/wind_profile.hpp"

namespace leeway::env {

namespace {
// Independent random streams of one seed.
constexpr std::uint64_t kGustStream = 1;
constexpr std::uint64_t kDirectionStream = 2;
}  // namespace

Wind::Wind(const WindParams& params, double duration_s, std::vector<double> heights_m,
           std::uint64_t seed, double grid_dt_s)
    : params_(params) {
  if (const auto* p = std::get_if<NorsokWindParams>(&params_)) {
    log_factor_ = p->U_m10 * 2.5 * std::sqrt(kSurfaceDragCoefficient);
    log_roughness_ = std::log(roughness_length());
    toward_ = core::polar_toward(1.0, p->from_rad + core::kPi);
    if (heights_m.size() == 1) {
      fixed_height_ = true;
      fixed_height_bits_ = std::bit_cast<std::uint64_t>(heights_m.front());
      fixed_height_mean_ = mean_at(heights_m.front());
    }
    if (p->gusts) {
      core::Rng rng = core::make_rng(seed, kGustStream);
      gusts_ = GustField({p->U_m10, p->gust_f_max_hz, p->gust_frequencies, grid_dt_s, duration_s,
                          std::move(heights_m)},
                         rng);
    }
    if (p->direction_noise > 0.0) {
      core::Rng rng = core::make_rng(seed, kDirectionStream);
      flux_ = DirectionFlux({p->direction_noise, p->direction_limit_rad, grid_dt_s, duration_s}, rng);
    }
  } else if (const auto& sc = std::get<ScriptedWindParams>(params_);
             sc.speed_amplitude == 0.0 && sc.from_amplitude_rad == 0.0) {
    // speed_mean + 0 sin(.) and from_mean + 0 sin(.) are the means exactly (sin is finite).
    steady_ = core::polar_toward(sc.speed_mean + 0.0, sc.from_mean_rad + 0.0 + core::kPi);
    steady_scripted_ = true;
  }
}

double Wind::mean_speed(double height_m) const {
  if (const auto* p = std::get_if<NorsokWindParams>(&params_))
    return mean_wind_speed(p->U_m10, height_m);
  return std::get<ScriptedWindParams>(params_).speed_mean;
}

double Wind::gust(double t_s, double height_m) const {
  return gusts_.empty() ? 0.0 : gusts_(t_s, height_m);
}

double Wind::mean_at(double height_m) const {
  // eq 40 as mean_wind_speed() computes it, with its constants taken out of the loop
  const double log_h = height_m > 0.0 ? std::log(height_m) : log_roughness_;
  return log_h > log_roughness_ ? log_factor_ * (log_h - log_roughness_) : 0.0;
}

core::Vec2 Wind::at(double t_s, double height_m) const {
  if (const auto* p = std::get_if<NorsokWindParams>(&params_)) {
    const double mean = fixed_height_ && std::bit_cast<std::uint64_t>(height_m) == fixed_height_bits_
                            ? fixed_height_mean_
                            : mean_at(height_m);
    const double speed = mean + gust(t_s, height_m);  // eq 41
    if (flux_.empty()) return speed * toward_;  // eq 42, steady direction
    // Eqs 42-43. RK4's k2 and k3 ask at the same time, and so do a step's k4 and the next
    // observation or k1: the direction's cosine and sine are kept for the last direction this
    // thread asked (Wind is shared between threads), keyed on its bits, so they are the values
    // cos and sin return for it (polar_toward's arithmetic, the same bits).
    const double direction = p->from_rad + core::kPi + flux_(t_s);
    thread_local std::uint64_t last_bits = 0;  // 0.0, whose cosine is 1 and sine 0
    thread_local double last_cos = 1.0, last_sin = 0.0;
    if (const auto bits = std::bit_cast<std::uint64_t>(direction); bits != last_bits) {
      last_bits = bits;
      last_cos = std::cos(direction);
      last_sin = std::sin(direction);
    }
    return {speed * last_cos, speed * last_sin};
  }
  if (steady_scripted_) return steady_;
  const auto& s = std::get<ScriptedWindParams>(params_);
  const double speed = s.speed_mean + s.speed_amplitude *
                                          std::sin(2.0 * core::kPi * s.speed_frequency_hz * t_s);
  const double from = s.from_mean_rad + s.from_amplitude_rad *
                                            std::sin(2.0 * core::kPi * s.from_frequency_hz * t_s);
  return core::polar_toward(speed, from + core::kPi);
}

}  // namespace leeway::env
