#include "leeway/foil/friction.hpp"

#include <algorithm>
#include <cmath>

namespace leeway::foil {

double ittc_friction(double reynolds) {
  const double d = std::log10(std::max(reynolds, kMinFrictionReynolds)) - 2.0;
  return 0.075 / (d * d);  // paper 1, eq 16
}

}  // namespace leeway::foil
