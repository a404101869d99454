#include "leeway/control/course_control.hpp"

#include <algorithm>
#include <cmath>

#include "leeway/core/angles.hpp"

namespace leeway::control {

CourseControl::CourseControl(const CourseControlParams& params)
    : p_(params),
      fl_(params.model, params.gains),
      trim_(fl_.model().sail(), fl_.model().params().lambda_sat, params.sail) {
  p_.correction.force =
      p_.mode == CourseMode::kCourseWithDrag ? UnwantedForce::kWithDrag : UnwantedForce::kPaper;
}

boat::Command CourseControl::update(const boat::Observation& obs, double dt_s) {
  const ModelView view = model_view(obs);
  const auto& P = fl_.model().params();
  const double sail = trim_.boom_angle(obs);
  // The boom rate the sail's lag will give for the setpoint now issued (section 2.1, actuators).
  const double lambda_dot =
      (std::clamp(sail, -P.lambda_sat, P.lambda_sat) - obs.sail_rad) / P.T_lambda;
  if (p_.mode != CourseMode::kHeading) {
    const double raw = drift_correction(fl_, view, lambda_dot, p_.correction);
    const double keep = p_.correction_filter_s > 0.0 ? std::exp(-dt_s / p_.correction_filter_s) : 0.0;
    beta_b_ = started_ ? keep * beta_b_ + (1.0 - keep) * raw : raw;
  }
  const double e1 = core::wrap_pi(obs.heading_rad + beta_b_ - p_.course_rad);  // eq 52
  const double R = fl_.desired_moment(view, e1, lambda_dot);
  started_ = true;
  return {fl_.rudder_for_moment(view, R), sail};
}

}  // namespace leeway::control
