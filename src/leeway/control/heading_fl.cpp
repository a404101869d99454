#include "leeway/control/heading_fl.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"

namespace leeway::control {

using core::Vec2;

ModelView model_view(const boat::Observation& o) {
  ModelView v;
  v.state = {o.north_m, o.east_m, o.roll_rad, o.heading_rad, o.surge_mps, o.sway_mps,
             o.roll_rate_rps, o.yaw_rate_rps, o.rudder_rad, o.sail_rad};
  v.env.wind_n = core::polar_toward(o.true_wind_speed_mps, o.true_wind_from_rad + core::kPi);
  // Ground minus water velocity is the current in the body frame, J_2D^T V_c (eq 5); J_2D is
  // invertible while cos(phi) != 0.
  const Vec2 current_b{o.surge_mps - o.surge_water_mps, o.sway_mps - o.sway_water_mps};
  v.cos_psi = std::cos(o.heading_rad);
  v.sin_psi = std::sin(o.heading_rad);
  v.cos_phi = std::cos(o.roll_rad);
  v.env.current_n = core::J_2D(v.cos_psi, v.sin_psi, v.cos_phi).transpose().inverse() * current_b;
  return v;
}

double lift_slope(const foil::Foil& foil, double speed_mps, double nu, double linearisation_rad) {
  return foil.coefficients(linearisation_rad, speed_mps, nu).cl / linearisation_rad;
}

HeadingFl::HeadingFl(boat::wille4dof::Params model, const HeadingFlGains& gains)
    : model_(std::move(model)), gains_(gains) {}

SharedTerms shared_terms(const boat::wille4dof::Model& model, const ModelView& view, double lambda_dot) {
  return {view.relative_velocity(), boat::wille4dof::sail_load(model, view.state, lambda_dot, view.to_body(view.env.wind_n))};
}

double HeadingFl::desired_moment(const ModelView& view, double e1, double lambda_dot) const {
  return desired_moment(view, shared_terms(model_, view, lambda_dot), e1);
}

double HeadingFl::desired_moment(const ModelView& view, const SharedTerms& t, double e1) const {
  namespace w4 = boat::wille4dof;
  const auto& P = model_.params();
  const auto& s = view.state;
  const Vec2& nu_r = t.nu_r;
  const double N_S = t.sail.F[3];
  const double N_K = w4::keel_load(model_, s, nu_r).F[3];
  // Yaw row of eq 11's C_A(nu_r) nu_r: -Y_vdot v_r u_r + X_udot u_r v_r.
  const double N_CA = (P.X_udot - P.Y_vdot) * nu_r.x() * nu_r.y();
  return -(N_S + N_K - N_CA) - gains_.K_p * e1 - gains_.K_d * s.r;  // eq 48
}

double HeadingFl::rudder_for_moment(const ModelView& view, double R) const {
  return rudder_for_moment(view, view.relative_velocity(), R);
}

double HeadingFl::rudder_for_moment(const ModelView& view, const Vec2& nu_r, double R) const {
  const auto& P = model_.params();
  const auto& s = view.state;
  const Vec2 V_cr = -nu_r - Vec2{0.0, -s.r * P.l4 - s.p * P.h3};  // eq 34
  const double V2 = V_cr.squaredNorm();
  const double beta_cr = std::atan2(V_cr.y(), V_cr.x());
  const double C_L0 = lift_slope(model_.rudder(), std::sqrt(V2), P.nu_w, gains_.linearisation_rad);
  const double denom = P.l4 * P.rho_w * P.A_r * C_L0 * V2 * std::cos(beta_cr);
  double sigma;
  if (std::abs(denom) > 1e-9) {
    // eq 51; beta_cr - pi is wrapped on its own (it is near 0 or -2 pi), so a request beyond the
    // rudder's reach saturates toward the right side instead of wrapping around.
    sigma = core::wrap_pi(beta_cr - core::kPi) + 2.0 * R / denom;
  } else {
    // No flow past the rudder: no moment to be had; lay it over toward the requested turn
    // (positive rudder gives negative yaw moment when moving ahead).
    sigma = -core::sign(R) * P.sigma_sat;
  }
  return std::clamp(sigma, -P.sigma_sat, P.sigma_sat);
}

}  // namespace leeway::control
