#pragma once
// Piecewise-linear interpolation on a sorted grid: contiguous storage, no allocation per call.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

namespace leeway::core {

// Where x falls on a strictly increasing grid: the left node and the weight of the right one,
// clamped to the ends (weight 0 at the first node, 1 at the last).
struct GridPosition {
  std::size_t index;  // left node, in [0, n - 2]
  double weight;      // in [0, 1]
};
GridPosition locate(std::span<const double> grid, double x);

// A strictly increasing grid that locates x in constant time: the range is cut into equal
// buckets that remember their first segment, so a lookup is one multiply and a short scan.
class Grid {
 public:
  Grid() = default;
  // Throws InputError (naming `what`) unless there are >= 2 strictly increasing nodes.
  Grid(std::vector<double> nodes, const char* what = "grid");
  GridPosition locate(double x) const;
  const std::vector<double>& nodes() const { return x_; }
  bool operator==(const Grid& other) const { return x_ == other.x_; }

 private:
  std::vector<double> x_;
  std::vector<double> inv_width_;  // 1 / (x[i+1] - x[i]): a multiply per lookup, not a divide
  double inv_bucket_width_ = 0.0;
  std::vector<std::size_t> bucket_segment_;  // segment holding each bucket's left edge
};

// Inline: the integrator calls it several times per stage.
inline GridPosition Grid::locate(double x) const {
  const std::size_t n = x_.size();
  if (!(x > x_.front())) return {0, 0.0};
  if (x >= x_.back()) return {n - 2, 1.0};
  // x is inside the grid here, so the bucket index is non-negative; a signed conversion is one
  // instruction, an unsigned one a branch.
  const auto k = static_cast<std::size_t>(static_cast<std::ptrdiff_t>((x - x_.front()) * inv_bucket_width_));
  // x < x_.back(), so k <= the bucket count, the last entry of bucket_segment_.
  std::size_t i = bucket_segment_[k];
  // Bucket edges and the bucket index round differently: the scan may need to go either way.
  while (i > 0 && x < x_[i]) --i;
  while (i + 2 < n && x >= x_[i + 1]) ++i;
  return {i, std::min((x - x_[i]) * inv_width_[i], 1.0)};
}

// y(x) on a strictly increasing grid, held constant beyond the ends.
class Table1D {
 public:
  Table1D() = default;
  // Throws InputError (naming `what`) unless x is strictly increasing and sizes match (>= 2).
  Table1D(std::vector<double> x, std::vector<double> y, const char* what = "table");
  double operator()(double x) const;
  std::span<const double> x() const { return x_; }
  std::span<const double> y() const { return y_; }

 private:
  std::vector<double> x_;
  std::vector<double> y_;
};

}  // namespace leeway::core
