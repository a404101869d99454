#pragma once
// The 4-DOF (surge, sway, roll, yaw) sailboat of paper 1 (Wille, Hassani, Sprenger), section 2:
// eqs 1-36 with the actuators of section 2.1. Symbols follow the paper.

#include <optional>
#include <span>
#include <string>

#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/command.hpp"
#include "leeway/boat/dsyhs_resistance.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/hull_crossflow.hpp"
#include "leeway/boat/initial_conditions.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/boat/param_spec.hpp"
#include "leeway/boat/step_limit.hpp"
#include "leeway/core/param_reader.hpp"
#include "leeway/core/vec.hpp"
#include "leeway/env/environment.hpp"
#include "leeway/foil/foil.hpp"

namespace leeway::boat::wille4dof {

// Appendix A of paper 1 plus the choices listed in docs/model-notes.md. SI units, radians.
struct Params {
  double rho_w;         // sea water density (kg/m^3)
  double rho_a;         // air density (kg/m^3)
  double g;             // gravity (m/s^2)
  double nu_w;          // kinematic viscosity of sea water (m^2/s)
  double nu_a;          // kinematic viscosity of air (m^2/s)
  double h1;            // height of the sail's centre of effort above CO (m)
  double h2;            // depth of the keel's centre of effort below CO (m)
  double h3;            // depth of the rudder's centre of effort below CO (m)
  double l1;            // -x' of the mast (m)
  double l2;            // boom length from mast to the sail's centre of effort (m)
  double l3;            // -x' of the keel's centre of effort (m)
  double l4;            // -x' of the rudder's centre of effort (m)
  double A_s;           // sail area (m^2)
  double A_k;           // keel area (m^2)
  double A_r;           // rudder area (m^2)
  double Asp_k;         // keel aspect ratio (-)
  double Asp_r;         // rudder aspect ratio (-)
  double tc_k;          // keel thickness ratio t_max/c (-)
  double tc_r;          // rudder thickness ratio t_max/c (-)
  double S_H;           // wetted surface of the hull (m^2)
  double L_WL;          // waterline length (m)
  double k;             // hull form factor (-)
  double T_hull;        // canoe-body draft amidships, for eqs 17-18 (m)
  double B_hull;        // waterline beam amidships, for Hoerner's C_D (m)
  double d_l11;         // linear surge damping (kg/s)
  double d_l22;         // linear sway damping (kg/s)
  double d_l66;         // linear yaw damping (kg m^2/s)
  double B_F0;          // roll friction damping at zero speed (kg m^2/s)
  double B_L;           // roll lift damping (kg m)
  double omega_roll_n;  // natural roll frequency used in eq 19 (rad/s)
  double GM_t;          // transverse metacentric height (m)
  double m;             // mass (kg)
  double I_xx;          // roll inertia (kg m^2)
  double I_zz;          // yaw inertia (kg m^2)
  double I_xz;          // product of inertia (kg m^2)
  double X_udot;        // surge added mass derivative (kg)
  double Y_vdot;        // sway added mass derivative (kg)
  double Y_pdot;        // sway force per roll acceleration (kg m)
  double Y_rdot;        // sway force per yaw acceleration (kg m)
  double K_pdot;        // roll added inertia derivative (kg m^2)
  double K_rdot;        // roll moment per yaw acceleration (kg m^2)
  double N_rdot;        // yaw added inertia derivative (kg m^2)
  double sigma_sat;     // rudder limit (rad)
  double lambda_sat;    // sail (boom) limit (rad)
  double T_sigma;       // rudder time constant (s)
  double T_lambda;      // sail time constant (s)
  double capsize_roll;  // |phi| beyond which the run stops as capsized (rad)
  // Data files (CSV): an embedded name ("data/foils/...") or a path on disk.
  std::string keel_table;    // the keel's section polar
  std::string rudder_table;  // the rudder's section polar
  std::string sail_table;    // the sail's polar
  std::string hoerner_table; // the 2-D cross-flow C_D against B/(2T)
  // [boat.residuary]: wave-making resistance in surge, off unless a preset turns it on (paper 1's
  // eq 15 is friction only). docs/model-notes.md, "Residuary resistance".
  dsyhs::Options residuary;
};

// Every numeric field of Params with its key, unit and allowed range.
std::span<const ParamSpec<Params>> param_specs();

// The [boat] section (its preset merged in): every parameter of param_specs() and the four
// table files, required.
Params read_params(core::ParamReader& r);

// The ODE state: eta (eq 1), nu (eq 2) and the actuator positions.
struct State {
  double x;       // north (m)
  double y;       // east (m)
  double phi;     // roll (rad)
  double psi;     // heading (rad)
  double u;       // surge velocity (m/s)
  double v;       // sway velocity (m/s)
  double p;       // roll rate (rad/s)
  double r;       // yaw rate (rad/s)
  double sigma;   // rudder angle (rad)
  double lambda;  // sail (boom) angle (rad)
};
using StateDot = State;

// A foil's inflow and loads at one instant.
struct FoilLoad {
  double V;      // inflow speed |V_f| (m/s)
  double beta;   // inflow angle beta_ws / beta_ck / beta_cr (rad)
  double alpha;  // angle of attack (rad)
  double lift;   // S_L / K_L / R_L (N)
  double drag;   // S_D / K_D / R_D (N)
  core::Vec4 F;  // generalised force [X, Y, K, N] (N, N, N m, N m)
};

// Every term of eq 3, each as a generalised force [X, Y, K, N] on the side where it appears.
struct Forces {
  Eigen::Matrix2d J;   // J_2D(psi, phi) of eq 6
  double cos_phi;      // cos(phi), shared with eq 4's yaw row
  core::Vec2 nu_r;     // (u_r, v_r) of eq 5 (m/s)
  core::Vec2 wind_b;   // J_2D^T V_w: the true wind in the body frame, eq 26's first term (m/s)
  FoilLoad sail;       // S, eqs 26-29
  FoilLoad keel;       // K, eqs 30-33
  FoilLoad rudder;     // R, eqs 34-36
  core::Vec4 C_RB_nu;  // C_RB(nu) nu (eq 9)
  core::Vec4 C_A_nu_r; // C_A(nu_r) nu_r (eq 10)
  core::Vec4 D;        // D(nu_r) = D_l nu_r + D_q(nu_r) (eqs 12-19)
  core::Vec4 g;        // g(eta) (eq 20)
  double lambda_dot;   // boom rate used in eq 26 (rad/s)
  // S + K + R - C_RB nu - C_A nu_r - D - g: what the mass matrix accelerates.
  core::Vec4 total() const;
};

// A derivative with the forces it came from: what observe() hands the simulator for the next
// RK4 step's first stage, and what rederive_for_command() turns into the derivative under another
// command without recomputing the terms that do not depend on it.
struct Derivative {
  StateDot d;  // deriv(m, s, c, e)
  Forces f;    // forces(m, s, c, e)
};

// The boat: validated parameters, its foils and hull, and constants derived from them.
class Model {
 public:
  using Params = wille4dof::Params;
  using State = wille4dof::State;
  using Derivative = wille4dof::Derivative;  // what observe() can keep for the simulator

  explicit Model(Params params);  // throws InputError if a parameter is out of range
  const Params& params() const { return p_; }
  const foil::Foil& sail() const { return sail_; }
  const foil::Foil& keel() const { return keel_; }
  const foil::Foil& rudder() const { return rudder_; }
  const HullCrossFlow& hull() const { return hull_; }
  const core::Mat4& mass() const { return M_; }          // M_RB + M_A (eqs 7-8)
  const core::Mat4& mass_inverse() const { return M_inv_; }
  double displacement() const { return p_.m / p_.rho_w; }  // nabla (m^3)
  double hull_reynolds_per_speed() const { return hull_reynolds_per_speed_; }  // L_WL / nu_w (s/m)
  // 4.1 / (omega L_WL) of eq 19 (s/m)
  double roll_friction_speed_factor() const { return roll_friction_speed_factor_; }
  // The residuary resistance curves, or null when the boat has none.
  const dsyhs::Resistance* residuary() const { return residuary_ ? &*residuary_ : nullptr; }

 private:
  Params p_;
  foil::Foil sail_, keel_, rudder_;
  HullCrossFlow hull_;
  core::Mat4 M_, M_inv_;
  double hull_reynolds_per_speed_ = 0.0;
  double roll_friction_speed_factor_ = 0.0;
  std::optional<dsyhs::Resistance> residuary_;
};

// Relative velocity (u_r, v_r) of eq 5.
core::Vec2 relative_velocity(const State& s, const env::EnvSample& e);
// The same with the current already in the body frame, J_2D^T V_c.
core::Vec2 relative_velocity(const State& s, const core::Vec2& current_b);

// Foil loads (eqs 25-36), each computable alone for the heading controller.
FoilLoad sail_load(const Model& m, const State& s, double lambda_dot, const env::EnvSample& e);
// The same with the true wind already in the body frame, J_2D^T V_w (eq 25).
FoilLoad sail_load(const Model& m, const State& s, double lambda_dot, const core::Vec2& wind_b);
FoilLoad keel_load(const Model& m, const State& s, const core::Vec2& nu_r);
FoilLoad rudder_load(const Model& m, const State& s, const core::Vec2& nu_r);
// C_A(nu_r) nu_r of eq 10, with the full (non-diagonal) added mass.
core::Vec4 added_mass_coriolis(const Params& p, const core::Vec2& nu_r, double p_rate, double r);
// D(nu_r) of eqs 12-19.
core::Vec4 hull_damping(const Model& m, const core::Vec2& nu_r, double p_rate, double r);

// All terms of eq 3 for state s, command c and environment e.
Forces forces(const Model& m, const State& s, const Command& c, const env::EnvSample& e);

// The state's time derivative: eq 3 solved for nu_dot, eq 4, and the actuator lags.
StateDot deriv(const Model& m, const State& s, const Command& c, const env::EnvSample& e);
// The same in the environment at time t, sampled where the sail takes its wind (eq 42): what
// the simulation integrates. The trigonometry of the attitude serves both the sampling height
// and the forces.
StateDot deriv(const Model& m, const State& s, const Command& c, const env::Environment& env, double t);

// Height above the sea at which the sail takes its wind: h1 cos(phi) (eq 42).
double wind_height(const Model& m, const State& s);
// The heights at which a run's gusts are synthesised: the sail's centre of effort from upright
// to the capsize limit.
std::vector<double> wind_heights(const Model& m);

// What the sensors report, with command c in force (for the acceleration).
Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e);
// The same, also handing back the derivative it computed for the acceleration, with its forces:
// the simulator reuses it as the next RK4 step's first stage (same state, time and sample).
Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e, Derivative& k);

// k = {deriv, forces}(m, s, c_old, e) made the same under command c, bit for bit, for any c_old:
// the forces depend on the command only through the boom's lag rate (eq 26's inflow, hence the
// sail's load), which is recomputed when it changes; then eq 3 is solved again.
void rederive_for_command(const Model& m, const State& s, const Command& c, Derivative& k);

// Empty when the state is sound; otherwise why the run must stop (capsize).
std::string check(const Model& m, const State& s);

// A state given whole to start from (Simulator::reset with a state): throws InputError, naming
// the field, for a rudder or boom beyond its limit (the actuators never go there).
void check_start_state(const Model& m, const State& s);

// The start: the shared initial conditions as this boat's state. Throws InputError for actuators
// outside their limits or a roll beyond capsize.
State initial_state(const Model& m, const InitialConditions& ic, const core::Vec2& current_n);

// The terms of eq 3 part by part in [X, Y, K, N] (surge, sway, roll, yaw), signed as they enter
// its right-hand side: sail, keel, rudder, -D (hull damping), -g (restoring), -C_RB nu and
// -C_A nu_r (rigid-body and added-mass Coriolis).
ForceBreakdown force_breakdown(const Model& m, const State& s, const Command& c, const env::EnvSample& e);

// Names and units of State's members, in order.
std::span<const StateField> state_fields(const Model& m);

// The largest stable RK4 step from the modes the parameters fix at rest: the roll oscillation
// (eq 20's restoring against the roll row of the inverse mass matrix), the linear damping of
// eqs 13 and 19 through the mass matrix, and the actuator lags. The foils' lift adds modes that
// grow with speed; at sailing speeds they are far slower than these.
StepLimit max_stable_step(const Model& m);

static_assert(BoatModel<Model>);

}  // namespace leeway::boat::wille4dof
