#pragma once
// A lifting surface (sail, keel, rudder): its table, its geometry and the corrections of paper 1
// (aspect ratio, eq 23; viscous drag, eq 24), giving lift and drag for a given inflow.

#include <limits>

#include "leeway/foil/foil_table.hpp"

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

struct Foil {
  FoilTable table;
  FoilGeometry geometry;

  // Lift and drag coefficients at angle of attack alpha (rad) and inflow speed V (m/s) in a fluid
  // of kinematic viscosity nu (m^2/s): table value at Re = V c / nu, lift scaled by eq 23, drag
  // plus eq 24's viscous term.
  Coefficients coefficients(double alpha_rad, double speed_mps, double kinematic_viscosity) const;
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

}  // namespace leeway::foil
