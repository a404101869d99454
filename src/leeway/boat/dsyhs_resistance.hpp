#pragma once
// Residuary (wave-making) resistance of a bare canoe body by the Delft Systematic Yacht Hull
// Series: upright by Keuning and Katgert (2008), whose regression covers Fn 0.15-0.75 and so
// extends Keuning and Sonnenberg (1998) to higher speeds; the change with heel by Keuning and
// Sonnenberg (1998). The coefficient tables are data (data/dsyhs/); these are pure functions of
// them and of the hull's form. SI units, radians.
//
// Validity: the series spans a box of hull-form ratios (check_hull lists the ones outside it)
// and Froude numbers up to the upright table's last node. Beyond that node the regression says
// nothing: in_range() is false there, and the 4-DOF boat stops a run that goes so fast. The heel
// table ends at a lower Fn (0.55): above it the heel correction is held at its last value, a
// clamp recorded in docs/model-notes.md. A regression value below zero (it dips a little under
// zero at Fn 0.15) is taken as zero: wave-making does not push a hull forward.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "leeway/boat/param_spec.hpp"
#include "leeway/core/interp.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::boat::dsyhs {

// The canoe body as the regressions describe it.
struct Hull {
  double L_WL;     // waterline length (m)
  double B_WL;     // waterline beam (m)
  double T_c;      // canoe-body draft (m)
  double V_c;      // canoe-body displaced volume (m^3)
  double LCB_fpp;  // longitudinal centre of buoyancy, fraction of L_WL aft of the forward perpendicular (-)
  double LCF_fpp;  // longitudinal centre of flotation, the same (-)
  double C_p;      // prismatic coefficient (-)
  double C_m;      // midship-section coefficient (-)
  double A_w;      // waterplane area (m^2)
};

// Keuning and Katgert's a0..a7 at each tabulated Froude number.
struct UprightTable {
  std::vector<double> Fn;
  std::array<std::vector<double>, 8> a;
};
// Keuning and Sonnenberg's u0..u5 of the change at 20 deg of heel.
struct HeelTable {
  std::vector<double> Fn;
  std::array<std::vector<double>, 6> u;
};

// From CSV (embedded name or path): columns Fn,a0..a7 and Fn,u0..u5. Throws InputError naming the
// file for a missing column or a Froude grid that does not start at 0 and increase.
UprightTable read_upright_table(const std::string& path);
HeelTable read_heel_table(const std::string& path);

// A hull-form ratio of the series and where it lies.
struct RatioCheck {
  std::string name;  // e.g. "L_WL/B_WL"
  double value, min, max;
  bool inside() const { return value >= min && value <= max; }
};
// Every ratio the two regressions are fitted over (Keuning and Katgert 2008, their Table 1; the
// bounds as ydeos_hydrodynamics carries them), with the hull's value.
std::vector<RatioCheck> hull_ratios(const Hull& h);
// The ratios outside the series, as one sentence ("L_WL/B_WL = 6.1 outside [2.73, 5.88]; ..."),
// empty when the hull lies inside.
std::string outside_series(const Hull& h);

// Rr / (V_c rho g) of the upright hull at the table's i-th Froude number (eq of Keuning and
// Katgert 2008), not clamped: what a hand calculation from the table gives.
double upright_coefficient_at_node(const UprightTable& t, const Hull& h, std::size_t i);
// dRr(20 deg) / (V_c rho g) at the heel table's i-th Froude number, not clamped.
double heel_coefficient_at_node(const HeelTable& t, const Hull& h, std::size_t i);
// The heel dependence of Keuning and Sonnenberg: dRr(phi) = dRr(20 deg) * 6 |phi|^1.7.
double heel_factor(double phi_rad);

// The resistance curves of one hull, tabulated once in newtons against Froude number.
class Resistance {
 public:
  Resistance() = default;
  // Throws InputError when the hull lies outside the series (naming every ratio out of range).
  Resistance(const Hull& h, const UprightTable& upright, const HeelTable& heel, double rho_w, double g);

  double froude(double speed) const { return std::abs(speed) * inv_sqrt_gL_; }
  double max_froude() const { return upright_.nodes().back(); }
  bool in_range(double speed) const { return froude(speed) <= max_froude(); }
  // Upright residuary resistance (N, >= 0) at |speed|; linear between table nodes, the last
  // node's value beyond it (the boat stops such runs: in_range).
  double upright(double speed) const;
  // The change at heel phi (N, >= 0 below Fn 0.55, held at the 0.55 value above).
  double heel_delta(double speed, double phi_rad) const;
  // Both, as the surge force on the hull: opposite to the speed through the water (N).
  double surge_force(double speed, double phi_rad) const;

 private:
  core::Grid upright_, heel_;
  std::vector<double> upright_N_, heel20_N_;
  double inv_sqrt_gL_ = 0.0;
};

// What a boat preset says of its residuary resistance ([boat.residuary]): the model, the hull
// form beyond what the boat already gives (L_WL, B_WL and T_c are the boat's L_WL, B_hull and
// T_hull) and the two tables.
struct Options {
  bool on = false;   // model = "dsyhs"; "none" (the default) leaves the hull to its friction
  double V_c = 0.0;      // canoe-body displaced volume (m^3)
  double LCB_fpp = 0.0;  // (-), as Hull
  double LCF_fpp = 0.0;  // (-)
  double C_p = 0.0;      // (-)
  double C_m = 0.0;      // (-)
  double A_w = 0.0;      // waterplane area (m^2)
  std::string upright_table, heel_table;
};

// The [boat.residuary] section: model = "none" or "dsyhs"; with "dsyhs" every other key is
// required (V_c, LCB_fpp, LCF_fpp, C_p, C_m, A_w, upright_table, heel_table). Unknown keys are
// refused.
Options read_options(core::ParamReader& r);
// The keys of that section as `leeway boats wille4dof` lists them ("residuary.KEY"); the text
// keys (model, the two tables) have no numeric range: NaN min and max.
std::vector<ParamInfo> option_info();

// The hull of `o` on a boat of waterline length, beam and canoe draft L_WL, B_WL, T_c.
Hull hull_of(const Options& o, double L_WL, double B_WL, double T_c);
// Its curves, the tables read from their files. Throws InputError as Resistance does.
Resistance make_resistance(const Options& o, double L_WL, double B_WL, double T_c, double rho_w, double g);

}  // namespace leeway::boat::dsyhs
