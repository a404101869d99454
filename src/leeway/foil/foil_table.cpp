#include "leeway/foil/foil_table.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/interp.hpp"

namespace leeway::foil {

namespace {
constexpr double kAngleTolerance = 1e-9;  // (rad)
}

FoilTable FoilTable::from_csv(const core::CsvTable& csv) {
  FoilTable t;
  t.source_ = csv.source;
  const auto& alpha = csv.column("alpha_deg");
  const auto& cl = csv.column("cl");
  const auto& cd = csv.column("cd");
  const bool has_re = std::find(csv.names.begin(), csv.names.end(), "Re") != csv.names.end();
  const std::vector<double> no_re(alpha.size(), 0.0);
  const auto& re = has_re ? csv.column("Re") : no_re;

  std::vector<std::vector<double>> block_alpha;
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (t.reynolds_.empty() || re[i] != t.reynolds_.back()) {
      if (!t.reynolds_.empty() && !(re[i] > t.reynolds_.back()))
        throw core::InputError(fmt::format("{}: Reynolds blocks must increase ({} after {})",
                                           csv.source, re[i], t.reynolds_.back()));
      t.reynolds_.push_back(re[i]);
      t.sections_.emplace_back();
      block_alpha.emplace_back();
    }
    auto& s = t.sections_.back();
    auto& a_block = block_alpha.back();
    const double a = core::deg2rad(alpha[i]);
    if (!a_block.empty() && !(a > a_block.back()))
      throw core::InputError(fmt::format("{}: alpha_deg must increase within a block ({} at Re {})",
                                         csv.source, alpha[i], re[i]));
    a_block.push_back(a);
    s.cl.push_back(cl[i]);
    s.cd.push_back(cd[i]);
  }
  if (t.sections_.empty()) throw core::InputError(csv.source + ": no rows");
  t.symmetric_ = std::abs(block_alpha.front().front()) < kAngleTolerance;
  const double lo = t.symmetric_ ? 0.0 : -core::kPi;
  for (std::size_t b = 0; b < t.sections_.size(); ++b) {
    auto& s = t.sections_[b];
    const auto& a_block = block_alpha[b];
    if (a_block.size() < 2 || std::abs(a_block.front() - lo) > kAngleTolerance ||
        std::abs(a_block.back() - core::kPi) > kAngleTolerance)
      throw core::InputError(fmt::format(
          "{}: block at Re {} must cover alpha_deg from {} to 180 (it covers {} to {})",
          csv.source, t.reynolds_[b], t.symmetric_ ? 0 : -180, core::rad2deg(a_block.front()),
          core::rad2deg(a_block.back())));
    s.alpha_rad = core::Grid(a_block, "foil table alpha_deg");
    if (!t.symmetric_ && (std::abs(s.cl.front() - s.cl.back()) > 1e-12 ||
                          std::abs(s.cd.front() - s.cd.back()) > 1e-12))
      throw core::InputError(fmt::format(
          "{}: -180 and +180 deg are the same angle, but at Re {} cl is {} and {}, cd {} and {}",
          csv.source, t.reynolds_[b], s.cl.front(), s.cl.back(), s.cd.front(), s.cd.back()));
    if (t.symmetric_ && (std::abs(s.cl.front()) > 1e-12 || std::abs(s.cl.back()) > 1e-12))
      throw core::InputError(fmt::format(
          "{}: a symmetric foil needs cl = 0 at 0 and 180 deg (Re {}: {} and {})", csv.source,
          t.reynolds_[b], s.cl.front(), s.cl.back()));
  }
  if (t.reynolds_.size() > 1) {
    std::vector<double> ln_re;
    for (double r : t.reynolds_) ln_re.push_back(std::log(std::max(r, 1.0)));
    t.ln_reynolds_ = core::Grid(ln_re, "foil table Re");
  }
  t.shared_alpha_ = std::all_of(t.sections_.begin(), t.sections_.end(), [&](const Section& s) {
    return s.alpha_rad == t.sections_.front().alpha_rad;
  });
  return t;
}

FoilTable FoilTable::from_embedded(std::string_view path) {
  return from_csv(core::parse_csv(core::embedded_file(path), std::string(path)));
}

Coefficients FoilTable::at(double alpha_rad, double reynolds) const {
  return at_ln(alpha_rad, std::log(std::max(reynolds, 1.0)));
}

}  // namespace leeway::foil
