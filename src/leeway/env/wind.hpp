#pragma once
// The two wind models: paper 1's (log profile, NORSOK gusts, wandering direction) and paper 2's
// scripted cases (speed and direction each a constant plus a sinusoid, uniform in height).

#include <numbers>
#include <cstdint>
#include <variant>

#include "leeway/core/vec.hpp"
#include "leeway/env/direction_flux.hpp"
#include "leeway/env/norsok_gusts.hpp"

namespace leeway::env {

// Paper 1, eqs 37-43. Directions: the wind blows FROM `from_rad` (clockwise from north).
struct NorsokWindParams {
  double U_m10 = 5.0;                    // mean wind speed at 10 m (m/s)
  double from_rad = 0.0;                 // mean direction the wind comes from (rad)
  bool gusts = true;                     // add NORSOK gusts (eqs 37-39)
  int gust_frequencies = 1000;           // frequency lines in (0, gust_f_max] (-)
  double gust_f_max_hz = 0.4;            // top of the gust band (Hz)
  double direction_noise = 0.0;          // sigma of the white noise w of eq 43 (rad/sqrt(s))
  double direction_limit_rad = std::numbers::pi / 36;  // saturation of the flux, 5 deg (rad)
};

// Paper 2, section 5.1: a(t) = speed_mean + speed_amplitude sin(2 pi speed_freq t), and the
// direction the wind comes from likewise.
struct ScriptedWindParams {
  double speed_mean = 10.0;           // (m/s)
  double speed_amplitude = 0.0;       // (m/s)
  double speed_frequency_hz = 1.0;    // (Hz)
  double from_mean_rad = 0.0;         // direction the wind comes from (rad)
  double from_amplitude_rad = 0.0;    // (rad)
  double from_frequency_hz = 1.0;     // (Hz)
};

using WindParams = std::variant<NorsokWindParams, ScriptedWindParams>;

// A wind field for one run, its randomness drawn once from the seed.
class Wind {
 public:
  // `heights_m` are the heights at which the boat asks for the wind (gusts are synthesised there
  // and interpolated between); `duration_s` the length of the run.
  Wind(const WindParams& params, double duration_s, std::vector<double> heights_m,
       std::uint64_t seed, double grid_dt_s = 0.05);

  // The true wind vector in n (north, east components of where it blows TOWARD, m/s) at time t
  // and height h above the sea.
  core::Vec2 at(double t_s, double height_m) const;

  // Mean (gust-free) speed at height h, and the gust alone: for plots and tests.
  double mean_speed(double height_m) const;
  double gust(double t_s, double height_m) const;
  const WindParams& params() const { return params_; }

 private:
  WindParams params_;
  double log_factor_ = 0.0;     // U_m10 (5/2) sqrt(k) of eq 40 (m/s)
  double log_roughness_ = 0.0;  // ln z0
  // A boat that takes its wind at one height (paper 2's) asks for it there at every stage: the
  // mean speed there is computed once (by mean_at, so the same bits) instead of a log a sample.
  double mean_at(double height_m) const;
  std::uint64_t fixed_height_bits_ = 0;
  bool fixed_height_ = false;
  double fixed_height_mean_ = 0.0;
  core::Vec2 toward_{1.0, 0.0};  // unit vector of the mean direction the wind blows toward
  GustField gusts_;
  DirectionFlux flux_;
  // A scripted wind without sinusoids is one vector for the whole run: computed once (the same
  // arithmetic as at(), so the same bits), instead of two sines and a sincos every sample.
  bool steady_scripted_ = false;
  core::Vec2 steady_{0.0, 0.0};
};

}  // namespace leeway::env
