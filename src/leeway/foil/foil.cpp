#include "leeway/foil/foil.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/foil/friction.hpp"

namespace leeway::foil {

double FoilGeometry::chord() const {
  return std::isfinite(aspect_ratio) ? std::sqrt(area / aspect_ratio) : 0.0;
}

Coefficients Foil::coefficients(double alpha_rad, double speed_mps,
                                double kinematic_viscosity) const {
  const FoilGeometry& g = geometry;
  const double log10_re = std::log10(std::max(speed_mps * g.chord() / kinematic_viscosity, 1.0));
  Coefficients c = table.at_log10(alpha_rad, log10_re);
  // Eq 23 (Wagner): 2/inf = 0 covers 2-D section data and foils used as tabulated.
  c.cl *= (1.0 + 2.0 / g.table_aspect_ratio) / (1.0 + 2.0 / g.aspect_ratio);
  if (g.viscous_drag) c.cd += 2.0 * (1.0 + 2.0 * g.thickness_ratio) * ittc_friction_log10(log10_re);  // eq 24
  return c;
}

}  // namespace leeway::foil
