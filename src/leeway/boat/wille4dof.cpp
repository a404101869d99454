#include "leeway/boat/wille4dof.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "leeway/actuator/first_order_lag.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/atan2.hpp"
#include "leeway/core/csv_table.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/core/interp.hpp"
#include "leeway/foil/friction.hpp"

namespace leeway::boat::wille4dof {

using core::Vec2;
using core::Vec4;

namespace {

constexpr double kDivergedSpeed = 100.0;  // (m/s)

using S = ParamSpec<Params>;
const std::array kSpecs = {
    S{"rho_w", &Params::rho_w, 900, 1100, "kg/m^3", false, "sea water density"},
    S{"rho_a", &Params::rho_a, 0.5, 2, "kg/m^3", false, "air density"},
    S{"g", &Params::g, 9, 10.5, "m/s^2", false, "gravity"},
    S{"nu_w", &Params::nu_w, 1e-7, 1e-5, "m^2/s", false, "kinematic viscosity of water"},
    S{"nu_a", &Params::nu_a, 1e-6, 1e-4, "m^2/s", false, "kinematic viscosity of air"},
    S{"h1", &Params::h1, 0.1, 100, "m", false, "sail centre of effort above CO"},
    S{"h2", &Params::h2, 0.0, 20, "m", false, "keel centre of effort below CO"},
    S{"h3", &Params::h3, 0.0, 20, "m", false, "rudder centre of effort below CO"},
    S{"l1", &Params::l1, -50, 50, "m", false, "-x' of the mast"},
    S{"l2", &Params::l2, 0.0, 50, "m", false, "mast to sail centre of effort along the boom"},
    S{"l3", &Params::l3, -50, 50, "m", false, "-x' of the keel centre of effort"},
    S{"l4", &Params::l4, -50, 50, "m", false, "-x' of the rudder centre of effort"},
    S{"A_s", &Params::A_s, 0.0, 5000, "m^2", false, "sail area"},
    S{"A_k", &Params::A_k, 1e-3, 500, "m^2", false, "keel area"},
    S{"A_r", &Params::A_r, 1e-3, 100, "m^2", false, "rudder area"},
    S{"Asp_k", &Params::Asp_k, 0.1, 50, "-", false, "keel aspect ratio"},
    S{"Asp_r", &Params::Asp_r, 0.1, 50, "-", false, "rudder aspect ratio"},
    S{"tc_k", &Params::tc_k, 0.0, 0.5, "-", false, "keel thickness ratio"},
    S{"tc_r", &Params::tc_r, 0.0, 0.5, "-", false, "rudder thickness ratio"},
    S{"S_H", &Params::S_H, 0.0, 5000, "m^2", false, "hull wetted surface"},
    S{"L_WL", &Params::L_WL, 0.5, 200, "m", false, "waterline length"},
    S{"k", &Params::k, 0.0, 2, "-", false, "hull form factor"},
    S{"T_hull", &Params::T_hull, 0.0, 10, "m", false, "canoe-body draft amidships"},
    S{"B_hull", &Params::B_hull, 0.01, 50, "m", false, "waterline beam amidships"},
    S{"d_l11", &Params::d_l11, 0.0, 1e7, "kg/s", false, "linear surge damping"},
    S{"d_l22", &Params::d_l22, 0.0, 1e7, "kg/s", false, "linear sway damping"},
    S{"d_l66", &Params::d_l66, 0.0, 1e9, "kg m^2/s", false, "linear yaw damping"},
    S{"B_F0", &Params::B_F0, 0.0, 1e9, "kg m^2/s", false, "roll friction damping at rest"},
    S{"B_L", &Params::B_L, 0.0, 1e9, "kg m", false, "roll lift damping"},
    S{"omega_roll_n", &Params::omega_roll_n, 0.01, 100, "rad/s", false, "natural roll frequency"},
    S{"GM_t", &Params::GM_t, 0.01, 100, "m", false, "transverse metacentric height"},
    S{"m", &Params::m, 1.0, 1e8, "kg", false, "mass"},
    S{"I_xx", &Params::I_xx, 1e-3, 1e12, "kg m^2", false, "roll inertia"},
    S{"I_zz", &Params::I_zz, 1e-3, 1e12, "kg m^2", false, "yaw inertia"},
    S{"I_xz", &Params::I_xz, -1e12, 1e12, "kg m^2", false, "product of inertia"},
    S{"X_udot", &Params::X_udot, -1e8, 0, "kg", false, "surge added mass derivative"},
    S{"Y_vdot", &Params::Y_vdot, -1e8, 0, "kg", false, "sway added mass derivative"},
    S{"Y_pdot", &Params::Y_pdot, -1e9, 1e9, "kg m", false, "sway-roll added mass"},
    S{"Y_rdot", &Params::Y_rdot, -1e9, 1e9, "kg m", false, "sway-yaw added mass"},
    S{"K_pdot", &Params::K_pdot, -1e12, 0, "kg m^2", false, "roll added inertia derivative"},
    S{"K_rdot", &Params::K_rdot, -1e12, 1e12, "kg m^2", false, "roll-yaw added inertia"},
    S{"N_rdot", &Params::N_rdot, -1e12, 0, "kg m^2", false, "yaw added inertia derivative"},
    S{"sigma_sat_deg", &Params::sigma_sat, 0.0, 90, "deg", true, "rudder limit"},
    S{"lambda_sat_deg", &Params::lambda_sat, 0.0, 180, "deg", true, "boom limit"},
    S{"T_sigma", &Params::T_sigma, 1e-3, 100, "s", false, "rudder time constant"},
    S{"T_lambda", &Params::T_lambda, 1e-3, 100, "s", false, "sail time constant"},
    S{"capsize_roll_deg", &Params::capsize_roll, 1.0, 90, "deg", true,
      "roll at which a run stops as capsized"},
};

foil::Foil make_foil(const std::string& table, double area, double aspect, double tc, bool viscous) {
  foil::FoilGeometry g;
  g.area = area;
  g.aspect_ratio = aspect;
  g.thickness_ratio = tc;
  g.viscous_drag = viscous;
  return {foil::FoilTable::from_data_file(table), g};
}

// The 2-D cross-flow drag coefficient against B/(2T) (Hoerner), from its CSV file.
core::Table1D hoerner_table(const std::string& path) {
  const auto csv = core::parse_csv(core::read_data_file(path), path);
  return core::Table1D(csv.column("B_over_2T"), csv.column("CD_2D"), "Hoerner table");
}

// The generalised force [X, Y, K, N] of a horizontal force (Fx, Fy) acting at body position
// (x', y', z').
Vec4 foil_wrench(double Fx, double Fy, double x, double y, double z) {
  // r x F with F = (Fx, Fy, 0): roll moment y*0 - z*Fy, yaw moment x*Fy - y*Fx.
  return {Fx, Fy, -z * Fy, x * Fy - y * Fx};
}

}  // namespace

std::span<const ParamSpec<Params>> param_specs() { return kSpecs; }

Params read_params(core::ParamReader& r) {
  Params p{};
  boat::read_params(p, param_specs(), r);
  // Each table is read once here, so that a broken one is reported with the key that names it.
  const auto table = [&](const char* key, auto&& load) {
    const std::string path = r.data_file(key);
    try {
      load(path);
    } catch (const core::InputError& e) {
      throw core::InputError(fmt::format("{}: {} = \"{}\": {}", r.where(key), r.dotted(key), path, e.what()));
    }
    return path;
  };
  const auto foil_table = [](const std::string& path) { foil::FoilTable::from_data_file(path); };
  p.keel_table = table("keel_table", foil_table);
  p.rudder_table = table("rudder_table", foil_table);
  p.sail_table = table("sail_table", foil_table);
  p.hoerner_table = table("hoerner_table", [](const std::string& path) { hoerner_table(path); });
  p.residuary = dsyhs::read_options(*r.section("residuary"));
  // What only the whole set of parameters decides (the mass matrix must be positive definite) is
  // found by building the model once, and reported where [boat] was written.
  try {
    (void)Model{p};
  } catch (const core::InputError& e) {
    throw core::InputError(fmt::format("{}: {}", r.where(""), e.what()));
  }
  return p;
}

Vec4 Forces::total() const {
  return sail.F + keel.F + rudder.F - C_RB_nu - C_A_nu_r - D - g;  // eq 3
}

Model::Model(Params params) : p_(std::move(params)) {
  validate_params<Params>(p_, kSpecs);
  sail_ = make_foil(p_.sail_table, p_.A_s, foil::FoilGeometry{}.aspect_ratio, 0.0, false);
  keel_ = make_foil(p_.keel_table, p_.A_k, p_.Asp_k, p_.tc_k, true);
  rudder_ = make_foil(p_.rudder_table, p_.A_r, p_.Asp_r, p_.tc_r, true);

  const core::Table1D cd = hoerner_table(p_.hoerner_table);
  hull_ = {p_.L_WL, p_.T_hull, p_.T_hull > 0 ? cd(p_.B_hull / (2.0 * p_.T_hull)) : 0.0};

  const core::Mat4 M_RB{{p_.m, 0, 0, 0},  // eq 7
                        {0, p_.m, 0, 0},
                        {0, 0, p_.I_xx, -p_.I_xz},
                        {0, 0, -p_.I_xz, p_.I_zz}};
  const core::Mat4 M_A = -core::Mat4{{p_.X_udot, 0, 0, 0},  // eq 8
                                     {0, p_.Y_vdot, p_.Y_pdot, p_.Y_rdot},
                                     {0, p_.Y_pdot, p_.K_pdot, p_.K_rdot},
                                     {0, p_.Y_rdot, p_.K_rdot, p_.N_rdot}};
  M_ = M_RB + M_A;
  Eigen::LLT<core::Mat4> llt(M_);
  if (llt.info() != Eigen::Success)
    throw core::InputError(fmt::format(
        "boat parameters: M_RB + M_A is not positive definite (m = {}, I_xx = {}, I_zz = {}, I_xz = {}, "
        "X_udot = {}, Y_vdot = {}, Y_pdot = {}, Y_rdot = {}, K_pdot = {}, K_rdot = {}, N_rdot = {}): "
        "check the inertias and added-mass terms of the boat or of [controller.model]",
        p_.m, p_.I_xx, p_.I_zz, p_.I_xz, p_.X_udot, p_.Y_vdot, p_.Y_pdot, p_.Y_rdot, p_.K_pdot,
        p_.K_rdot, p_.N_rdot));
  M_inv_ = llt.solve(core::Mat4::Identity());
  hull_reynolds_per_speed_ = p_.L_WL / p_.nu_w;
  roll_friction_speed_factor_ = 4.1 / (p_.omega_roll_n * p_.L_WL);
  if (p_.residuary.on)
    residuary_ = dsyhs::make_resistance(p_.residuary, p_.L_WL, p_.B_hull, p_.T_hull, p_.rho_w, p_.g);
}

Vec2 relative_velocity(const State& s, const env::EnvSample& e) {
  return relative_velocity(s, core::earth_to_body(s.psi, s.phi, e.current_n));
}

Vec2 relative_velocity(const State& s, const Vec2& current_b) { return Vec2{s.u, s.v} - current_b; }  // eq 5

namespace {

// What eqs 21-36 need of one foil once its inflow is known. The sail (eqs 26-29) and the keel
// and rudder (eqs 30-36) differ only in the data: the sign that turns the inflow angle into the
// angle of attack, the chord's own angle and where the centre of effort sits.
struct FoilInflow {
  const foil::Foil* foil;
  double rho, nu;      // fluid density (kg/m^3) and kinematic viscosity (m^2/s)
  double area;         // planform area (m^2)
  Vec2 V;              // inflow in the body frame (m/s): eq 26, 30 or 34
  double side;         // +1: alpha = beta - chord_angle + pi (eq 28); -1: chord_angle - beta + pi (eqs 32, 35)
  double chord_angle;  // the chord's angle to the hull: lambda (sail), 0 (keel), sigma (rudder) (rad)
  double x, y, z;      // centre of effort in the body frame (m)
};

// Eqs 21-36 for several foils side by side: every foil takes each step before any takes the
// next, so the processor overlaps their independent chains (norm, atan2, log of Re, table
// lookup). The same foils one after the other made an RK4 step take about a third longer
// (docs/performance.md).
template <std::size_t N>
std::array<FoilLoad, N> foil_loads(const std::array<FoilInflow, N>& in) {
  std::array<FoilLoad, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i].V = in[i].V.norm();
  for (std::size_t i = 0; i < N; ++i) out[i].beta = core::fast_atan2(in[i].V.y(), in[i].V.x());  // eqs 27, 31
  for (std::size_t i = 0; i < N; ++i)
    out[i].alpha = core::wrap_pi(in[i].side * (out[i].beta - in[i].chord_angle) + core::kPi);  // eqs 28, 32, 35
  std::array<double, N> ln_re;
  for (std::size_t i = 0; i < N; ++i) ln_re[i] = in[i].foil->ln_reynolds(out[i].V, in[i].nu);
  std::array<foil::Coefficients, N> c;
  for (std::size_t i = 0; i < N; ++i) c[i] = in[i].foil->coefficients_ln(out[i].alpha, ln_re[i]);
  for (std::size_t i = 0; i < N; ++i) {
    const FoilInflow& f = in[i];
    const auto ld = foil::lift_drag(c[i], f.rho, f.area, out[i].V);  // eqs 21-22
    out[i].lift = ld.lift;
    out[i].drag = ld.drag;
    // Drag along the inflow, lift across it: with cos beta = V_x / |V| and sin beta = V_y / |V|,
    // q C cos beta = (rho A |V| / 2) C V_x, so neither a division nor a special case at |V| = 0.
    const double k = 0.5 * f.rho * f.area * out[i].V;
    const double kl = k * c[i].cl, kd = k * c[i].cd;
    // Sail (side +1, eq 29): X = -L sin beta + D cos beta, Y = L cos beta + D sin beta.
    // Keel and rudder (side -1, eqs 33, 36): X = L sin beta + D cos beta, Y = -L cos beta + D sin beta.
    const double Fx = kd * f.V.x() - f.side * (kl * f.V.y());
    const double Fy = f.side * (kl * f.V.x()) + kd * f.V.y();
    out[i].F = foil_wrench(Fx, Fy, f.x, f.y, f.z);
  }
  return out;
}

// Eq 26 with the wind already in the body frame (J_2D^T V_w). The centre of effort sits at
// x' = -(l1 + l2 cos lambda), y' = -l2 sin lambda, z' = -h1: r x F gives eq 29's roll h1 S_y'
// and yaw S_x' l2 sin(lambda) - S_y' (l1 + l2 cos lambda). Inline, as deriv_from: with
// rederive_for_command as their second caller GCC called both out of line in every RK4 stage
// (0.8 % more instructions in a close_hauled_pd run).
inline FoilInflow sail_inflow(const Model& m, const State& s, double lambda_dot, const Vec2& wind_b) {
  const Params& P = m.params();
  const double sl = std::sin(s.lambda), cl = std::cos(s.lambda);
  const Vec2 V_ws = wind_b - Vec2{s.u, s.v} -
                    Vec2{s.r * P.l2 * sl, -s.r * (P.l1 + P.l2 * cl) + s.p * P.h1} -
                    Vec2{lambda_dot * P.l2 * sl, -lambda_dot * P.l2 * cl};  // eq 26
  return {&m.sail(), P.rho_a, P.nu_a, P.A_s, V_ws, 1.0, s.lambda, -(P.l1 + P.l2 * cl), -P.l2 * sl, -P.h1};
}

// Eqs 30 and 34: the keel and the rudder at x' = -l, z' = h, the rudder's chord at sigma (roll
// moment h (L cos - D sin), yaw l (L cos - D sin)).
FoilInflow underwater_inflow(const Model& m, const foil::Foil& foil, double area, const State& s,
                             const Vec2& nu_r, double l, double h, double chord_angle) {
  const Params& P = m.params();
  const Vec2 V = -nu_r - Vec2{0.0, -s.r * l - s.p * h};  // eqs 30, 34
  return {&foil, P.rho_w, P.nu_w, area, V, -1.0, chord_angle, -l, 0.0, h};
}

FoilInflow keel_inflow(const Model& m, const State& s, const Vec2& nu_r) {
  const Params& P = m.params();
  return underwater_inflow(m, m.keel(), P.A_k, s, nu_r, P.l3, P.h2, 0.0);
}

FoilInflow rudder_inflow(const Model& m, const State& s, const Vec2& nu_r) {
  const Params& P = m.params();
  return underwater_inflow(m, m.rudder(), P.A_r, s, nu_r, P.l4, P.h3, s.sigma);
}

FoilLoad load_of(const FoilInflow& in) { return foil_loads<1>({in})[0]; }

// The boom's lag rate toward the command's setpoint (section 2.1), the one way the forces depend
// on the command.
double boom_rate(const Params& P, const State& s, const Command& c) {
  return actuator::FirstOrderLag{P.T_lambda, P.lambda_sat}.rate(s.lambda, c.sail_rad);
}

}  // namespace

FoilLoad sail_load(const Model& m, const State& s, double lambda_dot, const env::EnvSample& e) {
  return sail_load(m, s, lambda_dot, core::earth_to_body(s.psi, s.phi, e.wind_n));
}

FoilLoad sail_load(const Model& m, const State& s, double lambda_dot, const Vec2& wind_b) {
  return load_of(sail_inflow(m, s, lambda_dot, wind_b));
}

FoilLoad keel_load(const Model& m, const State& s, const Vec2& nu_r) {
  return load_of(keel_inflow(m, s, nu_r));
}

FoilLoad rudder_load(const Model& m, const State& s, const Vec2& nu_r) {
  return load_of(rudder_inflow(m, s, nu_r));
}

Vec4 added_mass_coriolis(const Params& P, const Vec2& nu_r, double p, double r) {
  const double u_r = nu_r.x(), v_r = nu_r.y();
  const double a = P.Y_vdot * v_r + P.Y_pdot * p + P.Y_rdot * r;
  // eq 10 times nu_r = (u_r, v_r, p, r)
  return {a * r, -P.X_udot * u_r * r, 0.0, -a * u_r + P.X_udot * u_r * v_r};
}

Vec4 hull_damping(const Model& m, const Vec2& nu_r, double p, double r) {
  const Params& P = m.params();
  const double u_r = nu_r.x(), v_r = nu_r.y();
  const double Rn = std::abs(u_r) * m.hull_reynolds_per_speed();
  const double D_qX = 0.5 * P.rho_w * P.S_H * (1.0 + P.k) * foil::ittc_friction(Rn) *
                      std::abs(u_r) * u_r;  // eqs 15-16
  const CrossFlowForces cf = cross_flow(m.hull(), P.rho_w, v_r, r);  // eqs 17-18
  // Eq 19, read with 1 + 4.1 u_r / (omega L_WL) (the paper prints L_WL + ...).
  const double D_qK = P.B_F0 * (1.0 + m.roll_friction_speed_factor() * u_r) * p + P.B_L * p * u_r;
  const Vec4 D_l_nu{P.d_l11 * u_r, P.d_l22 * v_r, 0.0, P.d_l66 * r};  // eq 13
  return D_l_nu + Vec4{D_qX, cf.Y, D_qK, cf.N};                       // eq 12
}

namespace {

// Each attitude angle's trigonometry once, for the wind's height, the current, the wind, eq 4
// and eq 20.
struct Attitude {
  double cos_psi, sin_psi, cos_phi, sin_phi;
};
Attitude attitude(const State& s) {
  return {std::cos(s.psi), std::sin(s.psi), std::cos(s.phi), std::sin(s.phi)};
}

Forces forces_at(const Model& m, const State& s, const Command& c, const env::EnvSample& e,
                 const Attitude& a) {
  const Params& P = m.params();
  Forces f;
  const double cos_psi = a.cos_psi, sin_psi = a.sin_psi, cos_phi = a.cos_phi, sin_phi = a.sin_phi;
  f.cos_phi = cos_phi;
  f.J << cos_psi, -sin_psi * cos_phi, sin_psi, cos_psi * cos_phi;  // eq 6
  const Eigen::Matrix2d J_T = f.J.transpose();
  f.nu_r = Vec2{s.u, s.v} - J_T * e.current_n;  // eq 5
  f.wind_b = J_T * e.wind_n;
  f.lambda_dot = boom_rate(P, s, c);
  const auto loads = foil_loads<3>({sail_inflow(m, s, f.lambda_dot, f.wind_b),
                                    keel_inflow(m, s, f.nu_r), rudder_inflow(m, s, f.nu_r)});
  f.sail = loads[0];
  f.keel = loads[1];
  f.rudder = loads[2];
  f.C_RB_nu = {-P.m * s.v * s.r, P.m * s.u * s.r, 0.0, 0.0};  // eq 9 (see model-notes)
  f.C_A_nu_r = added_mass_coriolis(P, f.nu_r, s.p, s.r);
  f.D = hull_damping(m, f.nu_r, s.p, s.r);
  // Residuary resistance along the hull's axis through the water, with its heel correction.
  if (const dsyhs::Resistance* rr = m.residuary()) f.D[0] -= rr->surge_force(f.nu_r.x(), s.phi);
  const double nabla = m.displacement();
  f.g = {0.0, 0.0, P.rho_w * P.g * nabla * P.GM_t * sin_phi * cos_phi, 0.0};  // eq 20
  return f;
}

// Inline: see sail_inflow.
inline StateDot deriv_from(const Model& m, const State& s, const Command& c, const Forces& f) {
  const Params& P = m.params();
  // Eq 3 with nu_r_dot = nu_dot (constant current): (M_RB + M_A) nu_dot = total.
  const Vec4 nu_dot = m.mass_inverse() * f.total();
  const Vec2 eta_dot = f.J * Vec2{s.u, s.v};  // eq 4
  StateDot d;
  d.x = eta_dot.x();
  d.y = eta_dot.y();
  d.phi = s.p;
  d.psi = f.cos_phi * s.r;
  d.u = nu_dot[0];
  d.v = nu_dot[1];
  d.p = nu_dot[2];
  d.r = nu_dot[3];
  d.sigma = actuator::FirstOrderLag{P.T_sigma, P.sigma_sat}.rate(s.sigma, c.rudder_rad);
  d.lambda = f.lambda_dot;
  return d;
}

}  // namespace

Forces forces(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  return forces_at(m, s, c, e, attitude(s));
}

StateDot deriv(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  return deriv_from(m, s, c, forces(m, s, c, e));
}

StateDot deriv(const Model& m, const State& s, const Command& c, const env::Environment& env, double t) {
  const Attitude a = attitude(s);
  const env::EnvSample e = env.sample(t, m.params().h1 * a.cos_phi);  // eq 42, as wind_height
  return deriv_from(m, s, c, forces_at(m, s, c, e, a));
}

double wind_height(const Model& m, const State& s) { return m.params().h1 * std::cos(s.phi); }

std::vector<double> wind_heights(const Model& m) {
  const Params& P = m.params();
  const double lo = P.h1 * std::cos(P.capsize_roll), hi = P.h1;
  constexpr int kNodes = 5;
  std::vector<double> h;
  for (int i = 0; i < kNodes; ++i) h.push_back(lo + (hi - lo) * i / (kNodes - 1));
  return h;
}

Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e) {
  Derivative k;
  return observe(m, t, s, c, e, k);
}

void rederive_for_command(const Model& m, const State& s, const Command& c, Derivative& k) {
  // The sail alone, as foil_loads<3> computes it beside the keel and rudder in forces_at: the
  // same arithmetic per foil, so the same bits.
  if (const double lambda_dot = boom_rate(m.params(), s, c);
      std::bit_cast<std::uint64_t>(lambda_dot) != std::bit_cast<std::uint64_t>(k.f.lambda_dot)) {
    k.f.lambda_dot = lambda_dot;
    k.f.sail = load_of(sail_inflow(m, s, lambda_dot, k.f.wind_b));
  }
  k.d = deriv_from(m, s, c, k.f);
}

Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e, Derivative& k) {
  Observation o;
  o.t_s = t;
  o.north_m = s.x;
  o.east_m = s.y;
  o.heading_rad = core::wrap_2pi(s.psi);
  k.f = forces(m, s, c, e);
  k.d = deriv_from(m, s, c, k.f);  // deriv(m, s, c, e)
  // The derivative's trigonometry serves the rest, to the bit what J_2D(psi, phi) and
  // earth_to_body(psi, phi, .) compute from the same cosines and sines.
  const double cos_psi = k.f.J(0, 0), sin_psi = k.f.J(1, 0), cos_phi = k.f.cos_phi;
  const Vec2 ground{k.d.x, k.d.y};  // eq 4: J_2D (u, v)
  o.speed_over_ground_mps = ground.norm();
  // eqs 44-45: chi = psi + atan2(v cos phi, u), the direction of the ground velocity
  o.course_rad = core::wrap_2pi(std::atan2(ground.y(), ground.x()));
  o.surge_mps = s.u;
  o.surge_accel_mps2 = k.d.u;
  o.sway_mps = s.v;
  const Vec2 nu_r = relative_velocity(s, core::earth_to_body(cos_psi, sin_psi, cos_phi, e.current_n));
  o.surge_water_mps = nu_r.x();
  o.sway_water_mps = nu_r.y();
  o.roll_rad = s.phi;
  o.roll_rate_rps = s.p;
  o.yaw_rate_rps = s.r;
  const Vec2 app = core::earth_to_body(cos_psi, sin_psi, cos_phi, e.wind_n) - Vec2{s.u, s.v};
  o.apparent_wind_speed_mps = app.norm();
  o.apparent_wind_angle_rad = std::atan2(-app.y(), -app.x());
  o.true_wind_speed_mps = e.wind_n.norm();
  o.true_wind_from_rad = core::wrap_2pi(std::atan2(-e.wind_n.y(), -e.wind_n.x()));
  o.rudder_rad = s.sigma;
  o.sail_rad = s.lambda;
  return o;
}

std::string check(const Model& m, const State& s) {
  // Far beyond any capsize, or faster than any sailing boat: the integration has diverged.
  if (std::abs(s.phi) > core::kPi || std::hypot(s.u, s.v) > kDivergedSpeed)
    return fmt::format("the state diverged (roll {:.3g} deg, speed {:.3g} m/s): try a smaller run.dt_s",
                       core::rad2deg(s.phi), std::hypot(s.u, s.v));
  if (std::abs(s.phi) > m.params().capsize_roll)
    return fmt::format("capsized: roll {:.1f} deg exceeds the limit of {:.1f} deg",
                       core::rad2deg(s.phi), core::rad2deg(m.params().capsize_roll));
  if (const dsyhs::Resistance* rr = m.residuary(); rr && !rr->in_range(s.u))
    return fmt::format("surge {:.2f} m/s is Froude number {:.3f}, beyond the residuary-resistance table (Fn <= {:g})",
                       s.u, rr->froude(s.u), rr->max_froude());
  return {};
}

void check_start_state(const Model& m, const State& s) {
  const Params& P = m.params();
  const auto check = [](double v, double limit, const char* field, const char* limit_key) {
    if (!(std::abs(v) <= limit + 1e-12))
      throw core::InputError(fmt::format("state: {} = {:g} rad ({:g} deg) is outside the boat's range [-{:g}, {:g}] deg "
                                         "(boat.{})",
                                         field, v, core::rad2deg(v), core::rad2deg(limit), core::rad2deg(limit),
                                         limit_key));
  };
  check(s.sigma, P.sigma_sat, "rudder_rad", "sigma_sat_deg");
  check(s.lambda, P.lambda_sat, "sail_rad", "lambda_sat_deg");
}

State initial_state(const Model& m, const InitialConditions& ic, const core::Vec2&) {
  const Params& P = m.params();
  check_actuator_start(ic.rudder_rad, P.sigma_sat, ic.sail_rad, P.lambda_sat, "sigma_sat_deg", "lambda_sat_deg");
  if (std::abs(ic.roll_rad) > P.capsize_roll)
    throw core::InputError(fmt::format("initial.roll_deg = {:g} is beyond the boat's capsize limit of {:g} deg (boat.capsize_roll_deg)",
                                       core::rad2deg(ic.roll_rad), core::rad2deg(P.capsize_roll)));
  return {ic.north_m,  ic.east_m,        ic.roll_rad,     ic.heading_rad, ic.surge_mps,
          ic.sway_mps, ic.roll_rate_rps, ic.yaw_rate_rps, ic.rudder_rad,  ic.sail_rad};
}

ForceBreakdown force_breakdown(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  const Forces f = forces(m, s, c, e);
  ForceBreakdown b;
  b.n_dof = 4;
  b.dofs = {{{"surge", "N"}, {"sway", "N"}, {"roll", "N_m"}, {"yaw", "N_m"}}};
  const auto add = [&](const char* name, const Vec4& v) { b.add(name, {v[0], v[1], v[2], v[3]}); };
  add("sail", f.sail.F);
  add("keel", f.keel.F);
  add("rudder", f.rudder.F);
  add("hull_damping", -f.D);
  add("restoring", -f.g);
  add("coriolis_rigid_body", -f.C_RB_nu);
  add("coriolis_added_mass", -f.C_A_nu_r);
  return b;
}

namespace {
constexpr std::array<StateField, 10> kStateFields = {{
    {"north_m", "x: north in n"},
    {"east_m", "y: east in n"},
    {"roll_rad", "phi: roll, + heeling to starboard"},
    {"heading_rad", "psi: heading, clockwise from north"},
    {"surge_mps", "u: forward body velocity over ground"},
    {"sway_mps", "v: body velocity over ground to starboard"},
    {"roll_rate_rps", "p: roll rate"},
    {"yaw_rate_rps", "r: yaw rate"},
    {"rudder_rad", "sigma: rudder angle, + turns the boat to port"},
    {"sail_rad", "lambda: boom angle, + to port"},
}};
}  // namespace

std::span<const StateField> state_fields(const Model&) { return kStateFields; }

StepLimit max_stable_step(const Model& m) {
  const Params& P = m.params();
  StepLimit fastest{std::numeric_limits<double>::infinity(), "none"};
  // Each mode names the parameters that set its rate, so that the value that made it fast (an
  // override, a preset) can be found.
  const auto consider = [&](double rate, const char* mode, const std::string& set_by) {
    if (rate > 0.0 && kRk4StabilityBound / rate < fastest.max_dt_s)
      fastest = {kRk4StabilityBound / rate, fmt::format("{} at {:.3g} 1/s (set by {})", mode, rate, set_by)};
  };
  // eq 20 linearised: K phi with K = rho g nabla GM_t acts on the roll row of M^-1.
  const double K = P.rho_w * P.g * m.displacement() * P.GM_t;
  consider(std::sqrt(K * m.mass_inverse()(2, 2)), "roll oscillation",
           fmt::format("boat.m = {:g} kg and boat.GM_t = {:g} m against boat.I_xx = {:g} kg m^2, boat.K_pdot = {:g} kg m^2",
                       P.m, P.GM_t, P.I_xx, P.K_pdot));
  // The linear damping at rest (eq 13, and eq 19's B_F0) through the mass matrix: the
  // eigenvalues of M^-1 D, real since both are symmetric and M positive definite.
  const core::Vec4 d{P.d_l11, P.d_l22, P.B_F0, P.d_l66};
  const Eigen::GeneralizedSelfAdjointEigenSolver<core::Mat4> damping(core::Mat4(d.asDiagonal()), m.mass(),
                                                                     Eigen::EigenvaluesOnly);
  consider(damping.eigenvalues().cwiseAbs().maxCoeff(), "linear hull damping",
           fmt::format("boat.d_l11 = {:g}, boat.d_l22 = {:g}, boat.B_F0 = {:g}, boat.d_l66 = {:g} through the mass matrix",
                       P.d_l11, P.d_l22, P.B_F0, P.d_l66));
  consider(1.0 / P.T_sigma, "rudder lag", fmt::format("boat.T_sigma = {:g} s", P.T_sigma));
  consider(1.0 / P.T_lambda, "sail lag", fmt::format("boat.T_lambda = {:g} s", P.T_lambda));
  return fastest;
}

}  // namespace leeway::boat::wille4dof
