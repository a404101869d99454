#include "leeway/control/position_keeping.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/boat/melin3dof.hpp"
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
  const double keep = m_.started && p_.wind_filter_s > 0.0 ? std::exp(-dt_s / p_.wind_filter_s) : 0.0;
  m_.wind_n = keep * m_.wind_n + (1.0 - keep) * std::cos(measured);
  m_.wind_e = keep * m_.wind_e + (1.0 - keep) * std::sin(measured);
  m_.started = true;
  const double psi_tw = std::atan2(m_.wind_e, m_.wind_n);
  const double theta = obs.heading_rad, v = obs.surge_mps, u = obs.sway_mps;
  const double upwind = psi_tw + kPi;  // facing the wind

  // Step 1: the direct path.
  double theta_star = std::atan2(de, dn);
  m_.branch = PositionBranch::kDirect;
  // Step 2: in the pre-arrival area with the target downwind-ish, go round it to arrive upwind.
  if (d >= p_.d_T_m && d <= p_.d_M_m && std::cos(theta_star - psi_tw) > 0.0) {
    const double alpha = std::atan2(-de, -dn);  // bearing of the boat from the target
    theta_star += std::cos(alpha - (psi_tw + kPi / 2)) > std::cos(alpha - (psi_tw - kPi / 2)) ? kPi / 2
                                                                                                : -kPi / 2;
    m_.branch = PositionBranch::kGoRound;
  }
  // Step 3: outside the dead zone follow theta*, and remember the closer tack (q = +1 for
  // upwind + delta); inside it, sail close hauled on the remembered tack. The printed inequality
  // picks the farther tack, against the text's "select and keep the closer tack"
  // (docs/model-notes.md).
  if (std::cos(psi_tw - theta_star) + std::cos(p_.delta_rad) > 0.0) {
    m_.theta_bar = theta_star;
    m_.q = std::cos(theta_star - (upwind + p_.delta_rad)) > std::cos(theta_star - (upwind - p_.delta_rad)) ? 1 : -1;
  } else {
    // Before any tack is remembered, take the one nearer the present heading.
    if (m_.q == 0)
      m_.q = std::cos(theta - (upwind + p_.delta_rad)) >= std::cos(theta - (upwind - p_.delta_rad)) ? 1 : -1;
    m_.theta_bar = upwind + m_.q * p_.delta_rad;
    m_.branch = PositionBranch::kTack;
  }

  double sail;
  if (d < p_.d_T_m) {
    // Step 4: inside the target area, face the wind and stay put.
    if (v > 0.0) {
      m_.theta_bar = upwind;  // eq 19
      // Eq 20, the sail luffing at -sign(psi_aw) |pi - |psi_aw||, within eq 12. On a sheet it is
      // the sheet paid out to delta_s,max: the wind then holds the sail at eq 20's angle at every
      // instant. A sheet held at the angle of the last reading would instead hold the sail in
      // whenever the wind veers off the bow before the next one, and drive the boat ahead.
      sail = boom_side(psi_aw) * (p_.sail_actuator == SailActuator::kSheet
                                      ? p_.sail.sail_max_rad
                                      : sail_limit(psi_aw, p_.sail));
      m_.branch = PositionBranch::kUpwindStop;
    } else {
      m_.theta_bar = upwind - p_.delta_rad * core::sign(u);                  // eq 21
      sail = boom_side(psi_aw) * std::min(std::abs(optimal_sail(psi_tw, m_.theta_bar)),
                                          sail_limit_with_margin(psi_aw, p_.sail));  // eq 22
      m_.branch = PositionBranch::kUpwindDrift;
    }
    m_.vdot_star = 0.0;
  } else {
    // Section 4.2: slow down on the way in, v -> v0 + (k_p / k_v) d.
    double v0 = u * std::tan(theta - m_.theta_bar);
    v0 = std::isfinite(v0) ? std::max(0.0, v0) : 0.0;
    m_.vdot_star = -p_.k_v * (v - v0) + p_.k_p * d;  // eq 18
    // The sail law sees the wind direction the strategy steers by (eq 15 with the same psi_tw).
    boat::Observation seen = obs;
    seen.true_wind_from_rad = psi_tw + kPi;
    sail = adaptive_sail(seen, m_.vdot_star, m_.theta_bar, dt_s, p_.sail);
  }
  return {rudder_for_course(obs, m_.theta_bar, p_.rudder), sail};
}

PositionKeepingParams read_position_keeping_params(core::ParamReader& r, const core::AnyParams& plant) {
  PositionKeepingParams c;
  c.target_north_m = r.number("target_north_m", -1e7, 1e7, "m", 0.0);
  c.target_east_m = r.number("target_east_m", -1e7, 1e7, "m", 0.0);
  c.d_T_m = r.number("d_T_m", 0.1, 1e5, "m", 7.0);
  c.d_M_m = r.number("d_M_m", 0.2, 1e5, "m", 14.0);
  c.delta_rad = r.degrees("delta_deg", 1, 89, 45.0);
  c.k_p = r.number("k_p", 1e-6, 1e3, "1/s^2", 1.0);
  c.k_v = r.number("k_v", 1e-6, 1e3, "1/s", 8.0);
  c.wind_filter_s = r.number("wind_filter_s", 0, 1000, "s", 0.0);
  // Paper 2's boat sets its sail by a sheet, paper 1's by a boom servo. On paper 2's boat "boom"
  // sends eq 20's angle itself as the sheet (the held sheet of docs/model-notes.md, kept for
  // comparison); a boat without a sheet has none to pay out.
  const auto* m3 = plant.get_if<boat::melin3dof::Params>();
  c.sail_actuator = read_sail_actuator(r, plant);
  c.rudder.rudder_max_rad = r.degrees("rudder_max_deg", 1, 90, 45.0);
  c.rudder.eps_theta_rad = r.degrees("eps_theta_deg", 0, 90, 22.5);
  c.sail.k_s = r.number("k_s", 0, 1e3, "rad s/m", 5.0);
  c.sail.eps_delta_s_rad = r.degrees("eps_delta_s_deg", 0, 45, 5.0);
  c.sail.sail_max_rad = r.degrees("sail_max_deg", 1, 180, 90.0);
  // Section 4.1: d_T >= 2 r_t and d_M >= d_T + 2 r_t for the turning radius r_t. The 3-DOF boat's
  // r_t = p8 / sin(delta_r,max) follows from its parameters; another boat's may be given.
  double r_t = r.number("turning_radius_m", 0, 1e4, "m", 0.0);
  if (r_t == 0.0 && m3) r_t = turning_radius(m3->p8, c.rudder.rudder_max_rad);
  if (c.d_T_m < 2.0 * r_t)
    throw core::InputError(fmt::format("{}: controller.d_T_m = {} is below 2 r_t = {:.2f} m, twice the "
                                       "boat's turning radius (paper 2, section 4.1)",
                                       r.where("d_T_m"), c.d_T_m, 2.0 * r_t));
  if (c.d_M_m < c.d_T_m + 2.0 * r_t)
    throw core::InputError(fmt::format("{}: controller.d_M_m = {} is below d_T + 2 r_t = {:.2f} m "
                                       "(paper 2, section 4.1)",
                                       r.where("d_M_m"), c.d_M_m, c.d_T_m + 2.0 * r_t));
  try {
    PositionKeeping check(c);
  } catch (const core::InputError& e) {
    throw core::InputError(r.where("") + ": " + e.what());
  }
  return c;
}

}  // namespace leeway::control
