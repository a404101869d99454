#include "leeway/control/sail_trim.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

namespace {
// The boat's sail table has no Reynolds dependence; any positive speed serves.
constexpr double kTableSpeed = 1.0, kTableViscosity = 1.0;
}  // namespace

SailTrim::SailTrim(foil::Foil sail, double lambda_sat, const SailTrimParams& params)
    : sail_(std::move(sail)), lambda_sat_(lambda_sat), p_(params) {
  // The search visits the same candidate angles of attack at every step, a = 0, step, 2 step,
  // ... as boom_angle() accumulates them, up to |awa| <= pi: their coefficients on both sides
  // are tabulated once here, with the same arithmetic, so the search reads them instead of
  // interpolating the polar ~60 times a step.
  const double ln_re = sail_.ln_reynolds(kTableSpeed, kTableViscosity);
  if (p_.search_step_rad > 0.0)
    for (double a = 0.0; a <= core::kPi + 1e-12; a += p_.search_step_rad) {
      candidates_.push_back({a, sail_.coefficients_ln(a, ln_re), sail_.coefficients_ln(-a, ln_re)});
    }
}

double SailTrim::drive_coefficient(double alpha, double awa) const {
  const auto c = sail_.coefficients(alpha, kTableSpeed, kTableViscosity);
  return c.cl * std::sin(awa) - c.cd * std::cos(awa);
}

double SailTrim::boom_angle(const boat::Observation& obs) const {
  const double awa = obs.apparent_wind_angle_rad;
  const double side = boat::leeward_boom_sign(obs);
  // Boom angle lambda and angle of attack alpha are related by lambda = awa - alpha (eq 28 with
  // beta_ws = awa + pi); alpha runs from 0 to |awa| (boom on the centreline) on the wind's side,
  // and the boom may not pass its limit.
  const double max_alpha = std::abs(awa);
  // drive_coefficient() for each candidate, with what does not depend on the candidate out of
  // the loop: the apparent wind's sine and cosine (one sincos a step instead of ~60) and the
  // polar's coefficients, tabulated by the constructor. The same values in the same order, so
  // the same choice to the last bit.
  const double sin_awa = std::sin(awa), cos_awa = std::cos(awa);
  double best_alpha = 0.0, best_drive = -1e300;
  for (const Candidate& k : candidates_) {
    if (!(k.a <= max_alpha + 1e-12)) break;
    const double alpha = side * k.a;
    if (std::abs(awa - alpha) > lambda_sat_) continue;
    const foil::Coefficients& c = side < 0.0 ? k.minus : k.plus;
    const double drive = c.cl * sin_awa - c.cd * cos_awa;
    if (drive > best_drive) {
      best_drive = drive;
      best_alpha = alpha;
    }
  }
  double boom = std::abs(awa - best_alpha);
  const double excess = std::abs(obs.roll_rad) - p_.heel_limit_rad;
  if (excess > 0.0) boom += p_.ease_gain * excess;  // ease the sheet: less angle of attack
  boom = std::min({boom, max_alpha, lambda_sat_});
  return side * boom;
}

}  // namespace leeway::control
