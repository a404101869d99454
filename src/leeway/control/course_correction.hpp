#pragma once
// The drift-angle correction of paper 1, sections 3.2-3.3 (eqs 52-59): the heading offset beta_b
// that lets the keel's lift balance the side forces, so that a heading controller steering
// psi_d = chi_d - beta_b holds the course chi_d.

#include <numbers>

#include "leeway/boat/observation.hpp"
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

// Leeway's correction over the ground (issue 12): beta_b from the drift the GPS measures,
// course over ground minus heading, so that a current is compensated as well as the leeway. It
// is the low-passed measured drift plus an integral of the course-over-ground error, which
// removes what the heading loop leaves; the heading it asks for never points closer to the true
// wind than min_wind_angle, where the boat would stall (docs/model-notes.md 15).
struct GroundCorrectionParams {
  double filter_s = 10.0;        // time constant of the low-pass filters of drift and wind (s)
  double integral_per_s = 0.2;   // gain of the course error's integral (rad of beta_b / rad s)
  double limit_rad = std::numbers::pi / 6;  // clamp of beta_b, 30 deg: a current of half the speed
  double min_wind_angle_rad = 40.0 * std::numbers::pi / 180;  // closest heading to the true wind
  // Below this speed over ground (m/s) the course is a poor measure: the state is held.
  double min_speed_mps = 0.5;
};

struct GroundCorrectionState {
  bool started = false;   // a measured drift has entered the filters
  double drift = 0.0;     // the filtered drift over ground (rad)
  double integral = 0.0;  // the integral of the course error (rad)
  double wind_n = 0.0;    // the filtered unit vector the true wind comes from, north and east
  double wind_e = 0.0;
};

// One step of dt_s toward holding the course over ground chi_d; returns beta_b within +-limit and
// the wind guard.
double ground_correction(const boat::Observation& obs, double chi_d_rad, double dt_s,
                         const GroundCorrectionParams& params, GroundCorrectionState& state);

}  // namespace leeway::control
