#pragma once
// The 3-DOF sailboat of paper 2 (Viel, Vautier, Wan, Jaulin), section 2.2, eqs 1-9, after Melin
// (2015) and Jaulin. Paper 2's letters are kept here: v is the FORWARD speed, u the LATERAL one
// (to starboard), theta the heading, omega the yaw rate. In Leeway's NED frame (x north, y east,
// theta clockwise from north) eqs 1-6 keep their printed form.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "leeway/boat/boat_group.hpp"
#include "leeway/boat/boat_model.hpp"
#include "leeway/boat/command.hpp"
#include "leeway/boat/force_breakdown.hpp"
#include "leeway/boat/initial_conditions.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/boat/param_spec.hpp"
#include "leeway/env/environment.hpp"

namespace leeway::boat::melin3dof {

// Table 1 of paper 2. SI units, radians.
struct Params {
  double p1;             // drift coefficient of the hull's wind force (kg/m)
  double p2;             // tangential friction (kg/s)
  double p3;             // angular friction (kg m)
  double p4;             // sail lift (kg/s)
  double p5;             // rudder lift (kg/s)
  double p6;             // distance to the sail's centre of effort (m)
  double p7;             // distance to the mast (m)
  double p8;             // distance to the rudder (m)
  double p9;             // mass (kg)
  double p10;            // moment of inertia (kg m^2)
  double p11;            // rudder brake coefficient (-)
  double rudder_max;     // |delta_r| <= rudder_max (rad)
  double sail_max;       // |delta_s| <= sail_max (rad)
  double wind_height_m;  // height at which the wind is sampled (m)
};

std::span<const ParamSpec<Params>> param_specs();

// The [boat] section (its preset merged in): every parameter of param_specs(), required.
Params read_params(core::ParamReader& r);

// The ODE state. Velocities are through the water (the paper has no current).
struct State {
  double x;      // north (m)
  double y;      // east (m)
  double theta;  // heading (rad)
  double v;      // forward speed (m/s)
  double u;      // lateral speed, to starboard (m/s)
  double omega;  // yaw rate (rad/s)
};
using StateDot = State;

// The apparent wind of section 2.3 as the paper writes it, in the body frame.
struct ApparentWind {
  double a_aw;    // speed (m/s)
  double psi_aw;  // direction it blows TOWARD, from the bow, + to starboard (rad)
};
// W_c,aw = [a_tw cos(psi_tw - theta) - |v|, a_tw sin(psi_tw - theta)] (section 2.3), less the
// current's body-frame components (the paper has none).
ApparentWind apparent_wind(const State& s, const env::EnvSample& e);

// The sail's angle for a sheet let out to |sheet_rad|: on the leeward side, no wider than the
// sheet, delta_s,max or eq 12's wind limit |pi - |psi_aw|| (rad).
double sail_angle(const Params& p, double sheet_rad, double psi_aw);

// The forces of eqs 7-9.
struct Forces {
  double delta_r;  // rudder and sail angles after saturation (rad)
  double delta_s;
  ApparentWind aw;   // the apparent wind of section 2.3
  double a_tw, psi_tw;  // true wind speed (m/s) and the direction it blows toward (rad)
  double g_rv, g_ru, g_s;  // eqs 7, 8, 9 (N)
};

class Model {
 public:
  using Params = melin3dof::Params;
  using State = melin3dof::State;

  explicit Model(Params params);  // throws InputError for a parameter out of range
  const Params& params() const { return p_; }

 private:
  Params p_;
};

Forces forces(const Model& m, const State& s, const Command& c, const env::EnvSample& e);
// Eqs 1-6; a current (not in the paper) carries the boat: position rates add it.
StateDot deriv(const Model& m, const State& s, const Command& c, const env::EnvSample& e);
// deriv for kGroupSize boats at once, each bit for bit deriv's: their operations are interleaved
// so that the core overlaps the boats' dependency chains (the batch simulator steps its boats in
// groups, Simulator::step_group).
std::array<StateDot, kGroupSize> deriv_group(const Model& m, const std::array<State, kGroupSize>& s,
                                            const std::array<Command, kGroupSize>& c,
                                            const std::array<env::EnvSample, kGroupSize>& e);
// The same in the environment at time t, sampled at wind_height (what the simulation integrates).
StateDot deriv(const Model& m, const State& s, const Command& c, const env::Environment& env, double t);
double wind_height(const Model& m, const State& s);
std::vector<double> wind_heights(const Model& m);
// What the sensors report, with command c in force: the rudder where c puts it, the sail where
// the sheet and the wind put it (the paper has no actuator dynamics), the apparent wind as
// section 2.3 computes it.
Observation observe(const Model& m, double t, const State& s, const Command& c,
                    const env::EnvSample& e);
// Empty while the state is sound; the 3-DOF boat cannot capsize, only diverge.
std::string check(const Model& m, const State& s);

// The start from the shared initial conditions: their velocities are over ground, the state's
// through the water, so the current comes off; roll is ignored (the boat has none). Throws
// InputError for actuators outside their limits.
State initial_state(const Model& m, const InitialConditions& ic, const core::Vec2& current_n);

// Eqs 4-6's forces part by part in [forward, lateral, yaw] (N, N, N m), as they enter the
// numerators: sail (g_s), rudder (g_rv, g_ru with the brake p11), hull friction (p2, p3) and
// the wind's drift on the hull (p1 a_tw^2).
ForceBreakdown force_breakdown(const Model& m, const State& s, const Command& c, const env::EnvSample& e);

// Names and units of State's members, in order.
std::span<const StateField> state_fields(const Model& m);

static_assert(BoatModel<Model>);

}  // namespace leeway::boat::melin3dof
