#include "leeway/control/course_correction.hpp"

#include <algorithm>
#include <cmath>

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
    const double beta = std::atan2(nu_r.y() * std::cos(s.phi), nu_r.x());
    F_U = (S[0] + R[0] - D[0]) * std::cos(beta - core::kPi / 2) +
          (S[1] + R[1] - D[1]) * std::sin(beta - core::kPi / 2);  // eq 56
  }
  // Eq 58 writes u^2 + v^2 under the paper's nu_r = nu (no current); the keel meets the water
  // at nu_r, so Leeway uses it: the two agree without current.
  const double speed2 = std::max(nu_r.squaredNorm(), c.min_speed_mps * c.min_speed_mps);
  const double C_L0 = lift_slope(m.keel(), std::sqrt(speed2), P.nu_w, fl.gains().linearisation_rad);
  const double alpha_k = 2.0 * F_U / (P.rho_w * P.A_k * C_L0 * speed2);  // eq 58
  const double beta_b = -alpha_k * std::cos(s.phi);                        // eq 59
  return std::clamp(beta_b, -c.limit_rad, c.limit_rad);
}

}  // namespace leeway::control
