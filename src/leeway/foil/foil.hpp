#pragma once
// A lifting surface (sail, keel, rudder): its table, its geometry and the corrections of paper 1
// (aspect ratio, eq 23; viscous drag, eq 24), giving lift and drag for a given inflow.

#include <algorithm>
#include <cmath>
#include <limits>

#include "leeway/foil/foil_table.hpp"
#include "leeway/foil/friction.hpp"

namespace leeway::foil {

struct FoilGeometry {
  double area = 1.0;                  // planform area A (m^2)
  double aspect_ratio = std::numeric_limits<double>::infinity();  // Asp of the foil (-)
  // Asp_0 of the table's data: infinity for 2-D section data (-). With both infinite, eq 23 is
  // the identity: the table is used as it is (the sail).
  double table_aspect_ratio = std::numeric_limits<double>::infinity();
  double thickness_ratio = 0.0;       // t_max / c (-)
  bool viscous_drag = false;          // add 2 (1 + 2 t/c) C_F(Re) to C_D (eq 24)
  double chord() const;               // mean chord sqrt(A / Asp) (m); 0 when Asp is infinite
};

class Foil {
 public:
  Foil() = default;
  // Throws InputError unless the geometry is usable (area >= 0, aspect ratios > 0).
  Foil(FoilTable table, FoilGeometry geometry);

  // Lift and drag coefficients at angle of attack alpha (rad) and inflow speed V (m/s) in a fluid
  // of kinematic viscosity nu (m^2/s): table value at Re = V c / nu, lift scaled by eq 23, drag
  // plus eq 24's viscous term.
  Coefficients coefficients(double alpha_rad, double speed_mps, double kinematic_viscosity) const;
  // The same in two steps, so several foils can take each step side by side: ln Re (0 when
  // neither the table nor eq 24 needs it), then the coefficients at that ln Re.
  double ln_reynolds(double speed_mps, double kinematic_viscosity) const;
  Coefficients coefficients_ln(double alpha_rad, double ln_reynolds) const;

  const FoilTable& table() const { return table_; }
  const FoilGeometry& geometry() const { return geometry_; }

 private:
  FoilTable table_;
  FoilGeometry geometry_;
  // Derived once from the geometry: the integrator asks for coefficients millions of times.
  double chord_ = 0.0;
  double lift_scale_ = 1.0;      // eq 23's (1 + 2 / Asp_0) / (1 + 2 / Asp)
  double friction_scale_ = 0.0;  // eq 24's 2 (1 + 2 t/c), 0 without viscous drag
  bool needs_reynolds_ = false;  // several Reynolds blocks or viscous drag: ln Re is needed
};

// Lift and drag (N) of a foil of area A from its coefficients (paper 1, eqs 21-22).
struct LiftDrag {
  double lift;
  double drag;
};
inline LiftDrag lift_drag(const Coefficients& c, double rho, double area, double speed_mps) {
  const double q = 0.5 * rho * area * speed_mps * speed_mps;
  return {q * c.cl, q * c.cd};
}

// Inline: called for every foil at every integration stage.
inline double Foil::ln_reynolds(double speed_mps, double kinematic_viscosity) const {
  // The natural log: glibc's log10 is its log plus a rescaling, and the interpolation weights in
  // ln Re and log10 Re are the same.
  return needs_reynolds_ ? std::log(std::max(speed_mps * chord_ / kinematic_viscosity, 1.0)) : 0.0;
}

inline Coefficients Foil::coefficients_ln(double alpha_rad, double ln_re) const {
  Coefficients c = table_.at_ln(alpha_rad, ln_re);
  c.cl *= lift_scale_;
  if (geometry_.viscous_drag) c.cd += friction_scale_ * ittc_friction_ln(ln_re);  // eq 24
  return c;
}

inline Coefficients Foil::coefficients(double alpha_rad, double speed_mps,
                                       double kinematic_viscosity) const {
  return coefficients_ln(alpha_rad, ln_reynolds(speed_mps, kinematic_viscosity));
}

}  // namespace leeway::foil
