#pragma once
// Paper 2's adaptive sail law (section 3.2, eqs 12-17): sheet in toward the optimal angle to
// speed up, ease toward the luffing limit to slow down, at a rate proportional to the error in
// acceleration. Model-free: it uses only the observation.

#include <numbers>
#include "leeway/boat/observation.hpp"

namespace leeway::control {

struct SailAdaptiveParams {
  double k_s = 5.0;                   // gain of eq 13 (rad per m/s^2 per s)
  double eps_delta_s_rad = std::numbers::pi / 36;  // eps_delta_s of eq 16, pi/36 (rad)
  double sail_max_rad = std::numbers::pi / 2; // delta_s,max, pi/2 (rad)
};

// psi_aw of paper 2: the direction the apparent wind blows TOWARD, off the bow (rad).
double apparent_wind_toward(const boat::Observation& obs);
// psi_tw of paper 2: the direction the true wind blows TOWARD, clockwise from north (rad).
double true_wind_toward(const boat::Observation& obs);

// The side the boom goes to: -sign(psi_aw) of eq 12, with the boom to port (+1) when the
// apparent wind blows exactly along the boat.
double boom_side(double psi_aw);

// delta_s,M of eq 12: min(|pi - |psi_aw||, delta_s,max), the widest the sail can be let out.
double sail_limit(double psi_aw, const SailAdaptiveParams& p);

// delta_s^opt of eq 15 for desired orientation theta_bar (rad).
double optimal_sail(double psi_tw, double theta_bar);

// delta_s^lim of eq 16: max(delta_s,M - eps_delta_s, 0).
double sail_limit_with_margin(double psi_aw, const SailAdaptiveParams& p);

// Eqs 13-17: the sail angle for desired acceleration vdot_star (m/s^2), given the boat's
// present acceleration, sail angle and apparent wind in `obs`, over control period dt (s).
// The result stays within eq 12's range.
double adaptive_sail(const boat::Observation& obs, double vdot_star, double theta_bar, double dt,
                     const SailAdaptiveParams& p);

}  // namespace leeway::control
