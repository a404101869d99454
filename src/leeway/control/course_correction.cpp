#include "leeway/control/course_correction.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "leeway/core/angles.hpp"

namespace leeway::control {

double drift_correction(const HeadingFl& fl, const ModelView& view, double lambda_dot,
                        const CourseCorrectionParams& c) {
  return drift_correction(fl, view, shared_terms(fl.model(), view, lambda_dot), c);
}

double drift_correction(const HeadingFl& fl, const ModelView& view, const SharedTerms& t,
                        const CourseCorrectionParams& c) {
  namespace w4 = boat::wille4dof;
  const auto& m = fl.model();
  const auto& P = m.params();
  const auto& s = view.state;
  const core::Vec2& nu_r = t.nu_r;
  const auto& S = t.sail.F;
  const auto R = w4::rudder_load(m, s, nu_r).F;
  double F_U;
  if (c.force == UnwantedForce::kPaper) {
    F_U = -S[1] - R[1];  // eq 57
  } else {
    auto D = w4::hull_damping(m, nu_r, s.p, s.r);
    // The hull's surge resistance as the plant has it (forces_at): with the wave-making part
    // when the boat has one, so that eq 56 sees every force the hull opposes to the motion.
    if (const auto* rr = m.residuary()) D[0] -= rr->surge_force(nu_r.x(), s.phi);
    // eq 45 through the water: the keel's lift is perpendicular to the flow it meets
    const double beta = std::atan2(nu_r.y() * view.cos_phi, nu_r.x());
    F_U = (S[0] + R[0] - D[0]) * std::cos(beta - core::kPi / 2) +
          (S[1] + R[1] - D[1]) * std::sin(beta - core::kPi / 2);  // eq 56
  }
  // Eq 58 writes u^2 + v^2 under the paper's nu_r = nu (no current); the keel meets the water
  // at nu_r, so Leeway uses it: the two agree without current.
  const double speed2 = std::max(nu_r.squaredNorm(), c.min_speed_mps * c.min_speed_mps);
  const double C_L0 = lift_slope(m.keel(), std::sqrt(speed2), P.nu_w, fl.gains().linearisation_rad);
  const double alpha_k = 2.0 * F_U / (P.rho_w * P.A_k * C_L0 * speed2);  // eq 58
  const double beta_b = -alpha_k * view.cos_phi;                           // eq 59
  return std::clamp(beta_b, -c.limit_rad, c.limit_rad);
}

double ground_correction(const boat::Observation& obs, double chi_d, double dt_s,
                         const GroundCorrectionParams& c, GroundCorrectionState& st) {
  // The interval beta_b may take: the clamp, narrowed on the wind's side so that the heading
  // psi_d = chi_d - beta_b stays min_wind_angle off the filtered wind, on the boat's tack.
  const auto bounds = [&] {
    double lo = -c.limit_rad, hi = c.limit_rad;
    if (st.started) {
      const double wind = std::atan2(st.wind_e, st.wind_n);
      const double off = core::wrap_pi(chi_d - wind);
      if (core::wrap_pi(obs.heading_rad - wind) >= 0.0)
        hi = std::max(lo, std::min(hi, off - c.min_wind_angle_rad));
      else
        lo = std::min(hi, std::max(lo, off + c.min_wind_angle_rad));
    }
    return std::pair{lo, hi};
  };
  if (obs.speed_over_ground_mps < c.min_speed_mps) {
    const auto [lo, hi] = bounds();
    return std::clamp(st.drift + st.integral, lo, hi);
  }
  const double raw = boat::drift_angle(obs);
  const double keep = c.filter_s > 0.0 ? std::exp(-dt_s / c.filter_s) : 0.0;
  const double wn = std::cos(obs.true_wind_from_rad), we = std::sin(obs.true_wind_from_rad);
  if (st.started) {
    st.drift = keep * st.drift + (1.0 - keep) * raw;
    st.wind_n = keep * st.wind_n + (1.0 - keep) * wn;
    st.wind_e = keep * st.wind_e + (1.0 - keep) * we;
  } else {
    st = {true, raw, 0.0, wn, we};
  }
  // Course to starboard of chi_d asks for the bow further to port: beta_b grows. The integral is
  // held where beta_b would leave its interval (no wind-up at the clamp or the wind guard).
  const auto [lo, hi] = bounds();
  st.integral += c.integral_per_s * core::wrap_pi(obs.course_rad - chi_d) * dt_s;
  st.integral = std::clamp(st.integral, lo - st.drift, hi - st.drift);
  return st.drift + st.integral;
}

}  // namespace leeway::control
