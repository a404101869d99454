// Tests for leeway/env/norsok_gusts.hpp: the NORSOK spectrum (paper 1, eqs 37-38) and the gust
// synthesis (eq 39).

#include "leeway/env/norsok_gusts.hpp"

#include <cmath>
#include <complex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/rng.hpp"

namespace {

using leeway::core::InputError;
using leeway::core::kPi;
using leeway::core::make_rng;
using leeway::env::GustField;
using leeway::env::GustSynthesis;
using leeway::env::norsok_spectrum;

// Integral of S(f, h) over (0, f_max] by composite Simpson on 200 000 intervals, independent of
// the synthesis' midpoint rule. S has an x^0.468 cusp at f = 0; the rule still converges to about
// 1e-5 relative here (checked against 2 000 000 intervals), far inside every tolerance below.
double spectrum_integral(double f_max, double h, double U) {
  const int n = 200000;
  const double step = f_max / n;
  double sum = norsok_spectrum(0.0, h, U) + norsok_spectrum(f_max, h, U);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * norsok_spectrum(i * step, h, U);
  return sum * step / 3.0;
}

GustSynthesis synthesis(double duration, std::vector<double> heights, double U = 5.0) {
  GustSynthesis s;
  s.U_m10 = U;
  s.f_max_hz = 0.4;
  s.n_frequencies = 1000;
  s.grid_dt_s = 0.05;
  s.duration_s = duration;
  s.heights_m = std::move(heights);
  return s;
}

GustField make_field(const GustSynthesis& s, std::uint64_t seed) {
  auto rng = make_rng(seed, 1);
  return GustField(s, rng);
}

TEST(NorsokSpectrum, HandEvaluationOfEqs37And38) {
  // f = 0.1 Hz, h = 10 m, U_m10 = 5 m/s: U/10 = 0.5, h/10 = 1,
  // x = 172 * 0.1 * 1^(2/3) * 0.5^-0.75 = 28.926837, x^0.468 = 4.829352,
  // (1 + x^0.468)^(5 / (3 * 0.468)) = 5.829352^3.561254 = 532.80451,
  // S = 320 * 0.25 * 1^0.45 / 532.80451 = 0.150148879 m^2/s^2/Hz.
  EXPECT_NEAR(norsok_spectrum(0.1, 10.0, 5.0), 0.15014887898194856, 1e-12);
  // f = 0.05 Hz, h = 5.2 m, U = 8 m/s: x = 172 * 0.05 * 0.52^(2/3) * 0.8^-0.75 = 6.574305,
  // numerator 320 * 0.64 * 0.52^0.45 = 152.59189, denominator 79.273506, S = 1.9248788.
  EXPECT_NEAR(norsok_spectrum(0.05, 5.2, 8.0), 1.924878812118301, 1e-12);
}

TEST(NorsokSpectrum, Shape) {
  // At f = 0, x = 0 and S = 320 (U/10)^2 (h/10)^0.45.
  EXPECT_NEAR(norsok_spectrum(0.0, 10.0, 5.0), 80.0, 1e-12);
  EXPECT_NEAR(norsok_spectrum(0.0, 20.0, 10.0), 320.0 * std::pow(2.0, 0.45), 1e-10);
  // Decreasing in f; positive.
  double prev = norsok_spectrum(0.0, 5.2, 5.0);
  for (double f = 1e-4; f < 1.0; f *= 1.2) {
    const double s = norsok_spectrum(f, 5.2, 5.0);
    EXPECT_GT(s, 0.0);
    EXPECT_LT(s, prev) << f;
    prev = s;
  }
  // Inertial range: S ~ f^(-5/3) once x^n >> 1; at f = 1e4 Hz, x^-n ~ 1e-3, so the ratio
  // S(2f)/S(f) is 2^(-5/3) to about 0.1 %.
  EXPECT_NEAR(norsok_spectrum(2e4, 10.0, 5.0) / norsok_spectrum(1e4, 10.0, 5.0),
              std::pow(2.0, -5.0 / 3.0), 5e-3 * std::pow(2.0, -5.0 / 3.0));
}

TEST(GustField, VarianceOfOnePeriodEqualsSpectrumIntegral) {
  // 2500 s at 0.05 s with df = 0.4 / 1000 Hz: the N = 50 000 samples span exactly one period
  // 1/df, and line i makes i + 1/2 cycles in it. All cross terms and cos^2 harmonics then sum to
  // zero exactly on the grid, so the mean square is sum_i A_i^2 / 2 = line_variance() up to
  // rounding, and that is the midpoint rule for the integral of S over (0, 0.4]. The midpoint
  // rule itself loses ~1 % in the first bin, where S falls threefold (the x^0.468 cusp at f = 0);
  // 1.5 % bounds that discretisation error.
  // "Variance" here is the mean square about the process mean, 0: the sample mean of one
  // realisation is not negligible (see MeanNearZero: its standard deviation is 0.21 sigma).
  const GustSynthesis s = synthesis(2500.0, {10.0});
  const GustField g = make_field(s, 2017);
  const int n = 50000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = g(k * s.grid_dt_s, 10.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, mean_square = sum2 / n, variance = mean_square - mean * mean;
  const double integral = spectrum_integral(0.4, 10.0, 5.0);
  EXPECT_GT(integral, 0.1);  // a non-trivial gust level (sigma = 0.38 m/s at U = 5 m/s, 10 m)
  EXPECT_NEAR(mean_square / g.line_variance(10.0), 1.0, 1e-6);  // exact orthogonality
  EXPECT_NEAR(g.line_variance(10.0) / integral, 1.0, 0.015);     // midpoint vs Simpson
  EXPECT_NEAR(mean_square / integral, 1.0, 0.05);                // the 5 %
  // About the sample mean the variance is smaller by mean^2 (8.5 % for this seed); MeanNearZero
  // bounds the mean itself.
  EXPECT_LE(variance, mean_square);
  EXPECT_GT(variance / integral, 0.5);
}

TEST(GustField, VarianceAtEachSynthesisHeight) {
  const GustSynthesis s = synthesis(2500.0, {2.0, 5.2, 10.0}, 8.0);
  const GustField g = make_field(s, 5);
  for (double h : s.heights_m) {
    double sum2 = 0.0;
    for (int k = 0; k < 50000; ++k) {
      const double u = g(k * s.grid_dt_s, h);
      sum2 += u * u;
    }
    EXPECT_NEAR(sum2 / 50000 / spectrum_integral(0.4, h, 8.0), 1.0, 0.05) << h;
  }
}

TEST(GustField, MeanNearZero) {
  // Over one period the time mean of line i is -A_i sin(phase_i) / (pi (i + 1/2)) (its cycles
  // are half-integer), which is not zero: the lowest lines, where the spectrum is flattest, keep
  // the mean of one realisation at a standard deviation of
  //   sd_mean = sqrt(sum_i A_i^2 / (2 pi^2 (i + 1/2)^2)),
  // about 0.21 sigma for this spectrum (U = 5 m/s, h = 10 m). That is physics, not a defect:
  // S(0) = 80 m^2/s^2/Hz gives an integral time scale S(0) / (4 sigma^2) ~ 140 s, so 2500 s holds
  // only ~9 independent stretches. A fixed "|mean| < 0.05 sigma" would fail for most seeds.
  // We assert |mean| < 4 sd_mean for each of 3 seeds (false alarm ~6e-5 each), and that sd_mean
  // is what the spectrum predicts (so the bound is not vacuous). The ensemble test below checks
  // the zero mean across seeds more tightly.
  const GustSynthesis s = synthesis(2500.0, {10.0});
  const double df = s.f_max_hz / s.n_frequencies;
  double var_mean = 0.0;
  for (int i = 0; i < s.n_frequencies; ++i) {
    const double A2 = 2.0 * norsok_spectrum((i + 0.5) * df, 10.0, s.U_m10) * df;
    var_mean += A2 / (2.0 * kPi * kPi * (i + 0.5) * (i + 0.5));
  }
  const double sd_mean = std::sqrt(var_mean);
  const double sigma = std::sqrt(spectrum_integral(0.4, 10.0, s.U_m10));
  EXPECT_GT(sd_mean, 0.15 * sigma);
  EXPECT_LT(sd_mean, 0.25 * sigma);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const GustField g = make_field(s, seed);
    double sum = 0.0;
    for (int k = 0; k < 50000; ++k) sum += g(k * s.grid_dt_s, 10.0);
    EXPECT_LT(std::abs(sum / 50000), 4.0 * sd_mean) << "seed " << seed;
  }
}

TEST(GustField, EnsembleMeanAndVarianceOverSeeds) {
  // Over M = 4000 seeds the value at a fixed time is a sum of 1000 random-phase cosines: mean 0,
  // variance line_variance. Standard errors: sigma / sqrt(M) = 0.016 sigma for the mean and
  // sqrt(2 / M) = 2.2 % for the variance; tolerances are ~4.5 of them.
  const GustSynthesis s = synthesis(1.0, {10.0});
  const int M = 4000;
  double sum = 0.0, sum2 = 0.0;
  double line_var = 0.0;
  for (int m = 0; m < M; ++m) {
    const GustField g = make_field(s, 1000 + m);
    const double u = g(0.5, 10.0);
    sum += u;
    sum2 += u * u;
    line_var = g.line_variance(10.0);
  }
  const double mean = sum / M, var = sum2 / M - mean * mean, sigma = std::sqrt(line_var);
  EXPECT_LT(std::abs(mean), 0.07 * sigma);
  EXPECT_NEAR(var / line_var, 1.0, 0.10);
}

TEST(GustField, MatchesDirectSumOfEq39) {
  // The series at grid nodes is sum_i sqrt(2 S(f_i) df) cos(2 pi f_i t + phase_i) with
  // f_i = (i + 1/2) df and phase_i = 2 pi uniform01, one draw per line in order from the rng it
  // is given. Recomputing it term by term checks eq 39, the midpoint frequencies and the
  // inverse transform (DCT-II/DST-II of length 25 000, unpacked in place; k = 12 500 and 25 000
  // are the unpacking's seams, 50 000 the first sample of the second period, where the series
  // changes sign). The transform's rounding is ~1e-15 x log2(L) x sum |A_i| ~ 1e-13; the direct
  // sum's own cos() of phases up to 2e3 rad loses ~1e-13 per line in the argument, summed over
  // 1000 lines of amplitude <= 0.03 m/s: 1e-11 bounds both.
  const GustSynthesis s = synthesis(2500.0, {5.2});
  const GustField g = make_field(s, 77);
  auto rng = make_rng(77, 1);
  const double df = s.f_max_hz / s.n_frequencies;
  std::vector<double> phase(s.n_frequencies), amp(s.n_frequencies);
  for (int i = 0; i < s.n_frequencies; ++i) {
    phase[i] = 2.0 * kPi * leeway::core::uniform01(rng);
    amp[i] = std::sqrt(2.0 * norsok_spectrum((i + 0.5) * df, 5.2, s.U_m10) * df);
  }
  for (int k : {0, 1, 2, 255, 256, 257, 511, 1000, 12345, 12500, 12501, 24999, 25000, 25001, 37500,
                49999, 50000, 50001}) {
    const double t = k * s.grid_dt_s;
    double direct = 0.0;
    for (int i = 0; i < s.n_frequencies; ++i)
      direct += amp[i] * std::cos(2.0 * kPi * (i + 0.5) * df * t + phase[i]);
    EXPECT_NEAR(g(t, 5.2), direct, 1e-11) << "k = " << k;
  }
}

TEST(GustField, GridRefinedWhenLinesAndStepDoNotMakeAnIntegerPeriod) {
  // f_max = 0.37 Hz, 1000 lines, 0.05 s: 1 / (df dt) = 54 054.05 steps is not an integer, so
  // the synthesis samples at the next integer period, L = 54 056 (M = 27 028), and its nodes are
  // still exact line sums: between them the lookup interpolates linearly as always.
  GustSynthesis s = synthesis(300.0, {10.0});
  s.f_max_hz = 0.37;
  const GustField g = make_field(s, 5);
  auto rng = make_rng(5, 1);
  const double df = s.f_max_hz / s.n_frequencies, dt = 0.5 / (df * 27028.0);
  EXPECT_LT(dt, s.grid_dt_s);
  EXPECT_GT(dt, 0.9999 * s.grid_dt_s);
  std::vector<double> phase(s.n_frequencies);
  for (auto& p : phase) p = 2.0 * kPi * leeway::core::uniform01(rng);
  for (int k : {0, 1, 777, 5000, 6000}) {
    double direct = 0.0;
    for (int i = 0; i < s.n_frequencies; ++i)
      direct += std::sqrt(2.0 * norsok_spectrum((i + 0.5) * df, 10.0, s.U_m10) * df) *
                std::cos(2.0 * kPi * (i + 0.5) * df * (k * dt) + phase[i]);
    EXPECT_NEAR(g(k * dt, 10.0), direct, 1e-11) << "k = " << k;
  }
}

TEST(GustField, PowerSpectrumOfTheRecordFollowsEq38) {
  // The statistical check of the synthesis: the power spectral density estimated from one
  // realisation (Welch: Hann-windowed segments of 200 s, half overlapping, 39 of them over
  // 4000 s) against eq 38's S(f) at 5.2 m, U_m10 = 8 m/s, averaged over five bands of 0.02 to
  // 0.38 Hz. Each band averages B bins of 39 segments; with half overlap and a Hann window about
  // 0.5 x 39 of the segments count as independent, so the band's relative standard error is
  // 1 / sqrt(B x 19.5) (4.5 % for the narrowest, B = 8 bins). The tolerance is 4 of those plus
  // 5 % for the window's leakage where S is steepest (one bin of 0.005 Hz each side of the main
  // lobe changes S by up to 10 % at 0.02 Hz, and the lobe's side weights are 1/4).
  // 2000 lines (df = 2e-4 Hz): the record changes sign after 1 / df = 5000 s, beyond its 4000 s.
  GustSynthesis s = synthesis(4000.0, {5.2}, 8.0);
  s.n_frequencies = 2000;
  const GustField g = make_field(s, 2024);
  const double dt = s.grid_dt_s, seg_s = 200.0;
  const int seg = static_cast<int>(seg_s / dt), hop = seg / 2, n = static_cast<int>(4000.0 / dt);
  std::vector<double> x(n), w(seg);
  for (int k = 0; k < n; ++k) x[k] = g(k * dt, 5.2);
  double w2 = 0.0;
  for (int k = 0; k < seg; ++k) {
    w[k] = 0.5 - 0.5 * std::cos(2.0 * kPi * k / seg);
    w2 += w[k] * w[k];
  }
  std::vector<std::complex<double>> twiddle(seg);
  for (int k = 0; k < seg; ++k) twiddle[k] = std::polar(1.0, -2.0 * kPi * k / seg);
  const int first_bin = 4, last_bin = 76;  // 0.02 to 0.38 Hz in steps of 1 / 200 s
  std::vector<double> psd(last_bin + 1, 0.0);
  int segments = 0;
  for (int start = 0; start + seg <= n; start += hop, ++segments)
    for (int b = first_bin; b <= last_bin; ++b) {
      std::complex<double> sum = 0.0;
      for (int k = 0; k < seg; ++k) sum += w[k] * x[start + k] * twiddle[(static_cast<long>(b) * k) % seg];
      psd[b] += 2.0 * dt / w2 * std::norm(sum);  // one-sided density (m^2/s^2/Hz)
    }
  ASSERT_EQ(segments, 39);
  const int edges[] = {4, 12, 24, 40, 60, 77};
  for (int band = 0; band < 5; ++band) {
    double estimated = 0.0, expected = 0.0;
    const int bins = edges[band + 1] - edges[band];
    for (int b = edges[band]; b < edges[band + 1]; ++b) {
      estimated += psd[b] / segments;
      expected += norsok_spectrum(b / seg_s, 5.2, 8.0);
    }
    const double tolerance = 0.05 + 4.0 / std::sqrt(bins * 0.5 * segments);
    EXPECT_NEAR(estimated / expected, 1.0, tolerance)
        << "band " << edges[band] / seg_s << " to " << edges[band + 1] / seg_s << " Hz";
  }
}

TEST(GustField, SameSeedSameSeriesOtherSeedOther) {
  const GustSynthesis s = synthesis(100.0, {2.0, 10.0});
  const GustField a = make_field(s, 42), b = make_field(s, 42), c = make_field(s, 43);
  int differ = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 0.05;
    EXPECT_EQ(a(t, 2.0), b(t, 2.0));
    EXPECT_EQ(a(t, 10.0), b(t, 10.0));
    differ += a(t, 10.0) != c(t, 10.0);
  }
  EXPECT_GT(differ, 1990);
}

TEST(GustField, LinearInTimeBetweenNodesAndHeldBeyondEnds) {
  const GustSynthesis s = synthesis(50.0, {10.0});
  const GustField g = make_field(s, 9);
  for (int k = 0; k < 1000; k += 7) {
    const double t0 = k * s.grid_dt_s, t1 = (k + 1) * s.grid_dt_s;
    const double g0 = g(t0, 10.0), g1 = g(t1, 10.0);
    for (double w : {0.1, 0.25, 0.5, 0.9}) {
      // Linear interpolation; 1e-12 covers rounding of t / dt and of the weights.
      EXPECT_NEAR(g(t0 + w * s.grid_dt_s, 10.0), g0 + w * (g1 - g0), 1e-12) << t0 << " " << w;
    }
  }
  EXPECT_EQ(g(-5.0, 10.0), g(0.0, 10.0));
  const double last = g(50.0 + 2 * s.grid_dt_s, 10.0);  // past the final grid point
  EXPECT_EQ(g(1e6, 10.0), last);
}

TEST(GustField, HeightsInterpolateBetweenNodeSeries) {
  // Phases are shared by all heights, so the series at a node height of a 3-height synthesis is
  // the series of a synthesis at that height alone (the same arithmetic, so 1e-12 is ample).
  const std::vector<double> heights{2.0, 5.2, 10.0};
  const GustField g = make_field(synthesis(30.0, heights), 123);
  std::vector<GustField> single;
  for (double h : heights) single.push_back(make_field(synthesis(30.0, {h}), 123));
  for (double t = 0.0; t <= 30.0; t += 0.37) {
    for (std::size_t j = 0; j < heights.size(); ++j)
      EXPECT_NEAR(g(t, heights[j]), single[j](t, heights[j]), 1e-12) << t << " " << heights[j];
    // Halfway between 5.2 and 10 m: the average of the two series.
    EXPECT_NEAR(g(t, 7.6), 0.5 * (g(t, 5.2) + g(t, 10.0)), 1e-12);
    // Held below the lowest and above the highest height.
    EXPECT_EQ(g(t, 0.5), g(t, 2.0));
    EXPECT_EQ(g(t, 40.0), g(t, 10.0));
  }
  // A single-height field is uniform in height.
  EXPECT_EQ(single[0](3.0, 2.0), single[0](3.0, 50.0));
}

// Each height's series is synthesised the first time a lookup needs it: a boat near one height
// costs the two heights around it, the rest are never made, and the order in which heights are
// first asked for does not change a bit of any of them. Both synthesis paths: the DFT (a 300 s
// record) and the line-by-line sum (a 1 s record).
TEST(GustField, HeightsAreSynthesisedWhenFirstAskedForAndTheOrderChangesNoBit) {
  const std::vector<double> heights{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  for (const double duration : {300.0, 1.0}) {
    const GustField upward = make_field(synthesis(duration, heights), 9);
    const GustField downward = make_field(synthesis(duration, heights), 9);
    EXPECT_EQ(upward.heights_filled(), 0u);
    const double early = upward(0.7 * duration, 5.1);  // between 5 and 6 m
    EXPECT_EQ(upward.heights_filled(), 2u);
    std::vector<double> up, down;
    for (double h = 1.0; h <= 6.0; h += 0.25) up.push_back(upward(0.3 * duration, h));
    for (double h = 6.0; h >= 1.0; h -= 0.25) down.insert(down.begin(), downward(0.3 * duration, h));
    EXPECT_EQ(upward.heights_filled(), heights.size());
    EXPECT_EQ(up, down) << duration;  // bit for bit
    EXPECT_EQ(early, downward(0.7 * duration, 5.1));
  }
}

// Copies share the series made so far, and runs sampling one field from several threads at
// once see the bits a single thread sees (each height is made once, under std::call_once).
TEST(GustField, SampledFromSeveralThreadsAtOnceGivesTheSingleThreadedBits) {
  const GustSynthesis s = synthesis(200.0, {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0});
  const GustField reference = make_field(s, 4);
  const auto sample = [](const GustField& g, int offset) {
    std::vector<double> v;
    for (int i = 0; i < 4000; ++i) v.push_back(g(0.05 * i, 1.0 + 7.0 * ((i * 37 + offset) % 100) / 100.0));
    return v;
  };
  const GustField shared = make_field(s, 4);
  std::vector<std::vector<double>> seen(4);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) threads.emplace_back([&, k] { seen[k] = sample(shared, k * 13); });
  for (auto& th : threads) th.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(seen[k], sample(reference, k * 13)) << k;
  const GustField copy = shared;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
  EXPECT_EQ(copy.heights_filled(), shared.heights_filled());
  EXPECT_EQ(sample(copy, 5), sample(reference, 5));
}

TEST(GustField, NoMeanWindNoGusts) {
  const GustField g = make_field(synthesis(100.0, {2.0, 10.0}, 0.0), 1);
  for (double t = 0.0; t < 100.0; t += 1.3) EXPECT_EQ(g(t, 5.0), 0.0);
}

TEST(GustField, RejectsBadSynthesis) {
  auto rng = make_rng(1, 1);
  GustSynthesis s = synthesis(10.0, {});
  EXPECT_THROW(GustField(s, rng), InputError);  // no heights
  s = synthesis(10.0, {5.0, 5.0});
  EXPECT_THROW(GustField(s, rng), InputError);  // heights not increasing
  s = synthesis(10.0, {10.0, 5.0});
  EXPECT_THROW(GustField(s, rng), InputError);
  s = synthesis(10.0, {10.0});
  s.n_frequencies = 0;
  EXPECT_THROW(GustField(s, rng), InputError);
  s = synthesis(10.0, {10.0});
  s.grid_dt_s = 0.0;
  EXPECT_THROW(GustField(s, rng), InputError);
  s = synthesis(10.0, {10.0});
  s.f_max_hz = 0.0;
  EXPECT_THROW(GustField(s, rng), InputError);
  s = synthesis(-1.0, {10.0});
  EXPECT_THROW(GustField(s, rng), InputError);
}

}  // namespace
