#include "leeway/foil/foil_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/interp.hpp"

namespace leeway::foil {

namespace {
constexpr double kAngleTolerance = 1e-9;  // (rad)
// Lift and drag coefficients beyond this are no foil's: a flat plate peaks near 2, a sail near 2.5.
constexpr double kMaxCoefficient = 5.0;
constexpr double kLatticeTolerance = 1e-12;  // how far an angle may sit off the lattice (in steps)
constexpr std::size_t kMaxLatticePoints = 3601;  // 0.1 deg over the full circle
}  // namespace

FoilTable::Lattice FoilTable::make_lattice(const std::vector<double>& alpha_deg,
                                           const std::vector<Section>& sections) {
  // The lattice step is the smallest spacing (taken from the whole span, below); every angle
  // must be a whole number of steps from the first.
  double min_spacing = alpha_deg[1] - alpha_deg[0];
  for (std::size_t i = 2; i < alpha_deg.size(); ++i)
    min_spacing = std::min(min_spacing, alpha_deg[i] - alpha_deg[i - 1]);
  // The step from the whole span, so that rounding in one spacing does not drift the lattice
  // away from the nodes across the table.
  const double span = alpha_deg.back() - alpha_deg.front();
  const double intervals = std::round(span / min_spacing);
  if (!(intervals >= 1.0 && intervals < static_cast<double>(kMaxLatticePoints))) return {};
  const double step = span / intervals;
  std::vector<std::size_t> node_point;
  for (double a : alpha_deg) {
    const double k = (a - alpha_deg.front()) / step;
    if (!(std::abs(k - std::round(k)) <= kLatticeTolerance)) return {};  // NaN fails too
    node_point.push_back(static_cast<std::size_t>(std::round(k)));
  }
  Lattice l;
  l.start_rad = core::deg2rad(alpha_deg.front());
  l.inv_step = 1.0 / core::deg2rad(step);
  l.points = node_point.back() + 1;
  l.values.reserve(sections.size() * l.points);
  for (const Section& s : sections) {
    for (std::size_t i = 0; i + 1 < node_point.size(); ++i) {
      // Exactly the node's value at the node, the segment's line between.
      const std::size_t k0 = node_point[i], k1 = node_point[i + 1];
      for (std::size_t k = k0; k < k1; ++k) {
        l.values.push_back(section_at(s, i, static_cast<double>(k - k0) / static_cast<double>(k1 - k0)));
      }
    }
    l.values.push_back({s.cl.back(), s.cd.back()});
  }
  return l;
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
  std::vector<double> first_block_deg;
  // Each value within what a foil table can mean, with its file and line when not.
  const auto check_range = [&](std::size_t i, const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw core::InputError(fmt::format("{}: {} = {} is outside [{}, {}]", csv.where(i), name, v, lo, hi));
  };
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    check_range(i, "alpha_deg", alpha[i], -180.0, 180.0);
    check_range(i, "cl", cl[i], -kMaxCoefficient, kMaxCoefficient);
    check_range(i, "cd", cd[i], 0.0, kMaxCoefficient);
    if (has_re) check_range(i, "Re", re[i], 1.0, 1e10);
    if (t.reynolds_.empty() || re[i] != t.reynolds_.back()) {
      if (!t.reynolds_.empty() && !(re[i] > t.reynolds_.back()))
        throw core::InputError(fmt::format("{}: Reynolds blocks must increase ({} after {})",
                                           csv.where(i), re[i], t.reynolds_.back()));
      t.reynolds_.push_back(re[i]);
      t.sections_.emplace_back();
      block_alpha.emplace_back();
    }
    auto& s = t.sections_.back();
    auto& a_block = block_alpha.back();
    const double a = core::deg2rad(alpha[i]);
    if (!a_block.empty() && !(a > a_block.back()))
      throw core::InputError(fmt::format("{}: alpha_deg must increase within a block ({} at Re {})",
                                         csv.where(i), alpha[i], re[i]));
    a_block.push_back(a);
    if (t.sections_.size() == 1) first_block_deg.push_back(alpha[i]);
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
  if (t.shared_alpha_) t.lattice_ = make_lattice(first_block_deg, t.sections_);
  return t;
}

FoilTable FoilTable::from_embedded(std::string_view path) {
  return from_csv(core::parse_csv(core::embedded_file(path), std::string(path)));
}

FoilTable FoilTable::from_data_file(const std::string& path) {
  // An embedded table cannot change while the process lives: it is parsed once and copied out
  // after (a copy is a few kilobytes; the parse, 7 million instructions for the three tables of
  // the 4-DOF boat, repeated at every load of a scenario, was most of a sweep's cost per run
  // besides the run itself). A file on disk is read afresh each time: it may have been edited.
  if (!core::is_embedded(path)) return from_csv(core::parse_csv(core::read_data_file(path), path));
  static std::mutex mutex;  // sweeps load scenarios on several threads
  static std::map<std::string, FoilTable, std::less<>> parsed;
  {
    const std::lock_guard<std::mutex> hold(mutex);
    if (const auto it = parsed.find(path); it != parsed.end()) return it->second;
  }
  FoilTable t = from_embedded(path);  // outside the lock; a table that does not parse is not kept
  const std::lock_guard<std::mutex> hold(mutex);
  return parsed.emplace(path, std::move(t)).first->second;
}

Coefficients FoilTable::section_at(const Section& s, std::size_t i, double w) {
  return blend({s.cl[i], s.cd[i]}, {s.cl[i + 1], s.cd[i + 1]}, w);
}

Coefficients FoilTable::searched_at(double a, double ln_reynolds) const {
  const auto at_section = [&](std::size_t b) {
    const Section& s = sections_[b];
    const auto [i, w] = s.alpha_rad.locate(a);
    return section_at(s, i, w);
  };
  if (sections_.size() == 1) return at_section(0);
  const auto [b, w] = ln_reynolds_.locate(ln_reynolds);
  Coefficients c0, c1;
  if (shared_alpha_) {
    const auto [i, wa] = sections_[b].alpha_rad.locate(a);
    c0 = section_at(sections_[b], i, wa);
    c1 = section_at(sections_[b + 1], i, wa);
  } else {
    c0 = at_section(b);
    c1 = at_section(b + 1);
  }
  return blend(c0, c1, w);
}

Coefficients FoilTable::at(double alpha_rad, double reynolds) const {
  return at_ln(alpha_rad, std::log(std::max(reynolds, 1.0)));
}

}  // namespace leeway::foil
