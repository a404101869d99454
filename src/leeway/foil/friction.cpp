#include "leeway/foil/friction.hpp"

#include <algorithm>
#include <cmath>

namespace leeway::foil {

double ittc_friction(double reynolds) {
  return ittc_friction_ln(std::log(std::max(reynolds, kMinFrictionReynolds)));
}

}  // namespace leeway::foil
