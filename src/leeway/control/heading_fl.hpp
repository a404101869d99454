#pragma once
// The feedback-linearising heading controller of paper 1, section 3.1 (eqs 46-51). Model-based:
// it keeps its own copy of the boat and evaluates the boat's public force functions on what the
// sensors report, so plant and controller may differ on purpose.

#include <numbers>
#include "leeway/boat/observation.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/boat/wille4dof.hpp"

namespace leeway::control {

struct HeadingFlGains {
  double K_p = 3e5;  // moment per heading error (N m / rad), Appendix A
  double K_d = 1e6;  // moment per yaw rate (N m s / rad), Appendix A
  // Eq 49 linearises lift about zero: the slope C_L0 is the secant from 0 to this angle of the
  // controller's own (aspect-ratio corrected) rudder and keel polars at the present Re (rad).
  double linearisation_rad = std::numbers::pi / 36;  // 5 deg
};

// The boat's state and environment as the controller's model reconstructs them from sensors.
struct ModelView {
  boat::wille4dof::State state;
  env::EnvSample env;
  // cos and sin of state.psi, cos(state.phi): J_2D's, which the update's eq 5, eq 25 and eq 59
  // all take, computed once an update
  double cos_psi, sin_psi, cos_phi;
  core::Vec2 to_body(const core::Vec2& v_n) const {  // J_2D^T v_n, as core::earth_to_body
    return core::earth_to_body(cos_psi, sin_psi, cos_phi, v_n);
  }
  // eq 5, as boat::wille4dof::relative_velocity(state, env)
  core::Vec2 relative_velocity() const { return boat::wille4dof::relative_velocity(state, to_body(env.current_n)); }
};
ModelView model_view(const boat::Observation& obs);

// What the laws of one update share, computed once for them (each law used to recompute it): the
// velocity through the water and the sail's load at the expected boom rate lambda_dot.
struct SharedTerms {
  core::Vec2 nu_r;
  boat::wille4dof::FoilLoad sail;
};
SharedTerms shared_terms(const boat::wille4dof::Model& model, const ModelView& view, double lambda_dot);

// C_L0 of eq 49: lift-curve slope (1/rad) of `foil` at inflow speed V in fluid of viscosity nu.
double lift_slope(const foil::Foil& foil, double speed_mps, double nu, double linearisation_rad);

class HeadingFl {
 public:
  HeadingFl(boat::wille4dof::Params model, const HeadingFlGains& gains);

  // Desired rudder moment R_psi_d of eq 48 for heading error e1 (rad, wrapped) and e2 = r,
  // cancelling the sail and keel yaw moments and the Munk moment of the design model (eq 11).
  // lambda_dot is the boom rate the controller expects (rad/s).
  double desired_moment(const ModelView& view, double e1, double lambda_dot) const;
  // The same from the terms already computed (shared_terms(model(), view, lambda_dot)).
  double desired_moment(const ModelView& view, const SharedTerms& t, double e1) const;

  // Rudder angle sigma of eq 51 that makes the linearised rudder give moment R (N m), limited to
  // the rudder's saturation.
  double rudder_for_moment(const ModelView& view, double R) const;
  double rudder_for_moment(const ModelView& view, const core::Vec2& nu_r, double R) const;

  const boat::wille4dof::Model& model() const { return model_; }
  const HeadingFlGains& gains() const { return gains_; }

 private:
  boat::wille4dof::Model model_;
  HeadingFlGains gains_;
};

}  // namespace leeway::control
