#pragma once
// Section lift and drag coefficients against angle of attack, at one or more Reynolds numbers.
// Symmetric foils are tabulated on [0, 180] deg and extended by cl(-a) = -cl(a), cd(-a) = cd(a);
// other tables must cover [-180, 180] deg.

#include <string>
#include <string_view>
#include <vector>

#include "leeway/core/angles.hpp"
#include "leeway/core/csv_table.hpp"
#include "leeway/core/interp.hpp"

namespace leeway::foil {

struct Coefficients {
  double cl;  // lift coefficient (-)
  double cd;  // drag coefficient (-)
};

class FoilTable {
 public:
  FoilTable() = default;
  // From a CSV with columns alpha_deg, cl, cd and optionally Re (long format: one block of rows
  // per Reynolds number, increasing). Throws InputError naming the file and what is wrong.
  static FoilTable from_csv(const core::CsvTable& csv);
  // From an embedded data file, e.g. "data/foils/naca0015_sheldahl_klimas.csv".
  static FoilTable from_embedded(std::string_view path);

  // Coefficients at angle of attack alpha (rad, any value: wrapped to [-pi, pi)) and Reynolds
  // number Re (clamped to the tabulated range, interpolated linearly in log10 Re).
  Coefficients at(double alpha_rad, double reynolds) const;
  // The same from ln(Re), for callers that already have it.
  Coefficients at_ln(double alpha_rad, double ln_reynolds) const;

  bool symmetric() const { return symmetric_; }
  const std::vector<double>& reynolds_numbers() const { return reynolds_; }
  const std::string& source() const { return source_; }

 private:
  struct Section {
    core::Grid alpha_rad;
    std::vector<double> cl, cd;
  };
  static Coefficients section_at(const Section& s, std::size_t i, double w);

  std::string source_;
  bool symmetric_ = true;
  std::vector<double> reynolds_;      // increasing; a single entry for Re-independent tables
  core::Grid ln_reynolds_;            // ln of the above (when more than one)
  std::vector<Section> sections_;     // one per Reynolds number
  bool shared_alpha_ = false;         // every section has the same angles: locate once
};

// Inline: the integrator calls these for every foil at every stage.
inline Coefficients FoilTable::section_at(const Section& s, std::size_t i, double w) {
  return {s.cl[i] + w * (s.cl[i + 1] - s.cl[i]), s.cd[i] + w * (s.cd[i + 1] - s.cd[i])};
}

inline Coefficients FoilTable::at_ln(double alpha_rad, double ln_reynolds) const {
  double a = core::wrap_pi(alpha_rad);
  double lift_sign = 1.0;
  if (symmetric_ && a < 0.0) {
    a = -a;
    lift_sign = -1.0;
  }
  const auto at_section = [&](std::size_t b) {
    const Section& s = sections_[b];
    const auto [i, w] = s.alpha_rad.locate(a);
    return section_at(s, i, w);
  };
  Coefficients c;
  if (sections_.size() == 1) {
    c = at_section(0);
  } else {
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
    c = {c0.cl + w * (c1.cl - c0.cl), c0.cd + w * (c1.cd - c0.cd)};
  }
  c.cl *= lift_sign;
  return c;
}

}  // namespace leeway::foil
