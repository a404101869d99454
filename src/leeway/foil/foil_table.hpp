#pragma once
// Section lift and drag coefficients against angle of attack, at one or more Reynolds numbers.
// Symmetric foils are tabulated on [0, 180] deg and extended by cl(-a) = -cl(a), cd(-a) = cd(a);
// other tables must cover [-180, 180] deg.
//
// When every Reynolds block has the same angles and they all lie on one uniform lattice (whole
// degrees, say), the table is re-sampled at every lattice point: the piecewise-linear function
// is the same (to rounding), and a lookup finds its segment with one multiply, without a search
// and without waiting for the Reynolds one.

#include <algorithm>
#include <cstddef>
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
  // From an embedded data file or, when no embedded file has that name, the CSV file on disk.
  static FoilTable from_data_file(const std::string& path);

  // Coefficients at angle of attack alpha (rad, any value: wrapped to [-pi, pi)) and Reynolds
  // number Re (clamped to the tabulated range, interpolated linearly in log10 Re).
  Coefficients at(double alpha_rad, double reynolds) const;
  // The same from ln(Re), for callers that already have it.
  Coefficients at_ln(double alpha_rad, double ln_reynolds) const;

  bool symmetric() const { return symmetric_; }
  // Looked up on the lattice of its angles (see above) rather than by a search.
  bool on_lattice() const { return !lattice_.values.empty(); }
  const std::vector<double>& reynolds_numbers() const { return reynolds_; }
  const std::string& source() const { return source_; }

 private:
  struct Section {
    core::Grid alpha_rad;
    std::vector<double> cl, cd;
  };
  static Coefficients section_at(const Section& s, std::size_t i, double w);
  // The lookups of at_ln once the angle is wrapped (and folded to [0, pi] when symmetric).
  Coefficients on_lattice_at(double a, double ln_reynolds) const;
  Coefficients searched_at(double a, double ln_reynolds) const;
  // The shared angles re-sampled on their lattice; empty when they are not on one.
  struct Lattice {
    double start_rad = 0.0;     // first angle: 0 (symmetric) or -pi
    double inv_step = 0.0;      // 1 / lattice step (1/rad)
    std::size_t points = 0;     // lattice points per block
    std::vector<Coefficients> values;  // values[block * points + m]
  };
  static Lattice make_lattice(const std::vector<double>& alpha_deg, const std::vector<Section>& s);
  // a + w (b - a): every interpolation of the table, in angle and in Reynolds number.
  static Coefficients blend(const Coefficients& a, const Coefficients& b, double w);

  std::string source_;
  bool symmetric_ = true;
  std::vector<double> reynolds_;      // increasing; a single entry for Re-independent tables
  core::Grid ln_reynolds_;            // ln of the above (when more than one)
  std::vector<Section> sections_;     // one per Reynolds number
  bool shared_alpha_ = false;         // every section has the same angles: locate once
  Lattice lattice_;
};

// Inline: the integrator calls these for every foil at every stage.
inline Coefficients FoilTable::blend(const Coefficients& a, const Coefficients& b, double w) {
  return {a.cl + w * (b.cl - a.cl), a.cd + w * (b.cd - a.cd)};
}

inline Coefficients FoilTable::on_lattice_at(double a, double ln_reynolds) const {
  const std::size_t n = lattice_.points;
  // NaN fails the first test and lands at 0, so the conversion below only sees [0, n - 1].
  const double t = (a - lattice_.start_rad) * lattice_.inv_step;
  const double tc = t > 0.0 ? std::min(t, static_cast<double>(n - 1)) : 0.0;
  const auto m = std::min(static_cast<std::size_t>(static_cast<std::ptrdiff_t>(tc)), n - 2);
  const double w = tc - static_cast<double>(m);
  const Coefficients* v = &lattice_.values[m];
  if (sections_.size() == 1) return blend(v[0], v[1], w);
  const auto [b, wr] = ln_reynolds_.locate(ln_reynolds);
  const Coefficients* v0 = v + b * n;
  const Coefficients* v1 = v0 + n;
  return blend(blend(v0[0], v0[1], w), blend(v1[0], v1[1], w), wr);
}

inline Coefficients FoilTable::at_ln(double alpha_rad, double ln_reynolds) const {
  double a = core::wrap_pi(alpha_rad);
  double lift_sign = 1.0;
  if (symmetric_ && a < 0.0) {
    a = -a;
    lift_sign = -1.0;
  }
  Coefficients c = on_lattice() ? on_lattice_at(a, ln_reynolds) : searched_at(a, ln_reynolds);
  c.cl *= lift_sign;
  return c;
}

}  // namespace leeway::foil
