#include "leeway/foil/friction.hpp"

#include <algorithm>
#include <cmath>

namespace leeway::foil {

double ittc_friction_log10(double log10_reynolds) {
  const double d = std::max(log10_reynolds, std::log10(kMinFrictionReynolds)) - 2.0;
  return 0.075 / (d * d);  // paper 1, eq 16
}

double ittc_friction(double reynolds) {
  return ittc_friction_log10(std::log10(std::max(reynolds, kMinFrictionReynolds)));
}

}  // namespace leeway::foil
