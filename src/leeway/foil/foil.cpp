#include "leeway/foil/foil.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "leeway/core/error.hpp"
#include "leeway/foil/friction.hpp"

namespace leeway::foil {

double FoilGeometry::chord() const {
  return std::isfinite(aspect_ratio) ? std::sqrt(area / aspect_ratio) : 0.0;
}

Foil::Foil(FoilTable table, FoilGeometry geometry)
    : table_(std::move(table)), geometry_(geometry) {
  const FoilGeometry& g = geometry_;
  if (!(g.area >= 0.0) || !(g.aspect_ratio > 0.0) || !(g.table_aspect_ratio > 0.0))
    throw core::InputError(fmt::format(
        "{}: a foil needs area >= 0 and aspect ratios > 0 (area {}, Asp {}, Asp_0 {})",
        table_.source(), g.area, g.aspect_ratio, g.table_aspect_ratio));
  chord_ = g.chord();
  // Eq 23 (Wagner): 2/inf = 0 covers 2-D section data and foils used as tabulated.
  lift_scale_ = (1.0 + 2.0 / g.table_aspect_ratio) / (1.0 + 2.0 / g.aspect_ratio);
  friction_scale_ = g.viscous_drag ? 2.0 * (1.0 + 2.0 * g.thickness_ratio) : 0.0;
  needs_reynolds_ = g.viscous_drag || table_.reynolds_numbers().size() > 1;
}

}  // namespace leeway::foil
