#pragma once
// Cross-flow drag of the hull in sway and yaw by strip theory (paper 1, eqs 17-18). The paper
// gives neither draft T(x') nor C_D(x'): Leeway uses a canoe body whose beam and draft both vary
// parabolically along the waterline, so B/(2T) and hence Hoerner's C_D are constant along it
// (docs/model-notes.md).

namespace leeway::boat {

struct HullCrossFlow {
  double length_m = 0.0;     // waterline length L, strips from -L/2 to L/2 about CO (m)
  double max_draft_m = 0.0;  // canoe-body draft amidships T(0) (m)
  double cd_2d = 0.0;        // two-dimensional cross-flow drag coefficient C_D (-)

  // T(x') = T(0) (1 - (2 x' / L)^2) (m).
  double draft(double x) const;
};

struct CrossFlowForces {
  double Y;  // D_qY of eq 17 (N), resisting: same sign as the sway velocity
  double N;  // D_qN of eq 18 (N m)
};

// Eqs 17-18 for relative sway velocity v_r (m/s) and yaw rate r (rad/s) in water of density rho.
// The integrand is a polynomial on each side of the point where v_r + x' r = 0, so the integral
// is split there and Gauss-Legendre quadrature is exact.
CrossFlowForces cross_flow(const HullCrossFlow& hull, double rho, double v_r, double r);

}  // namespace leeway::boat
