#pragma once
// The drift-angle correction of paper 1, sections 3.2-3.3 (eqs 52-59): the heading offset beta_b
// that lets the keel's lift balance the side forces, so that a heading controller steering
// psi_d = chi_d - beta_b holds the course chi_d.

#include <numbers>
#include "leeway/control/heading_fl.hpp"

namespace leeway::control {

enum class UnwantedForce {
  kPaper,      // eq 57: F_U = -S_y' - R_y'
  kWithDrag,   // eq 56: the side forces' components across the track, hull damping included
};

struct CourseCorrectionParams {
  UnwantedForce force = UnwantedForce::kPaper;
  double limit_rad = std::numbers::pi / 18;  // clamp of beta_b, 10 deg (section 3.3)
  // Below this speed through the water (m/s) eq 58's denominator u^2 + v^2 is held at its square:
  // the correction then saturates smoothly instead of dividing by zero.
  double min_speed_mps = 0.05;
};

// Eqs 56-59 for the controller's model and its view of the boat; lambda_dot as in HeadingFl.
// Returns beta_b (rad), within +-limit.
double drift_correction(const HeadingFl& model, const ModelView& view, double lambda_dot,
                        const CourseCorrectionParams& params);
// The same from the terms already computed (shared_terms(model.model(), view, lambda_dot)).
double drift_correction(const HeadingFl& model, const ModelView& view, const SharedTerms& terms,
                        const CourseCorrectionParams& params);

}  // namespace leeway::control
