#pragma once
// Skin friction: the ITTC 1957 model-ship correlation line (paper 1, eq 16).

#include <algorithm>
#include <cmath>

namespace leeway::foil {

inline constexpr double kSeaWaterKinematicViscosity = 1.19e-6;  // at 15 deg C (m^2/s)

// The ITTC line is meant for turbulent flow; below this Reynolds number C_F is held at its value
// here, which also keeps it away from its pole at Rn = 100.
inline constexpr double kMinFrictionReynolds = 1.0e5;

// C_F(Rn) = 0.075 / (log10(Rn) - 2)^2, with Rn clamped below at kMinFrictionReynolds (-).
double ittc_friction(double reynolds);
// The same from ln(Rn), for callers that already have it.
inline double ittc_friction_ln(double ln_reynolds) {
  constexpr double kLn10 = 2.302585092994045684;
  const double d = std::max(ln_reynolds, std::log(kMinFrictionReynolds)) / kLn10 - 2.0;
  return 0.075 / (d * d);  // paper 1, eq 16
}

}  // namespace leeway::foil
