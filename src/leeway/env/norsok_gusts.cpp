#include "leeway/env/norsok_gusts.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/interp.hpp"

namespace leeway::env {

namespace {
constexpr double kNorsokN = 0.468;  // n of paper 1, eq 37
// Phasors advanced by multiplication drift slowly; re-anchor them with cos/sin this often.
constexpr std::size_t kReanchorSteps = 256;
}  // namespace

double norsok_spectrum(double f_hz, double height_m, double U_m10) {
  const double a = U_m10 / 10.0, zr = height_m / 10.0;
  const double x = 172.0 * f_hz * std::pow(zr, 2.0 / 3.0) * std::pow(a, -0.75);  // eq 38
  return 320.0 * a * a * std::pow(zr, 0.45) /
         std::pow(1.0 + std::pow(x, kNorsokN), 5.0 / (3.0 * kNorsokN));  // eq 37
}

GustField::GustField(const GustSynthesis& s, core::Rng& rng) : synthesis_(s) {
  if (s.heights_m.empty() || s.n_frequencies < 1 || !(s.grid_dt_s > 0) || !(s.duration_s >= 0) ||
      !(s.f_max_hz > 0))
    throw core::InputError("gust synthesis: needs heights, n_frequencies >= 1, grid_dt_s > 0, "
                           "f_max_hz > 0 and duration_s >= 0");
  for (std::size_t j = 1; j < s.heights_m.size(); ++j)
    if (!(s.heights_m[j] > s.heights_m[j - 1]))
      throw core::InputError("gust synthesis: heights must increase strictly");
  if (s.heights_m.size() > 1) heights_ = core::Grid(s.heights_m, "gust synthesis heights");
  inv_grid_dt_ = 1.0 / s.grid_dt_s;
  if (s.U_m10 <= 0.0) {  // no mean wind, no gusts
    n_times_ = 2;
    values_.assign(2 * s.heights_m.size(), 0.0);
    return;
  }
  const std::size_t nz = s.heights_m.size();
  n_times_ = static_cast<std::size_t>(std::ceil(s.duration_s / s.grid_dt_s)) + 2;
  values_.assign(n_times_ * nz, 0.0);

  const double df = s.f_max_hz / s.n_frequencies;
  std::vector<double> amplitude(nz);
  for (int i = 0; i < s.n_frequencies; ++i) {
    const double f = (i + 0.5) * df;
    const double phase = 2.0 * core::kPi * core::uniform01(rng);
    for (std::size_t j = 0; j < nz; ++j)
      amplitude[j] = std::sqrt(2.0 * norsok_spectrum(f, s.heights_m[j], s.U_m10) * df);  // eq 39
    const double w = 2.0 * core::kPi * f;
    const std::complex<double> step = std::polar(1.0, w * s.grid_dt_s);
    std::complex<double> phasor;
    for (std::size_t k = 0; k < n_times_; ++k) {
      if (k % kReanchorSteps == 0) phasor = std::polar(1.0, w * (k * s.grid_dt_s) + phase);
      const double c = phasor.real();
      double* row = &values_[k * nz];
      for (std::size_t j = 0; j < nz; ++j) row[j] += amplitude[j] * c;
      phasor *= step;
    }
  }
}

double GustField::operator()(double t_s, double height_m) const {
  const std::size_t nz = synthesis_.heights_m.size();
  // NaN fails the first test and lands at 0, so the conversion below only sees [0, n - 1].
  const double kt = !(t_s > 0.0) ? 0.0 : std::min(t_s * inv_grid_dt_, static_cast<double>(n_times_ - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(kt)), n_times_ - 2);
  const double wt = kt - static_cast<double>(k);
  const double* r0 = &values_[k * nz];
  const double* r1 = r0 + nz;
  if (nz == 1) return r0[0] + wt * (r1[0] - r0[0]);
  const auto [j, wz] = heights_.locate(height_m);
  const double a = r0[j] + wz * (r0[j + 1] - r0[j]);
  const double b = r1[j] + wz * (r1[j + 1] - r1[j]);
  return a + wt * (b - a);
}

double GustField::line_variance(double height_m) const {
  const double df = synthesis_.f_max_hz / synthesis_.n_frequencies;
  double sum = 0.0;
  for (int i = 0; i < synthesis_.n_frequencies; ++i)
    sum += norsok_spectrum((i + 0.5) * df, height_m, synthesis_.U_m10) * df;
  return sum;
}

}  // namespace leeway::env
