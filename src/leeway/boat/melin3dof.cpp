#include "leeway/boat/melin3dof.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/frames.hpp"

namespace leeway::boat::melin3dof {

namespace {

using S = ParamSpec<Params>;
const std::array kSpecs = {
    S{"p1", &Params::p1, 0.0, 100, "kg/m", false, "drift coefficient"},
    S{"p2", &Params::p2, 0.0, 1e6, "kg/s", false, "tangential friction"},
    S{"p3", &Params::p3, 0.0, 1e8, "kg m", false, "angular friction"},
    S{"p4", &Params::p4, 0.0, 1e6, "kg/s", false, "sail lift"},
    S{"p5", &Params::p5, 0.0, 1e7, "kg/s", false, "rudder lift"},
    S{"p6", &Params::p6, -50, 50, "m", false, "distance to the sail's centre of effort"},
    S{"p7", &Params::p7, -50, 50, "m", false, "distance to the mast"},
    S{"p8", &Params::p8, 0.01, 100, "m", false, "distance to the rudder"},
    S{"p9", &Params::p9, 1.0, 1e8, "kg", false, "mass"},
    S{"p10", &Params::p10, 1e-3, 1e10, "kg m^2", false, "moment of inertia"},
    S{"p11", &Params::p11, 0.0, 10, "-", false, "rudder brake coefficient"},
    S{"rudder_max_deg", &Params::rudder_max, 1, 90, "deg", true, "rudder limit"},
    S{"sail_max_deg", &Params::sail_max, 1, 180, "deg", true, "sail limit"},
    S{"wind_height_m", &Params::wind_height_m, 0.1, 100, "m", false, "wind sampling height"},
};

}  // namespace

std::span<const ParamSpec<Params>> param_specs() { return kSpecs; }

Params read_params(core::ParamReader& r) {
  Params p{};
  boat::read_params(p, param_specs(), r);
  return p;
}

Model::Model(Params params) : p_(params) { validate_params<Params>(p_, kSpecs); }

ApparentWind apparent_wind(const State& s, const env::EnvSample& e) {
  const double a_tw = e.wind_n.norm();
  const double psi_tw = std::atan2(e.wind_n.y(), e.wind_n.x());
  // Section 2.3; the paper has no current: with one, the hull also moves with the water, so its
  // body-frame components come off the wind as well.
  const core::Vec2 current_b = core::earth_to_body(s.theta, 0.0, e.current_n);
  const double Wx = a_tw * std::cos(psi_tw - s.theta) - std::abs(s.v) - current_b.x();
  const double Wy = a_tw * std::sin(psi_tw - s.theta) - current_b.y();
  return {std::hypot(Wx, Wy), std::atan2(Wy, Wx)};
}

double sail_angle(const Params& P, double sheet_rad, double psi_aw) {
  // Section 3.2: "the sail cannot hold against the wind"; eq 12's range is the sail's, set by
  // the wind, with the sheet limiting how far it opens (the sheet model of Jaulin and Melin).
  const double opening = std::min({std::abs(sheet_rad), P.sail_max, std::abs(core::kPi - std::abs(psi_aw))});
  return psi_aw > 0.0 ? -opening : opening;
}

Forces forces(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  const Params& P = m.params();
  Forces f;
  f.delta_r = std::clamp(c.rudder_rad, -P.rudder_max, P.rudder_max);
  f.aw = apparent_wind(s, e);
  f.delta_s = sail_angle(P, c.sail_rad, f.aw.psi_aw);
  f.a_tw = e.wind_n.norm();
  f.psi_tw = std::atan2(e.wind_n.y(), e.wind_n.x());
  f.g_rv = P.p5 * s.v * s.v * std::sin(f.delta_r);             // eq 7
  f.g_ru = P.p5 * s.u * std::abs(s.u) * std::cos(f.delta_r);   // eq 8
  f.g_s = P.p4 * f.aw.a_aw * std::sin(f.delta_s - f.aw.psi_aw);  // eq 9
  return f;
}

namespace {

// sin and cos of an angle that stays the same over many calls (a command is held for a whole
// control period, four RK4 stages at least): recomputed only when the angle's bits change, one
// cache per thread so that parallel runs share nothing.
struct HeldSinCos {
  std::uint64_t bits = 0;  // +0.0
  double sin = 0.0, cos = 1.0;
  void at(double a) {
    const auto b = std::bit_cast<std::uint64_t>(a);
    if (b == bits) return;
    bits = b;
    sin = std::sin(a);
    cos = std::cos(a);
  }
};
// deriv's caches, and deriv_group's, one per boat of the group, so that boats under different
// commands do not evict each other's.
thread_local std::array<HeldSinCos, 1> held_rudder, held_sheet;
thread_local std::array<HeldSinCos, kGroupSize> group_rudder, group_sheet;

// Eqs 1-9 as forces() and apparent_wind() write them, with every angle that only enters through
// its sine and cosine taken from the vector it comes from (docs/performance.md): the true wind's
// direction psi_tw only as a_tw cos(psi_tw - theta), a_tw sin(psi_tw - theta), the body-frame
// wind; psi_aw only through its sign, the comparison of eq 12 and sin/cos of delta_s - psi_aw,
// which the apparent wind vector (Wx, Wy) = a_aw (cos psi_aw, sin psi_aw) gives. One sincos (of
// theta) per call instead of six, and no atan2; equal to the angle form to rounding (checked
// against it in tests/boat/melin3dof_test.cpp).
// For N boats at once: each statement runs over the boats, with selects rather than branches
// after the sines, so the core overlaps the boats' dependency chains (sincos, sqrt, divisions);
// boat j's arithmetic is the same whatever N, so the same bits.
// The boats' states, commands and samples are read where they lie (arrays of N; copying them into
// arrays at the call kept the single boat's values on the stack).
template <std::size_t N>
void derivs(const Params& P, const State* s, const Command* c, const env::EnvSample* e, std::array<HeldSinCos, N>& rudder,
            std::array<HeldSinCos, N>& sheet, StateDot* d) {
  // The caches' values in locals: the body below then reads no thread-local storage (a call
  // each in a shared library).
  std::array<double, N> ct, st, sin_sheet, cos_sheet, sin_dr, cos_dr;
  for (std::size_t j = 0; j < N; ++j) {
    ct[j] = std::cos(s[j].theta);
    st[j] = std::sin(s[j].theta);
    sheet[j].at(std::min(std::abs(c[j].sail_rad), P.sail_max));
    rudder[j].at(std::clamp(c[j].rudder_rad, -P.rudder_max, P.rudder_max));
    sin_sheet[j] = sheet[j].sin;
    cos_sheet[j] = sheet[j].cos;
    sin_dr[j] = rudder[j].sin;
    cos_dr[j] = rudder[j].cos;
  }
  for (std::size_t j = 0; j < N; ++j) {
    const State& x = s[j];
    const double wx = e[j].wind_n.x(), wy = e[j].wind_n.y(), cx = e[j].current_n.x(), cy = e[j].current_n.y();
    const double a_tw = std::sqrt(wx * wx + wy * wy);
    const double tw_fwd = ct[j] * wx + st[j] * wy, tw_lat = ct[j] * wy - st[j] * wx;  // a_tw cos, sin(psi_tw - theta)
    // Section 2.3: the apparent wind, less the current's body-frame components.
    const double Wx = tw_fwd - std::abs(x.v) - (ct[j] * cx + st[j] * cy);
    const double Wy = tw_lat - (ct[j] * cy - st[j] * cx);
    const double a_aw = std::sqrt(Wx * Wx + Wy * Wy);
    // sail_angle(): opening = min(|sheet|, sail_max, pi - |psi_aw|), leeward (-) when psi_aw > 0.
    // pi - |psi_aw| < o  <=>  cos |psi_aw| < -cos o  <=>  Wx < -a_aw cos o; then the sail lies
    // along the wind: sin(opening) = |Wy| / a_aw, cos(opening) = -Wx / a_aw.
    const bool psi_aw_positive = Wy > 0.0 || (Wy == 0.0 && !std::signbit(Wy) && Wx < 0.0);
    const bool along_wind = Wx < -a_aw * cos_sheet[j];
    const double sin_open = along_wind ? std::abs(Wy) / a_aw : sin_sheet[j];
    const double cos_open = along_wind ? -Wx / a_aw : cos_sheet[j];
    const double sin_ds = psi_aw_positive ? -sin_open : sin_open, cos_ds = cos_open;
    const double g_rv = P.p5 * x.v * x.v * sin_dr[j];            // eq 7
    const double g_ru = P.p5 * x.u * std::abs(x.u) * cos_dr[j];  // eq 8
    const double g_s = P.p4 * (sin_ds * Wx - cos_ds * Wy);    // eq 9: p4 a_aw sin(delta_s - psi_aw)
    const double wind = P.p1 * a_tw;                          // p1 a_tw^2, one a_tw in tw_fwd/lat
    d[j].x = x.v * ct[j] - x.u * st[j] + cx;  // eq 1
    d[j].y = x.v * st[j] + x.u * ct[j] + cy;  // eq 2
    d[j].theta = x.omega;                     // eq 3
    d[j].v = (g_s * sin_ds - g_rv * P.p11 * sin_dr[j] - P.p2 * x.v * std::abs(x.v) + wind * tw_fwd) / P.p9;  // eq 4
    d[j].u = (-g_ru * P.p11 * cos_dr[j] - P.p2 * x.u * std::abs(x.u) + wind * tw_lat) / P.p9;              // eq 5
    // eq 6, read with |v|: the angular friction damps the yaw whichever way the boat moves
    d[j].omega = (g_s * (P.p6 - P.p7 * cos_ds) - g_rv * P.p8 * cos_dr[j] - P.p3 * x.omega * std::abs(x.v)) / P.p10;
  }
}

}  // namespace

StateDot deriv(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  StateDot d;
  derivs<1>(m.params(), &s, &c, &e, held_rudder, held_sheet, &d);
  return d;
}

std::array<StateDot, kGroupSize> deriv_group(const Model& m, const std::array<State, kGroupSize>& s,
                                            const std::array<Command, kGroupSize>& c,
                                            const std::array<env::EnvSample, kGroupSize>& e) {
  std::array<StateDot, kGroupSize> d;
  derivs<kGroupSize>(m.params(), s.data(), c.data(), e.data(), group_rudder, group_sheet, d.data());
  return d;
}

StateDot deriv(const Model& m, const State& s, const Command& c, const env::Environment& env, double t) {
  return deriv(m, s, c, env.sample(t, wind_height(m, s)));
}

double wind_height(const Model& m, const State&) { return m.params().wind_height_m; }

std::vector<double> wind_heights(const Model& m) { return {m.params().wind_height_m}; }

Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e) {
  const Params& P = m.params();
  Observation o;
  o.t_s = t;
  o.north_m = s.x;
  o.east_m = s.y;
  o.heading_rad = core::wrap_2pi(s.theta);
  const StateDot d = deriv(m, s, c, e);
  o.speed_over_ground_mps = std::hypot(d.x, d.y);
  o.course_rad = core::wrap_2pi(std::atan2(d.y, d.x));
  // Ground velocity in the body frame: through the water plus the current.
  const core::Vec2 current_b = core::earth_to_body(s.theta, 0.0, e.current_n);
  o.surge_mps = s.v + current_b.x();
  o.sway_mps = s.u + current_b.y();
  o.surge_accel_mps2 = d.v;
  o.surge_water_mps = s.v;
  o.sway_water_mps = s.u;
  o.yaw_rate_rps = s.omega;
  const ApparentWind aw = apparent_wind(s, e);
  o.apparent_wind_speed_mps = aw.a_aw;
  o.apparent_wind_angle_rad = core::wrap_pi(aw.psi_aw + core::kPi);  // where it comes FROM
  o.true_wind_speed_mps = e.wind_n.norm();
  o.true_wind_from_rad = core::wrap_2pi(std::atan2(-e.wind_n.y(), -e.wind_n.x()));
  o.rudder_rad = std::clamp(c.rudder_rad, -P.rudder_max, P.rudder_max);
  o.sail_rad = sail_angle(P, c.sail_rad, aw.psi_aw);
  return o;
}

std::string check(const Model&, const State& s) {
  // Faster than any sailing boat, or turning more than a full circle a second: the state has
  // diverged. Below 70 m/s in both components the speed is below 99 m/s: no hypot while sound
  // (the check runs every step).
  constexpr double kDivergedYawRate = 2.0 * core::kPi;  // rad/s
  const bool spinning = !(std::abs(s.omega) < kDivergedYawRate);
  if (std::abs(s.v) < 70.0 && std::abs(s.u) < 70.0 && !spinning) return {};
  const double speed = std::hypot(s.v, s.u);
  if (!(speed > 100.0) && !spinning) return {};
  // Astern, eq 7 as printed (g_rv = p5 v^2 sin delta_r, no sign of v) turns the rudder's brake
  // of eq 4 into a push astern that grows as v^2: with the rudder well over it outgrows the
  // friction p2 v|v| and the boat runs away at any time step (docs/model-notes.md section 8.1).
  // No sailboat drifts astern at 5 m/s: going that fast backward, it is this runaway.
  if (s.v < -5.0)
    return fmt::format("the boat ran away astern (speed {:.3g} m/s, surge {:.3g} m/s): paper 2's eq 7 as printed "
                       "makes the rudder's drag push the boat astern once it moves backward, faster than friction "
                       "holds it; a smaller run.dt_s does not help (docs/model-notes.md, section 8.1)",
                       speed, s.v);
  return fmt::format("the state diverged (speed {:.3g} m/s, yaw rate {:.3g} deg/s): try a smaller run.dt_s", speed,
                     core::rad2deg(s.omega));
}

State initial_state(const Model& m, const InitialConditions& ic, const core::Vec2& current_n) {
  const Params& P = m.params();
  check_actuator_start(ic.rudder_rad, P.rudder_max, ic.sail_rad, P.sail_max, "rudder_max_deg", "sail_max_deg");
  // A start the model cannot hold is refused rather than dropped: this boat does not roll.
  if (ic.roll_rad != 0.0 || ic.roll_rate_rps != 0.0)
    throw core::InputError(fmt::format(
        "initial.roll_deg = {:g}, initial.roll_rate_dps = {:g}: paper 2's 3-DOF boat (melin3dof) has no roll, so "
        "both must be 0 (allowed: 0); the 4-DOF boat (wille4dof) starts heeled",
        core::rad2deg(ic.roll_rad), core::rad2deg(ic.roll_rate_rps)));
  // Paper 2's letters: v forward, u lateral, through the water.
  const core::Vec2 current_b = core::earth_to_body(ic.heading_rad, 0.0, current_n);
  return {ic.north_m,
          ic.east_m,
          ic.heading_rad,
          ic.surge_mps - current_b.x(),
          ic.sway_mps - current_b.y(),
          ic.yaw_rate_rps};
}

ForceBreakdown force_breakdown(const Model& m, const State& s, const Command& c, const env::EnvSample& e) {
  const Params& P = m.params();
  const Forces f = forces(m, s, c, e);
  const double wind = P.p1 * f.a_tw * f.a_tw;
  ForceBreakdown b;
  b.n_dof = 3;
  b.dofs = {{{"surge", "N"}, {"sway", "N"}, {"yaw", "N_m"}}};
  b.add("sail", {f.g_s * std::sin(f.delta_s), 0.0, f.g_s * (P.p6 - P.p7 * std::cos(f.delta_s)), 0.0});
  b.add("rudder", {-f.g_rv * P.p11 * std::sin(f.delta_r), -f.g_ru * P.p11 * std::cos(f.delta_r),
                   -f.g_rv * P.p8 * std::cos(f.delta_r), 0.0});
  b.add("hull_friction", {-P.p2 * s.v * std::abs(s.v), -P.p2 * s.u * std::abs(s.u),
                          -P.p3 * s.omega * std::abs(s.v), 0.0});
  b.add("hull_wind", {wind * std::cos(f.psi_tw - s.theta), wind * std::sin(f.psi_tw - s.theta), 0.0, 0.0});
  return b;
}

namespace {
constexpr std::array<StateField, 6> kStateFields = {{
    {"north_m", "x: north in n"},
    {"east_m", "y: east in n"},
    {"heading_rad", "theta: heading, clockwise from north"},
    {"forward_water_mps", "v: forward speed through the water"},
    {"lateral_water_mps", "u: lateral speed through the water, to starboard"},
    {"yaw_rate_rps", "omega: yaw rate"},
}};
}  // namespace

std::span<const StateField> state_fields(const Model&) { return kStateFields; }

}  // namespace leeway::boat::melin3dof
