#pragma once
// Wind gusts from the NORSOK N-003 spectrum (paper 1, eqs 37-39), synthesised once per run on a
// time grid at each height the boat reaches and then looked up, so integration stages cost two interpolations
// instead of a sum over hundreds of cosines. The evenly spaced lines make the synthesis a DFT:
// it costs O(L log L) per height for a period of L grid steps (FFTW), not lines x steps.

#include <cstdint>
#include <memory>
#include <vector>

#include "leeway/core/interp.hpp"
#include "leeway/core/rng.hpp"

namespace leeway::env {

// NORSOK spectral density S(f, z) of the gust speed (m^2/s^2/Hz) at height h above the sea for
// a mean speed U_m10 at 10 m (paper 1, eqs 37-38, with -z = h).
double norsok_spectrum(double f_hz, double height_m, double U_m10);

struct GustSynthesis {
  double U_m10 = 5.0;               // mean wind speed at 10 m (m/s)
  double f_max_hz = 0.4;            // highest gust frequency; the band is (0, f_max] (Hz)
  int n_frequencies = 1000;         // frequency lines, at the midpoints of equal bins (-)
  double grid_dt_s = 0.05;          // time step of the synthesised series (s)
  double duration_s = 200.0;        // the series covers [0, duration] (s)
  std::vector<double> heights_m{};  // heights at which the series is synthesised (m), increasing
};

// U_g(t, h) = sum_i sqrt(2 S(f_i, h) df) cos(2 pi f_i t + phase_i) (paper 1, eq 39), one uniform
// phase per frequency drawn from the run's seed and shared by all heights. The grid is
// grid_dt_s when 1 / (df grid_dt_s) is an integer (the defaults: 50 n_frequencies), else the
// largest step below it that makes it one.
class GustField {
 public:
  GustField() = default;
  GustField(const GustSynthesis& synthesis, core::Rng& rng);

  // Gust speed (m/s) at time t (s) and height h (m); linear in both, held beyond the grid's ends.
  double operator()(double t_s, double height_m) const;

  // The variance the synthesis carries at height h: sum of S(f_i, h) df (m^2/s^2).
  double line_variance(double height_m) const;

  bool empty() const { return store_ == nullptr; }

  // How many heights' series have been synthesised: each is made the first time a lookup needs
  // it, so a boat that stays near upright costs two heights, not all of them.
  std::size_t heights_filled() const;

 private:
  struct Store;
  const double* column(std::size_t j) const;  // height j's series, synthesised on first use

  GustSynthesis synthesis_;
  core::Grid heights_;  // synthesis_.heights_m, for constant-time lookup (when more than one)
  double inv_grid_dt_ = 0.0;  // 1 / grid_dt_s: the lookup multiplies
  std::size_t n_times_ = 0;
  // The phases and the columns made so far, shared by copies of the field (a column, once made,
  // is only read).
  std::shared_ptr<Store> store_;
};

}  // namespace leeway::env
