#pragma once
// Section lift and drag coefficients against angle of attack, at one or more Reynolds numbers.
// Symmetric foils are tabulated on [0, 180] deg and extended by cl(-a) = -cl(a), cd(-a) = cd(a);
// other tables must cover [-180, 180] deg.

#include <string>
#include <string_view>
#include <vector>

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
  // The same from log10(Re), for callers that already have it.
  Coefficients at_log10(double alpha_rad, double log10_reynolds) const;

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
  core::Grid log_reynolds_;           // log10 of the above (when more than one)
  std::vector<Section> sections_;     // one per Reynolds number
  bool shared_alpha_ = false;         // every section has the same angles: locate once
};

}  // namespace leeway::foil
