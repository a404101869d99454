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

  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (t.reynolds_.empty() || re[i] != t.reynolds_.back()) {
      if (!t.reynolds_.empty() && !(re[i] > t.reynolds_.back()))
        throw core::InputError(fmt::format("{}: Reynolds blocks must increase ({} after {})",
                                           csv.source, re[i], t.reynolds_.back()));
      t.reynolds_.push_back(re[i]);
      t.sections_.emplace_back();
    }
    auto& s = t.sections_.back();
    const double a = core::deg2rad(alpha[i]);
    if (!s.alpha_rad.empty() && !(a > s.alpha_rad.back()))
      throw core::InputError(fmt::format("{}: alpha_deg must increase within a block ({} at Re {})",
                                         csv.source, alpha[i], re[i]));
    s.alpha_rad.push_back(a);
    s.cl.push_back(cl[i]);
    s.cd.push_back(cd[i]);
  }
  if (t.sections_.empty()) throw core::InputError(csv.source + ": no rows");
  const double first = t.sections_.front().alpha_rad.front();
  t.symmetric_ = std::abs(first) < kAngleTolerance;
  const double lo = t.symmetric_ ? 0.0 : -core::kPi;
  for (std::size_t b = 0; b < t.sections_.size(); ++b) {
    const auto& s = t.sections_[b];
    if (s.alpha_rad.size() < 2 || std::abs(s.alpha_rad.front() - lo) > kAngleTolerance ||
        std::abs(s.alpha_rad.back() - core::kPi) > kAngleTolerance)
      throw core::InputError(fmt::format(
          "{}: block at Re {} must cover alpha_deg from {} to 180 (it covers {} to {})",
          csv.source, t.reynolds_[b], t.symmetric_ ? 0 : -180, core::rad2deg(s.alpha_rad.front()),
          core::rad2deg(s.alpha_rad.back())));
    if (t.symmetric_ && (std::abs(s.cl.front()) > 1e-12 || std::abs(s.cl.back()) > 1e-12))
      throw core::InputError(fmt::format(
          "{}: a symmetric foil needs cl = 0 at 0 and 180 deg (Re {}: {} and {})", csv.source,
          t.reynolds_[b], s.cl.front(), s.cl.back()));
  }
  for (double r : t.reynolds_) t.log_reynolds_.push_back(std::log10(std::max(r, 1.0)));
  return t;
}

FoilTable FoilTable::from_embedded(std::string_view path) {
  return from_csv(core::parse_csv(core::embedded_file(path), std::string(path)));
}

Coefficients FoilTable::section_at(const Section& s, double alpha_rad) const {
  const auto [i, w] = core::locate(s.alpha_rad, alpha_rad);
  return {s.cl[i] + w * (s.cl[i + 1] - s.cl[i]), s.cd[i] + w * (s.cd[i + 1] - s.cd[i])};
}

Coefficients FoilTable::at(double alpha_rad, double reynolds) const {
  double a = core::wrap_pi(alpha_rad);
  double lift_sign = 1.0;
  if (symmetric_ && a < 0.0) {
    a = -a;
    lift_sign = -1.0;
  }
  Coefficients c;
  if (sections_.size() == 1) {
    c = section_at(sections_.front(), a);
  } else {
    const auto [b, w] = core::locate(log_reynolds_, std::log10(std::max(reynolds, 1.0)));
    const Coefficients c0 = section_at(sections_[b], a);
    const Coefficients c1 = section_at(sections_[b + 1], a);
    c = {c0.cl + w * (c1.cl - c0.cl), c0.cd + w * (c1.cd - c0.cd)};
  }
  c.cl *= lift_sign;
  return c;
}

}  // namespace leeway::foil
