#include "leeway/control/sail_trim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leeway/core/angles.hpp"

namespace leeway::control {

namespace {
// The boat's sail table has no Reynolds dependence; any positive speed serves.
constexpr double kTableSpeed = 1.0, kTableViscosity = 1.0;
}  // namespace

SailTrim::SailTrim(foil::Foil sail, double lambda_sat, const SailTrimParams& params)
    : sail_(std::move(sail)), lambda_sat_(lambda_sat), p_(params) {
  // The search visits the same candidate angles of attack at every step, a = 0, step, 2 step,
  // ... as boom_angle() accumulates them, up to |awa| <= pi: their coefficients on both sides
  // are tabulated once here, with the same arithmetic, so the search reads them instead of
  // interpolating the polar ~60 times a step.
  const double ln_re = sail_.ln_reynolds(kTableSpeed, kTableViscosity);
  if (p_.search_step_rad > 0.0)
    for (double a = 0.0; a <= core::kPi + 1e-12; a += p_.search_step_rad) {
      candidates_.push_back({a, sail_.coefficients_ln(a, ln_re), sail_.coefficients_ln(-a, ln_re)});
    }
  const auto extremes = [&](std::size_t first, foil::Coefficients Candidate::*side) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Extremes e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
               std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = first; i < std::min(first + kBlock, candidates_.size()); ++i) {
      const foil::Coefficients& c = candidates_[i].*side;
      if (!std::isfinite(c.cl) || !std::isfinite(c.cd)) return Extremes{nan, nan, nan, nan};
      e = {std::min(e.cl_min, c.cl), std::max(e.cl_max, c.cl), std::min(e.cd_min, c.cd),
           std::max(e.cd_max, c.cd)};
    }
    return e;
  };
  for (std::size_t first = 0; first < candidates_.size(); first += kBlock) {
    plus_blocks_.push_back(extremes(first, &Candidate::plus));
    minus_blocks_.push_back(extremes(first, &Candidate::minus));
  }
}

double SailTrim::drive_coefficient(double alpha, double awa) const {
  const auto c = sail_.coefficients(alpha, kTableSpeed, kTableViscosity);
  return c.cl * std::sin(awa) - c.cd * std::cos(awa);
}

double SailTrim::boom_angle(const boat::Observation& obs) const {
  const double awa = obs.apparent_wind_angle_rad;
  const double side = boat::leeward_boom_sign(obs);
  // Boom angle lambda and angle of attack alpha are related by lambda = awa - alpha (eq 28 with
  // beta_ws = awa + pi); alpha runs from 0 to |awa| (boom on the centreline) on the wind's side,
  // and the boom may not pass its limit.
  const double max_alpha = std::abs(awa);
  // The candidates a <= |awa| are a prefix of the table (its angles increase): its length n is
  // near a_end / step, and found exactly by walking from there (NaN gives none).
  const double a_end = max_alpha + 1e-12;
  const std::size_t size = candidates_.size();
  const double guess = a_end / p_.search_step_rad;
  std::size_t n = guess > 0.0 ? static_cast<std::size_t>(std::min(guess, static_cast<double>(size))) : 0;
  while (n < size && candidates_[n].a <= a_end) ++n;
  while (n > 0 && !(candidates_[n - 1].a <= a_end)) --n;
  // The drive C_L sin(awa) - C_D cos(awa) of drive_coefficient(), from the tabulated polar.
  const double sin_awa = std::sin(awa), cos_awa = std::cos(awa);
  const std::vector<Extremes>& blocks = side < 0.0 ? minus_blocks_ : plus_blocks_;
  const foil::Coefficients Candidate::*coefficients = side < 0.0 ? &Candidate::minus : &Candidate::plus;
  // The most any member of a block can drive: rounding is monotone, so this bound computed in
  // floating point is >= each member's drive computed in floating point (NaN when unknown).
  const double Extremes::*cl = sin_awa >= 0.0 ? &Extremes::cl_max : &Extremes::cl_min;
  const double Extremes::*cd = cos_awa >= 0.0 ? &Extremes::cd_min : &Extremes::cd_max;
  const auto bound = [&](std::size_t b) { return blocks[b].*cl * sin_awa - blocks[b].*cd * cos_awa; };
  // The answer is the first candidate of the greatest drive (index order, as a plain scan
  // keeps the first of equals): best_i orders equal drives, and starts at 0 so that nothing
  // equal to the initial -1e300 ever replaces it.
  double best_alpha = 0.0, best_drive = -1e300;
  std::size_t best_i = 0;
  const auto scan = [&](std::size_t b) {
    for (std::size_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      const Candidate& k = candidates_[i];
      const double alpha = side * k.a;
      if (std::abs(awa - alpha) > lambda_sat_) continue;
      const foil::Coefficients& c = k.*coefficients;
      const double drive = c.cl * sin_awa - c.cd * cos_awa;
      if (drive > best_drive || (drive == best_drive && i < best_i)) {
        best_drive = drive;
        best_alpha = alpha;
        best_i = i;
      }
    }
  };
  // The block of the highest bound first, for a good best_drive; then every other block in
  // order, unless its bound cannot beat best_drive, or only ties it and every member comes after
  // best_i. A NaN bound fails both tests: that block is scanned.
  const std::size_t blocks_n = (n + kBlock - 1) / kBlock;
  std::size_t top = 0;
  double top_bound = -std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < blocks_n; ++b)
    if (const double u = bound(b); u > top_bound) top_bound = u, top = b;
  if (blocks_n > 0) scan(top);
  for (std::size_t b = 0; b < blocks_n; ++b) {
    if (b == top) continue;
    const double u = bound(b);
    if (u < best_drive || (u == best_drive && b * kBlock > best_i)) continue;
    scan(b);
  }
  double boom = std::abs(awa - best_alpha);
  const double excess = std::abs(obs.roll_rad) - p_.heel_limit_rad;
  if (excess > 0.0) boom += p_.ease_gain * excess;  // ease the sheet: less angle of attack
  boom = std::min({boom, max_alpha, lambda_sat_});
  return side * boom;
}

}  // namespace leeway::control
