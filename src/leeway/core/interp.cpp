#include "leeway/core/interp.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::core {

GridPosition locate(std::span<const double> grid, double x) {
  const std::size_t n = grid.size();
  if (!(x > grid.front())) return {0, 0.0};  // NaN lands here too: never read past the grid
  if (x >= grid.back()) return {n - 2, 1.0};
  const auto it = std::upper_bound(grid.begin(), grid.end(), x);
  const std::size_t i = static_cast<std::size_t>(it - grid.begin()) - 1;
  return {i, (x - grid[i]) / (grid[i + 1] - grid[i])};
}

Grid::Grid(std::vector<double> nodes, const char* what) : x_(std::move(nodes)) {
  if (x_.size() < 2) throw InputError(fmt::format("{}: needs at least 2 nodes", what));
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1]))
      throw InputError(fmt::format("{}: nodes must increase strictly, but node {} = {} follows {}",
                                   what, i, x_[i], x_[i - 1]));
  inv_width_.resize(x_.size() - 1);
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) inv_width_[i] = 1.0 / (x_[i + 1] - x_[i]);
  const std::size_t buckets = 4 * (x_.size() - 1);
  inv_bucket_width_ = static_cast<double>(buckets) / (x_.back() - x_.front());
  bucket_segment_.resize(buckets + 1);
  std::size_t i = 0;
  for (std::size_t k = 0; k <= buckets; ++k) {
    const double edge = x_.front() + static_cast<double>(k) / inv_bucket_width_;
    while (i + 2 < x_.size() && x_[i + 1] <= edge) ++i;
    bucket_segment_[k] = i;
  }
}

Table1D::Table1D(std::vector<double> x, std::vector<double> y, const char* what)
    : x_(std::move(x)), y_(std::move(y)) {
  if (x_.size() < 2 || x_.size() != y_.size())
    throw InputError(fmt::format("{}: needs at least 2 points and equal sizes (x {}, y {})", what,
                                 x_.size(), y_.size()));
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1]))
      throw InputError(fmt::format("{}: x must increase strictly, but x[{}] = {} follows {}", what,
                                   i, x_[i], x_[i - 1]));
}

double Table1D::operator()(double x) const {
  const auto [i, w] = locate(x_, x);
  return y_[i] + w * (y_[i + 1] - y_[i]);
}

}  // namespace leeway::core
