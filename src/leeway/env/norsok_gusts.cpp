#include "leeway/env/norsok_gusts.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include <fftw3.h>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/interp.hpp"

namespace leeway::env {

namespace {
constexpr double kNorsokN = 0.468;  // n of paper 1, eq 37
// Below lines x samples = kDirectSumLimit x M the lines are summed directly, by phasors advanced
// by multiplication; they drift slowly, so they are re-anchored with cos/sin every
// kReanchorSteps samples.
constexpr std::size_t kDirectSumLimit = 24;
constexpr std::size_t kReanchorSteps = 256;

// FFTW's planner is not thread-safe (runs of a sweep synthesise their gusts in parallel);
// executing a plan is.
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

// In place on x[0, 2M): given a_i = x[i] and b_i = x[M + i] (i < M), leaves
//   x[k] = sum_i a_i cos(theta_ik) - b_i sin(theta_ik),  theta_ik = pi (i + 1/2) k / M,
// for k in [0, 2M): the sum of eq 39 with a_i = A_i cos(phase_i), b_i = A_i sin(phase_i). With
// C_k = sum a_i cos(theta_ik) (FFTW's REDFT10, a DCT-II, halved) and S_k = sum b_i sin(theta_ik)
// (RODFT10, a DST-II, gives S_{k+1}, halved), and theta_{i,2M-k} = (2i + 1) pi - theta_ik,
//   x[k] = C_k - S_k,  x[2M - k] = -C_k - S_k,  for k in [0, M],  with S_0 = 0 and C_M = 0.
// O(M log M). Plans are made with FFTW_ESTIMATE | FFTW_UNALIGNED, so the algorithm (and its
// rounding) depends only on M, not on timing or on where the table sits in memory: the same
// seed gives the same bytes in every run.
// The plans kept for the process, destroyed at exit (after every sweep's threads have ended)
// so that FFTW's memory is returned and a leak checker sees none.
struct PlanCache {
  std::map<std::size_t, std::pair<fftw_plan, fftw_plan>> plans;
  PlanCache() = default;
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;
  ~PlanCache() {
    const std::lock_guard lock(fftw_planner_mutex());
    for (auto& [m, p] : plans) {
      fftw_destroy_plan(p.first);
      fftw_destroy_plan(p.second);
    }
    fftw_cleanup();
  }
};

class HalfShiftedDft {
 public:
  explicit HalfShiftedDft(std::size_t m) : m_(m) {
    // Plans of up to kCachedPoints points live for the process, one pair per length, so that
    // the many short runs of a sweep plan once (planning computes FFTW's twiddle tables, more
    // work than a transform); longer ones are planned for one synthesis and freed with it.
    if (m <= kCachedPoints) {
      const std::lock_guard lock(fftw_planner_mutex());
      static PlanCache cache;
      auto [it, inserted] = cache.plans.try_emplace(m);
      if (inserted) it->second = plan(m);
      plans_ = it->second;
      owned_ = false;
    } else {
      const std::lock_guard lock(fftw_planner_mutex());
      plans_ = plan(m);
    }
  }
  HalfShiftedDft(const HalfShiftedDft&) = delete;
  HalfShiftedDft& operator=(const HalfShiftedDft&) = delete;
  ~HalfShiftedDft() {
    if (!owned_) return;
    const std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plans_.first);
    fftw_destroy_plan(plans_.second);
  }
  void operator()(double* x) const;

 private:
  static constexpr std::size_t kCachedPoints = std::size_t{1} << 17;
  // Planned on a buffer of its own and executed on the caller's with fftw_execute_r2r, which
  // FFTW_UNALIGNED allows at any address.
  static std::pair<fftw_plan, fftw_plan> plan(std::size_t m) {
    const int n = static_cast<int>(m);
    std::vector<double> buffer(2 * m);
    const unsigned flags = FFTW_ESTIMATE | FFTW_UNALIGNED;
    std::pair<fftw_plan, fftw_plan> p{fftw_plan_r2r_1d(n, buffer.data(), buffer.data(), FFTW_REDFT10, flags),
                                      fftw_plan_r2r_1d(n, buffer.data() + m, buffer.data() + m, FFTW_RODFT10, flags)};
    if (!p.first || !p.second)
      throw core::InputError(fmt::format("gust synthesis: FFTW could not plan a transform of {} points", m));
    return p;
  }
  std::size_t m_;
  std::pair<fftw_plan, fftw_plan> plans_;
  bool owned_ = true;
};

void HalfShiftedDft::operator()(double* x) const {
  const std::size_t m = m_;
  fftw_execute_r2r(plans_.first, x, x);
  fftw_execute_r2r(plans_.second, x + m, x + m);
  // Now x[k] = 2 C_k for k < M and x[M + k - 1] = 2 S_k for k in [1, M]. Unpack in place in
  // pairs (k, M + 1 - k): each pair reads its four inputs before writing its four outputs, and
  // the slots it writes are exactly the ones it read.
  const std::size_t two_m = 2 * m;
  const auto S = [&](std::size_t k) { return 0.5 * x[m + k - 1]; };
  const double s_m = S(m);
  x[0] *= 0.5;  // k = 0: C_0 - S_0, S_0 = 0
  if (m == 1) {
    x[1] = -s_m;  // k = M = 1: -S_1 (C_1 = 0)
    return;
  }
  // k = 1 with k' = M: x[1] = C_1 - S_1, x[2M - 1] = -C_1 - S_1, x[M] = -S_M.
  {
    const double c1 = 0.5 * x[1], s1 = S(1);
    x[1] = c1 - s1;
    x[two_m - 1] = -c1 - s1;
    x[m] = -s_m;
  }
  for (std::size_t k = 2; 2 * k <= m + 1; ++k) {
    const std::size_t kk = m + 1 - k;  // k <= kk < M
    const double ck = 0.5 * x[k], sk = S(k), ckk = 0.5 * x[kk], skk = S(kk);
    x[k] = ck - sk;
    x[two_m - k] = -ck - sk;
    x[kk] = ckk - skk;
    x[two_m - kk] = -ckk - skk;
  }
}
}  // namespace

double norsok_spectrum(double f_hz, double height_m, double U_m10) {
  const double a = U_m10 / 10.0, zr = height_m / 10.0;
  const double x = 172.0 * f_hz * std::pow(zr, 2.0 / 3.0) * std::pow(a, -0.75);  // eq 38
  return 320.0 * a * a * std::pow(zr, 0.45) /
         std::pow(1.0 + std::pow(x, kNorsokN), 5.0 / (3.0 * kNorsokN));  // eq 37
}

// What a height's column is computed from, kept for the heights the boat has not asked for yet:
// each column is filled the first time a lookup needs it (std::call_once: runs sharing a field
// may sample it from several threads) and then only read. A column depends on its height's
// amplitudes and the shared phases alone, so filling it late gives the bytes filling it first
// would.
struct GustField::Store {
  GustSynthesis s;
  std::size_t n_lines = 0, m = 0, n_times = 0;
  double df = 0.0, grid_dt = 0.0;
  bool direct_sum = false;                // summed line by line (short records) rather than by the DFT
  std::vector<double> phase, cos_phase, sin_phase;
  std::unique_ptr<std::once_flag[]> once;
  std::unique_ptr<std::atomic<const double*>[]> ready;  // a height's filled column, or null
  std::vector<std::unique_ptr<double[]>> columns;

  double amplitude(std::size_t i, std::size_t j) const {
    const double f = (static_cast<double>(i) + 0.5) * df;
    return std::sqrt(2.0 * norsok_spectrum(f, s.heights_m[j], s.U_m10) * df);  // eq 39
  }
  void fill(std::size_t j);
};

void GustField::Store::fill(std::size_t j) {
  auto column_owner = std::make_unique<double[]>(n_times);  // zeros
  double* column = column_owner.get();
  if (!(s.U_m10 <= 0.0)) {
    if (direct_sum) {
      for (std::size_t i = 0; i < n_lines; ++i) {
        const double w = 2.0 * core::kPi * (static_cast<double>(i) + 0.5) * df;
        const std::complex<double> step = std::polar(1.0, w * grid_dt);
        const double a = amplitude(i, j);
        std::complex<double> phasor;
        for (std::size_t k = 0; k < n_times; ++k) {
          if (k % kReanchorSteps == 0) phasor = std::polar(1.0, w * (static_cast<double>(k) * grid_dt) + phase[i]);
          column[k] += a * phasor.real();
          phasor *= step;
        }
      }
    } else {
      // Transformed inside the column when the run spans a whole period L (long runs: no memory
      // beyond the table), else in a scratch buffer of L values.
      std::vector<double> scratch(n_times >= 2 * m ? 0 : 2 * m);
      double* work = scratch.empty() ? column : scratch.data();
      for (std::size_t i = 0; i < n_lines; ++i) {
        const double a = amplitude(i, j);
        work[i] = a * cos_phase[i];
        work[m + i] = a * sin_phase[i];
      }
      const HalfShiftedDft half_shifted_dft(m);
      half_shifted_dft(work);
      if (!scratch.empty()) std::copy(work, work + n_times, column);
      // Beyond one period the series changes sign: U(t + 1/df) = -U(t).
      for (std::size_t k = 2 * m; k < n_times; ++k) column[k] = -column[k - 2 * m];
    }
  }
  columns[j] = std::move(column_owner);
  ready[j].store(column, std::memory_order_release);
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
  const std::size_t nz = s.heights_m.size();
  auto store = std::make_shared<Store>();
  Store& st = *store;
  st.s = s;
  st.n_lines = static_cast<std::size_t>(s.n_frequencies);
  st.df = s.f_max_hz / s.n_frequencies;
  // The lines f_i = (i + 1/2) df sampled every dt make the phases 2 pi (i + 1/2) k / L with
  // L = 1 / (df dt): eq 39 on the grid is then a half-shifted DFT of length L = 2 M, which the
  // DCT-II and DST-II of length M give exactly (see HalfShiftedDft). The default lines and grid
  // (0.4 Hz / n lines, 0.05 s) make L = 50 n, an integer; otherwise the grid is refined to the
  // next integer L (nodes still exact line sums; only where the interpolation sits moves).
  // M >= n keeps every line below the grid's Nyquist frequency.
  const double half_l = 0.5 / (st.df * s.grid_dt_s);
  st.m = static_cast<std::size_t>(std::llround(half_l));
  st.grid_dt = s.grid_dt_s;
  if (std::abs(static_cast<double>(st.m) - half_l) > 1e-9 * half_l || st.m < st.n_lines) {
    st.m = std::max<std::size_t>(static_cast<std::size_t>(std::ceil(half_l)), st.n_lines);
    st.grid_dt = 0.5 / (st.df * static_cast<double>(st.m));
  }
  inv_grid_dt_ = 1.0 / st.grid_dt;
  // No mean wind, no gusts: two zeros a height.
  n_times_ = s.U_m10 <= 0.0 ? 2 : static_cast<std::size_t>(std::ceil(s.duration_s / st.grid_dt)) + 2;
  st.n_times = n_times_;
  if (!(s.U_m10 <= 0.0)) {
    // One uniform phase per line, drawn in line order and shared by all heights.
    st.phase.resize(st.n_lines);
    for (auto& p : st.phase) p = 2.0 * core::kPi * core::uniform01(rng);
    // A short record of few lines is cheaper summed line by line than through a transform of a
    // whole period (about 240 M instructions against 10 per line and sample, measured with
    // callgrind): a run of a few seconds, or the ensemble tests' thousands of 1 s records.
    st.direct_sum = st.n_lines * n_times_ < kDirectSumLimit * st.m;
    if (!st.direct_sum) {
      st.cos_phase.resize(st.n_lines);
      st.sin_phase.resize(st.n_lines);
      for (std::size_t i = 0; i < st.n_lines; ++i) {
        st.cos_phase[i] = std::cos(st.phase[i]);
        st.sin_phase[i] = std::sin(st.phase[i]);
      }
    }
  }
  st.once = std::make_unique<std::once_flag[]>(nz);
  st.ready = std::make_unique<std::atomic<const double*>[]>(nz);
  for (std::size_t j = 0; j < nz; ++j) st.ready[j].store(nullptr, std::memory_order_relaxed);
  st.columns.resize(nz);
  store_ = std::move(store);
}

const double* GustField::column(std::size_t j) const {
  if (const double* c = store_->ready[j].load(std::memory_order_acquire)) return c;
  Store& st = *store_;
  std::call_once(st.once[j], [&] { st.fill(j); });
  return st.ready[j].load(std::memory_order_acquire);
}

std::size_t GustField::heights_filled() const {
  std::size_t n = 0;
  for (std::size_t j = 0; store_ && j < synthesis_.heights_m.size(); ++j)
    n += store_->ready[j].load(std::memory_order_acquire) != nullptr;
  return n;
}

double GustField::operator()(double t_s, double height_m) const {
  // NaN fails the first test and lands at 0, so the conversion below only sees [0, n - 1].
  const double kt = !(t_s > 0.0) ? 0.0 : std::min(t_s * inv_grid_dt_, static_cast<double>(n_times_ - 1));
  const std::size_t k = std::min(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(kt)), n_times_ - 2);
  const double wt = kt - static_cast<double>(k);
  if (synthesis_.heights_m.size() == 1) {
    const double* c = column(0);
    return c[k] + wt * (c[k + 1] - c[k]);
  }
  const auto [j, wz] = heights_.locate(height_m);
  const double* c0 = column(j) + k;      // height j at time k; c0 + 1 is time k + 1
  const double* c1 = column(j + 1) + k;  // height j + 1
  const double a = c0[0] + wz * (c1[0] - c0[0]);
  const double b = c0[1] + wz * (c1[1] - c0[1]);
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
