#include "leeway/control/position_keeping.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::control {

using core::kPi;

const char* to_string(PositionBranch b) {
  switch (b) {
    case PositionBranch::kDirect: return "direct";
    case PositionBranch::kGoRound: return "go_round";
    case PositionBranch::kTack: return "tack";
    case PositionBranch::kUpwindStop: return "upwind_stop";
    case PositionBranch::kUpwindDrift: return "upwind_drift";
  }
  return "?";
}

double turning_radius(double p8_m, double rudder_max_rad) { return p8_m / std::sin(rudder_max_rad); }

PositionKeeping::PositionKeeping(const PositionKeepingParams& params) : p_(params) {
  if (!(p_.d_T_m > 0.0 && p_.d_M_m > p_.d_T_m))
    throw core::InputError(fmt::format("position keeping needs 0 < d_T < d_M (d_T = {} m, d_M = {} m)",
                                       p_.d_T_m, p_.d_M_m));
  if (!(p_.k_p > 0.0 && p_.k_v > 2.0 * std::sqrt(p_.k_p)))
    throw core::InputError(fmt::format(
        "position keeping needs k_v > 2 sqrt(k_p) for an approach without overshoot (k_v = {}, k_p = {})",
        p_.k_v, p_.k_p));
}

boat::Command PositionKeeping::update(const boat::Observation& obs, double dt_s) {
  const double dn = p_.target_north_m - obs.north_m, de = p_.target_east_m - obs.east_m;
  const double d = std::hypot(dn, de);
  const double psi_aw = apparent_wind_toward(obs);
  // The true wind's direction, filtered as a unit vector so that it never wraps.
  const double measured = true_wind_toward(obs);
  const double keep = started_ && p_.wind_filter_s > 0.0 ? std::exp(-dt_s / p_.wind_filter_s) : 0.0;
  wind_n_ = keep * wind_n_ + (1.0 - keep) * std::cos(measured);
  wind_e_ = keep * wind_e_ + (1.0 - keep) * std::sin(measured);
  started_ = true;
  const double psi_tw = std::atan2(wind_e_, wind_n_);
  const double theta = obs.heading_rad, v = obs.surge_mps, u = obs.sway_mps;
  const double upwind = psi_tw + kPi;  // facing the wind

  // Step 1: the direct path.
  double theta_star = std::atan2(de, dn);
  branch_ = PositionBranch::kDirect;
  // Step 2: in the pre-arrival area with the target downwind-ish, go round it to arrive upwind.
  if (d >= p_.d_T_m && d <= p_.d_M_m && std::cos(theta_star - psi_tw) > 0.0) {
    const double alpha = std::atan2(-de, -dn);  // bearing of the boat from the target
    theta_star += std::cos(alpha - (psi_tw + kPi / 2)) > std::cos(alpha - (psi_tw - kPi / 2)) ? kPi / 2
                                                                                                : -kPi / 2;
    branch_ = PositionBranch::kGoRound;
  }
  // Step 3: outside the dead zone follow theta*, and remember the closer tack (q = +1 for
  // upwind + delta); inside it, sail close hauled on the remembered tack. The printed inequality
  // picks the farther tack, against the text's "select and keep the closer tack"
  // (docs/model-notes.md).
  if (std::cos(psi_tw - theta_star) + std::cos(p_.delta_rad) > 0.0) {
    theta_bar_ = theta_star;
    q_ = std::cos(theta_star - (upwind + p_.delta_rad)) > std::cos(theta_star - (upwind - p_.delta_rad)) ? 1 : -1;
  } else {
    // Before any tack is remembered, take the one nearer the present heading.
    if (q_ == 0)
      q_ = std::cos(theta - (upwind + p_.delta_rad)) >= std::cos(theta - (upwind - p_.delta_rad)) ? 1 : -1;
    theta_bar_ = upwind + q_ * p_.delta_rad;
    branch_ = PositionBranch::kTack;
  }

  double sail;
  if (d < p_.d_T_m) {
    // Step 4: inside the target area, face the wind and stay put.
    if (v > 0.0) {
      theta_bar_ = upwind;  // eq 19
      // Eq 20, the sail luffing at -sign(psi_aw) |pi - |psi_aw||, within eq 12. On a sheet it is
      // the sheet paid out to delta_s,max: the wind then holds the sail at eq 20's angle at every
      // instant. A sheet held at the angle of the last reading would instead hold the sail in
      // whenever the wind veers off the bow before the next one, and drive the boat ahead.
      sail = boom_side(psi_aw) * (p_.sail_actuator == SailActuator::kSheet
                                      ? p_.sail.sail_max_rad
                                      : sail_limit(psi_aw, p_.sail));
      branch_ = PositionBranch::kUpwindStop;
    } else {
      theta_bar_ = upwind - p_.delta_rad * core::sign(u);                  // eq 21
      sail = boom_side(psi_aw) * std::min(std::abs(optimal_sail(psi_tw, theta_bar_)),
                                          sail_limit_with_margin(psi_aw, p_.sail));  // eq 22
      branch_ = PositionBranch::kUpwindDrift;
    }
    vdot_star_ = 0.0;
  } else {
    // Section 4.2: slow down on the way in, v -> v0 + (k_p / k_v) d.
    double v0 = u * std::tan(theta - theta_bar_);
    v0 = std::isfinite(v0) ? std::max(0.0, v0) : 0.0;
    vdot_star_ = -p_.k_v * (v - v0) + p_.k_p * d;  // eq 18
    // The sail law sees the wind direction the strategy steers by (eq 15 with the same psi_tw).
    boat::Observation seen = obs;
    seen.true_wind_from_rad = psi_tw + kPi;
    sail = adaptive_sail(seen, vdot_star_, theta_bar_, dt_s, p_.sail);
  }
  return {rudder_for_course(obs, theta_bar_, p_.rudder), sail};
}

}  // namespace leeway::control
