#pragma once
// Mean wind speed against height: the logarithmic profile of paper 1, eq 40.

namespace leeway::env {

inline constexpr double kSurfaceDragCoefficient = 0.0026;  // k of paper 1, eq 40 (-)

// Roughness length z0 = 10 exp(-2 / (5 sqrt k)) (m), chosen so that U_m(10 m) = U_m10 exactly.
double roughness_length(double k = kSurfaceDragCoefficient);

// U_m(z) = U_m10 (5/2) sqrt(k) ln(h / z0) for height h above the sea (m); zero at and below z0.
double mean_wind_speed(double U_m10, double height_m, double k = kSurfaceDragCoefficient);

}  // namespace leeway::env
