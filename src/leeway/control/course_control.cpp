#include "leeway/control/course_control.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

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
  const SharedTerms terms = shared_terms(fl_.model(), view, lambda_dot);
  if (p_.mode == CourseMode::kOverGround) {
    m_.beta_b = ground_correction(obs, p_.course_rad, dt_s, p_.ground, m_.ground);
  } else if (p_.mode != CourseMode::kHeading) {
    const double raw = drift_correction(fl_, view, terms, p_.correction);
    if (!(dt_s == keep_dt_)) {
      keep_dt_ = dt_s;
      keep_ = p_.correction_filter_s > 0.0 ? std::exp(-dt_s / p_.correction_filter_s) : 0.0;
    }
    m_.beta_b = m_.started ? keep_ * m_.beta_b + (1.0 - keep_) * raw : raw;
  }
  const double e1 = core::wrap_pi(obs.heading_rad + m_.beta_b - p_.course_rad);  // eq 52
  const double R = fl_.desired_moment(view, terms, e1);
  m_.started = true;
  return {fl_.rudder_for_moment(view, terms.nu_r, R), sail};
}

CourseControlParams read_course_control_params(core::ParamReader& r, const core::AnyParams& plant) {
  CourseControlParams c;
  c.course_rad = r.degrees("course_deg", -360, 360);
  const std::string mode =
      r.string("mode", {"heading", "course", "course_drag", "over_ground"}, "course");
  c.mode = mode == "heading"       ? CourseMode::kHeading
           : mode == "course"      ? CourseMode::kCourse
           : mode == "course_drag" ? CourseMode::kCourseWithDrag
                                   : CourseMode::kOverGround;
  c.gains.K_p = r.number("K_p", 0, 1e9, "N m/rad", 3e5);
  c.gains.K_d = r.number("K_d", 0, 1e10, "N m s/rad", 1e6);
  c.gains.linearisation_rad = r.degrees("linearisation_deg", 0.5, 15, 5.0);
  c.correction.limit_rad = r.degrees("correction_limit_deg", 0, 45, 10.0);
  c.correction.min_speed_mps = r.number("correction_min_speed_mps", 1e-3, 5, "m/s", 0.05);
  c.correction_filter_s = r.number("correction_filter_s", 0, 1000, "s", 5.0);
  c.ground.filter_s = r.number("ground_filter_s", 0, 1000, "s", c.ground.filter_s);
  c.ground.integral_per_s = r.number("ground_integral_per_s", 0, 10, "1/s", c.ground.integral_per_s);
  c.ground.limit_rad = r.degrees("ground_limit_deg", 0, 90, core::rad2deg(c.ground.limit_rad));
  c.ground.min_wind_angle_rad =
      r.degrees("ground_min_wind_angle_deg", 0, 90, core::rad2deg(c.ground.min_wind_angle_rad));
  c.ground.min_speed_mps = r.number("ground_min_speed_mps", 0, 5, "m/s", c.ground.min_speed_mps);
  c.sail.heel_limit_rad = r.degrees("sail_heel_limit_deg", 0, 80, 20.0);
  c.sail.ease_gain = r.number("sail_ease_gain", 0, 100, "rad/rad", 2.0);
  c.sail.search_step_rad = r.degrees("sail_search_step_deg", 0.01, 5, 0.5);
  // The controller's boat: the plant's, with [controller.model] on top (robustness studies).
  const auto* plant4 = plant.get_if<boat::wille4dof::Params>();
  if (!plant4)
    throw core::InputError(fmt::format(
        "{}: controller.type = \"course_control\" is model-based on paper 1's 4-DOF boat; the "
        "scenario's boat is not boat.model = \"wille4dof\"",
        r.where("")));
  c.model = *plant4;
  const auto model = r.section("model");
  boat::override_params(c.model, boat::wille4dof::param_specs(), *model);
  model->reject_unknown();
  return c;
}

}  // namespace leeway::control
