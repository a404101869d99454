#include "leeway/foil/friction.hpp"

#include <algorithm>
#include <cmath>

namespace leeway::foil {

double ittc_friction(double reynolds) {
  return ittc_friction_log10(std::log10(std::max(reynolds, kMinFrictionReynolds)));
}

}  // namespace leeway::foil
