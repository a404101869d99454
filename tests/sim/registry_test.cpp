// A third boat and a new controller that live only in this file, registered with one line each
// (sim::registry().add), then loaded from scenario text, checked and run through the scenario
// loader and the simulator: sim/, io/ and apps/ know nothing of them.
//
// The boat is a raft: a point mass drifting under linear water drag toward the current and
// linear air drag (windage) toward the wind, so its drift has a closed form; its heading turns
// at a rate proportional to the rudder. The controller is a PI heading hold whose memory is the
// integral of the heading error and the number of updates.

#include "leeway/sim/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"
#include "support/input_error.hpp"

namespace leeway {

// ---------------------------------------------------------------------------------------------
// The raft, meeting boat::BoatModel.

namespace raft {

struct Params {
  double mass_kg;           // m (kg)
  double drag_kg_per_s;     // k_w: water drag per m/s of velocity through the water (kg/s)
  double windage_kg_per_s;  // k_a: air drag per m/s of velocity relative to the wind (kg/s)
  double turn_gain_per_s;   // g: psi_dot = -g rudder (+ rudder turns to port) (1/s)
  double wind_height_m;     // where it takes its wind (m)
};

Params read_params(core::ParamReader& r) {
  Params p;
  p.mass_kg = r.number("mass_kg", 1.0, 1e5, "kg");
  p.drag_kg_per_s = r.number("drag_kg_per_s", 0.0, 1e5, "kg/s");
  p.windage_kg_per_s = r.number("windage_kg_per_s", 0.0, 1e4, "kg/s", 0.0);
  p.turn_gain_per_s = r.number("turn_gain_per_s", 0.0, 10.0, "1/s", 0.5);
  p.wind_height_m = r.number("wind_height_m", 0.1, 100.0, "m", 1.0);
  return p;
}

// Velocities over ground in n: the raft has no hull to make body axes matter.
struct State {
  double x;    // north (m)
  double y;    // east (m)
  double psi;  // heading (rad)
  double vn;   // north velocity (m/s)
  double ve;   // east velocity (m/s)
};

class Model {
 public:
  using Params = raft::Params;
  using State = raft::State;
  explicit Model(Params p) : p_(p) {
    if (!(p_.mass_kg > 0.0)) throw core::InputError("raft: mass_kg must be positive");
  }
  const Params& params() const { return p_; }

 private:
  Params p_;
};

core::Vec2 water_force(const Model& m, const State& s, const env::EnvSample& e) {
  return m.params().drag_kg_per_s * (e.current_n - core::Vec2{s.vn, s.ve});
}
core::Vec2 air_force(const Model& m, const State& s, const env::EnvSample& e) {
  return m.params().windage_kg_per_s * (e.wind_n - core::Vec2{s.vn, s.ve});
}
core::Vec2 to_body(double psi, const core::Vec2& n) {
  return {n.x() * std::cos(psi) + n.y() * std::sin(psi), -n.x() * std::sin(psi) + n.y() * std::cos(psi)};
}

State deriv(const Model& m, const State& s, const boat::Command& c, const env::EnvSample& e) {
  const core::Vec2 a = (water_force(m, s, e) + air_force(m, s, e)) / m.params().mass_kg;
  return {s.vn, s.ve, -m.params().turn_gain_per_s * c.rudder_rad, a.x(), a.y()};
}
State deriv(const Model& m, const State& s, const boat::Command& c, const env::Environment& env, double t) {
  return deriv(m, s, c, env.sample(t, m.params().wind_height_m));
}
double wind_height(const Model& m, const State&) { return m.params().wind_height_m; }
std::vector<double> wind_heights(const Model& m) { return {m.params().wind_height_m}; }

boat::Observation observe(const Model& m, double t, const State& s, const boat::Command& c, const env::EnvSample& e) {
  boat::Observation o;
  o.t_s = t;
  o.north_m = s.x;
  o.east_m = s.y;
  o.heading_rad = core::wrap_2pi(s.psi);
  const core::Vec2 ground{s.vn, s.ve};
  o.speed_over_ground_mps = ground.norm();
  o.course_rad = core::wrap_2pi(std::atan2(s.ve, s.vn));
  const core::Vec2 gb = to_body(s.psi, ground), wb = to_body(s.psi, ground - e.current_n);
  o.surge_mps = gb.x();
  o.sway_mps = gb.y();
  o.surge_accel_mps2 = to_body(s.psi, {deriv(m, s, c, e).vn, deriv(m, s, c, e).ve}).x();
  o.surge_water_mps = wb.x();
  o.sway_water_mps = wb.y();
  const core::Vec2 apparent = e.wind_n - ground;  // where the wind blows toward, seen aboard
  o.apparent_wind_speed_mps = apparent.norm();
  o.apparent_wind_angle_rad = core::wrap_pi(std::atan2(-apparent.y(), -apparent.x()) - s.psi);
  o.true_wind_speed_mps = e.wind_n.norm();
  o.true_wind_from_rad = core::wrap_2pi(std::atan2(-e.wind_n.y(), -e.wind_n.x()));
  o.rudder_rad = c.rudder_rad;
  o.sail_rad = c.sail_rad;
  return o;
}

boat::ForceBreakdown force_breakdown(const Model& m, const State& s, const boat::Command&, const env::EnvSample& e) {
  boat::ForceBreakdown b;
  b.n_dof = 2;
  b.dofs[0] = {"surge", "N"};
  b.dofs[1] = {"sway", "N"};
  const core::Vec2 w = to_body(s.psi, water_force(m, s, e)), a = to_body(s.psi, air_force(m, s, e));
  b.add("water_drag", {w.x(), w.y(), 0.0, 0.0});
  b.add("air_drag", {a.x(), a.y(), 0.0, 0.0});
  return b;
}

State initial_state(const Model&, const boat::InitialConditions& ic, const core::Vec2&) {
  const double c = std::cos(ic.heading_rad), s = std::sin(ic.heading_rad);
  return {ic.north_m, ic.east_m, ic.heading_rad, ic.surge_mps * c - ic.sway_mps * s,
          ic.surge_mps * s + ic.sway_mps * c};
}

std::string check(const Model&, const State& s) {
  return std::hypot(s.vn, s.ve) > 50.0 ? "the raft drifts faster than 50 m/s" : "";
}

constexpr boat::StateField kFields[] = {
    {"north_m", "x: north"}, {"east_m", "y: east"}, {"heading_rad", "psi: heading"},
    {"north_velocity_mps", "vn: velocity over ground, north"}, {"east_velocity_mps", "ve: velocity over ground, east"}};
std::span<const boat::StateField> state_fields(const Model&) { return kFields; }

static_assert(boat::BoatModel<Model>);

}  // namespace raft

// ---------------------------------------------------------------------------------------------
// The PI heading hold, meeting control::Controller, with memory.

namespace hold {

struct Params {
  double heading_rad;     // the heading to hold (rad)
  double k_p;             // rudder per heading error (rad/rad)
  double k_i_per_s;       // rudder per integrated error (1/s)
  double rudder_max_rad;  // |rudder| limit (rad)
};

class HeadingHold {
 public:
  // Doubles only: no padding, so equal memories are equal bytes.
  struct Memory {
    double integral_rad_s = 0.0;  // the integral of the heading error (rad s)
    double updates = 0.0;         // how many updates have run
  };

  explicit HeadingHold(const Params& p) : p_(p) {}
  boat::Command update(const boat::Observation& o, double dt_s) {
    const double error = core::wrap_pi(p_.heading_rad - o.heading_rad);
    m_.integral_rad_s += error * dt_s;
    m_.updates += 1.0;
    // + rudder turns to port (heading decreases): steer toward the error with -rudder.
    const double rudder = -(p_.k_p * error + p_.k_i_per_s * m_.integral_rad_s);
    return {std::clamp(rudder, -p_.rudder_max_rad, p_.rudder_max_rad), 0.0};
  }
  Memory memory() const { return m_; }
  void restore(const Memory& m) { m_ = m; }

 private:
  Params p_;
  Memory m_;
};

static_assert(control::Controller<HeadingHold>);

// The [controller] section; it steers the raft only, which the plant tells.
Params read_params(core::ParamReader& r, const core::AnyParams& plant) {
  if (!plant.holds<raft::Params>())
    throw core::InputError(r.where("type") + ": " + r.dotted("type") + " = \"test_ctl\" steers the test raft, not a \"" +
                           plant.kind + "\" boat");
  Params p;
  p.heading_rad = r.degrees("heading_deg", -360.0, 360.0);
  p.k_p = r.number("k_p", 0.0, 100.0, "rad/rad", 1.0);
  p.k_i_per_s = r.number("k_i_per_s", 0.0, 100.0, "1/s", 0.0);
  p.rudder_max_rad = r.degrees("rudder_max_deg", 0.0, 90.0, 30.0);
  return p;
}

}  // namespace hold

namespace {

using testing::Contains;
using testing::input_error;

// The two registration lines, run by each test (adding again replaces), so that the built-in
// registry stays as it is for tests of other files until one of these runs.
void register_test_kinds() {
  sim::registry().add(sim::boat_entry<raft::Model>("test_raft", "", "a raft drifting with wind and current", raft::read_params));
  sim::registry().add(
      sim::controller_entry<hold::HeadingHold, hold::Params>("test_ctl", "PI heading hold", hold::read_params));
}

// Line numbers matter to the tests: [boat] is line 7, mass_kg line 9, [controller] line 20.
constexpr const char* kRaftScenario =
    "[run]\n"                                   // 1
    "duration_s = 60.0\n"                       // 2
    "dt_s = 0.01\n"                             // 3
    "control_dt_s = 0.1\n"                      // 4
    "record_dt_s = 0.5\n"                       // 5
    "\n"                                        // 6
    "[boat]\n"                                  // 7
    "model = \"test_raft\"\n"                   // 8
    "mass_kg = 2000.0\n"                        // 9
    "drag_kg_per_s = 400.0\n"                   // 10
    "windage_kg_per_s = 40.0\n"                 // 11
    "\n"                                        // 12
    "[initial]\n"                               // 13
    "heading_deg = 90.0\n"                      // 14
    "\n"                                        // 15
    "[wind]\n"                                  // 16
    "model = \"scripted\"\n"                    // 17
    "speed_mps = 5.0\n"                         // 18
    "from_deg = 270.0\n"                        // 19: blows toward the east
    "[controller]\n"                            // 20
    "type = \"test_ctl\"\n"                     // 21
    "heading_deg = 0.0\n"                       // 22
    "k_p = 1.0\n"                               // 23
    "k_i_per_s = 0.05\n"                        // 24
    "[current]\n"                               // 25
    "speed_mps = 0.5\n"                         // 26
    "toward_deg = 0.0\n";                       // 27: sets north

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string csv(const sim::Recording& rec) {
  std::ostringstream out;
  io::write_trajectory_csv(out, rec);
  return out.str();
}

TEST(Registry, BuiltInBoatsAndControllersAreRegistered) {
  const auto boats = sim::registry().boat_names();
  EXPECT_NE(std::find(boats.begin(), boats.end(), "wille4dof"), boats.end());
  EXPECT_NE(std::find(boats.begin(), boats.end(), "melin3dof"), boats.end());
  EXPECT_NE(sim::registry().controller("course_control"), nullptr);
  EXPECT_EQ(sim::registry().boat("no_such_boat"), nullptr);
}

TEST(Registry, ATestBoatAndControllerAreRegisteredWithOneLineEach) {
  register_test_kinds();
  ASSERT_NE(sim::registry().boat("test_raft"), nullptr);
  ASSERT_NE(sim::registry().controller("test_ctl"), nullptr);
  EXPECT_EQ(sim::registry().boat("test_raft")->default_preset, "");
  const auto boats = sim::registry().boat_names();
  EXPECT_EQ(boats.back(), "test_raft");  // after the built-in ones
  register_test_kinds();                 // again: replaced, not doubled
  const auto again = sim::registry().boat_names();
  EXPECT_EQ(std::count(again.begin(), again.end(), "test_raft"), 1);
  EXPECT_EQ(again.size(), boats.size());
}

TEST(Registry, TheLoaderReadsTheTestBoatsAndControllersSections) {
  register_test_kinds();
  const sim::Scenario sc = io::parse_scenario(kRaftScenario, "test");
  EXPECT_EQ(sc.boat.kind, "test_raft");
  EXPECT_EQ(sc.boat_preset, "");
  ASSERT_TRUE(sc.boat.holds<raft::Params>());
  const raft::Params& p = sc.boat.get<raft::Params>();
  EXPECT_EQ(p.mass_kg, 2000.0);
  EXPECT_EQ(p.drag_kg_per_s, 400.0);
  EXPECT_EQ(p.windage_kg_per_s, 40.0);
  EXPECT_EQ(p.turn_gain_per_s, 0.5);  // the reader's default
  EXPECT_EQ(p.wind_height_m, 1.0);

  EXPECT_EQ(sc.controller.kind, "test_ctl");
  ASSERT_TRUE(sc.controller.holds<hold::Params>());
  const hold::Params& c = sc.controller.get<hold::Params>();
  EXPECT_EQ(c.heading_rad, 0.0);
  EXPECT_EQ(c.k_p, 1.0);
  EXPECT_EQ(c.k_i_per_s, 0.05);
  EXPECT_DOUBLE_EQ(c.rudder_max_rad, core::deg2rad(30.0));
  EXPECT_DOUBLE_EQ(sc.initial.heading_rad, core::deg2rad(90.0));

  // --set reaches the new sections like any other.
  const sim::Scenario over = io::parse_scenario(kRaftScenario, "test", {"boat.mass_kg=500", "controller.k_p=2"});
  EXPECT_EQ(over.boat.get<raft::Params>().mass_kg, 500.0);
  EXPECT_EQ(over.controller.get<hold::Params>().k_p, 2.0);
}

TEST(Registry, AnOutOfRangeValueOfTheTestBoatNamesTheKeyLineAndRange) {
  register_test_kinds();
  const std::string msg =
      input_error([] { io::parse_scenario(replace(kRaftScenario, "mass_kg = 2000.0", "mass_kg = 0.5"), "test"); });
  EXPECT_TRUE(Contains(msg, "test:9:"));
  EXPECT_TRUE(Contains(msg, "boat.mass_kg = 0.5"));
  EXPECT_TRUE(Contains(msg, "[1, 100000] kg"));

  const std::string ctl =
      input_error([] { io::parse_scenario(replace(kRaftScenario, "k_p = 1.0", "k_p = -1.0"), "test"); });
  EXPECT_TRUE(Contains(ctl, "test:23:"));
  EXPECT_TRUE(Contains(ctl, "controller.k_p = -1"));
  EXPECT_TRUE(Contains(ctl, "[0, 100] rad/rad"));

  const std::string missing =
      input_error([] { io::parse_scenario(replace(kRaftScenario, "drag_kg_per_s = 400.0\n", ""), "test"); });
  EXPECT_TRUE(Contains(missing, "boat.drag_kg_per_s is missing"));
}

TEST(Registry, AnUnknownKeyInTheTestSectionsIsRefused) {
  register_test_kinds();
  const std::string boat =
      input_error([] { io::parse_scenario(replace(kRaftScenario, "mass_kg = 2000.0\n", "mass_kg = 2000.0\ncolour = 1\n"), "test"); });
  EXPECT_TRUE(Contains(boat, "test:10:"));
  EXPECT_TRUE(Contains(boat, "unknown key 'boat.colour'"));
  EXPECT_TRUE(Contains(boat, "mass_kg"));  // the known keys are listed

  const std::string ctl =
      input_error([] { io::parse_scenario(replace(kRaftScenario, "k_p = 1.0\n", "k_p = 1.0\nk_d = 3\n"), "test"); });
  EXPECT_TRUE(Contains(ctl, "unknown key 'controller.k_d'"));
}

TEST(Registry, TheTestControllerSeesThePlantAndRefusesAnotherBoat) {
  register_test_kinds();
  const std::string text = std::string(
      "[wind]\nspeed_10m_mps = 5.0\nfrom_deg = 270.0\n"
      "[controller]\ntype = \"test_ctl\"\nheading_deg = 0.0\n");  // on the default boat, wille4dof
  const std::string msg = input_error([&] { io::parse_scenario(text, "test"); });
  EXPECT_TRUE(Contains(msg, "test:5:"));
  EXPECT_TRUE(Contains(msg, "controller.type = \"test_ctl\" steers the test raft, not a \"wille4dof\" boat"));
}

// The raft's drift: m v' = k_w (c - v) + k_a (w - v), so v relaxes to
//   v_inf = (k_w c + k_a w) / (k_w + k_a)   with   tau = m / (k_w + k_a),
// v(t) = v_inf + (v0 - v_inf) e^(-t/tau),  x(t) = x0 + v_inf t + (v0 - v_inf) tau (1 - e^(-t/tau)).
// Here c = 0.5 m/s north, w = 5 m/s east, k_w = 400, k_a = 40 kg/s, m = 2000 kg: v_inf = (200, 200)
// / 440 m/s, tau = 4.545 s, v0 = 0. RK4 on this linear system at h/tau = 0.0022 errs by about
// (h/tau)^5 / 120 = 4e-16 relative per step, below rounding; rounding over 6000 steps of
// positions of ~30 m is at most 6000 x 30 m x 1.1e-16 = 2e-11 m. The tolerances 1e-9 m and
// 1e-11 m/s are 50-100 times that and far below any modelling slip (a wrong sign or a missing
// term changes the drift by centimetres per second).
TEST(Registry, TheTestBoatRunsThroughRunScenarioWithTheAnalyticDrift) {
  register_test_kinds();
  const sim::Scenario sc = io::parse_scenario(kRaftScenario, "test");
  const sim::ScenarioResult r = sim::run_scenario(sc);
  ASSERT_FALSE(r.failed) << r.failure;
  ASSERT_EQ(r.recording.rows.size(), 121u);  // 60 s at 0.5 s, both ends

  const double kw = 400.0, ka = 40.0, m = 2000.0, tau = m / (kw + ka);
  const double vn_inf = (kw * 0.5 + ka * 0.0) / (kw + ka), ve_inf = (kw * 0.0 + ka * 5.0) / (kw + ka);
  for (const auto& row : r.recording.rows) {
    const double t = row.obs.t_s, decay = std::exp(-t / tau);
    ASSERT_NEAR(row.obs.north_m, vn_inf * t - vn_inf * tau * (1.0 - decay), 1e-9) << t;
    ASSERT_NEAR(row.obs.east_m, ve_inf * t - ve_inf * tau * (1.0 - decay), 1e-9) << t;
    ASSERT_NEAR(row.obs.speed_over_ground_mps, std::hypot(vn_inf, ve_inf) * (1.0 - decay), 1e-11) << t;
  }
  // The terminal drift speed: after 13 time constants the transient is e^-13.2 = 1.9e-6 of it.
  EXPECT_NEAR(r.final_observation.speed_over_ground_mps, std::hypot(vn_inf, ve_inf), 1e-5);
  EXPECT_NEAR(r.final_observation.course_rad, std::atan2(ve_inf, vn_inf), 1e-5);
  EXPECT_NEAR(r.final_observation.true_wind_speed_mps, 5.0, 1e-12);
  EXPECT_NEAR(r.final_observation.true_wind_from_rad, core::deg2rad(270.0), 1e-12);

  // The heading: psi' = -g rudder with the rudder held over each control period, so RK4 (exact
  // for a constant rate) gives psi exactly as the hold's discrete loop does, to rounding over
  // 6000 steps of ~1 rad (1e-12 rad); 1e-9 rad leaves room and catches any slip in the hold of
  // the command, its timing (one period late is ~2e-2 rad early on) or the controller's memory.
  const double g = 0.5, k_p = 1.0, k_i = 0.05, rudder_max = core::deg2rad(30.0), control_dt = 0.1;
  double psi = core::deg2rad(90.0), integral = 0.0;
  std::size_t row = 0;
  for (long k = 0; k <= 600 && row < r.recording.rows.size(); ++k) {
    const double error = core::wrap_pi(0.0 - core::wrap_2pi(psi));
    integral += error * control_dt;
    const double rudder = std::clamp(-(k_p * error + k_i * integral), -rudder_max, rudder_max);
    if (k % 5 == 0) {  // a recorded row (every 0.5 s): the heading then and the rudder ordered
      const auto& rec = r.recording.rows[row++];
      ASSERT_NEAR(core::wrap_pi(rec.obs.heading_rad), core::wrap_pi(psi), 1e-9) << rec.obs.t_s;
      ASSERT_NEAR(rec.command.rudder_rad, rudder, 1e-9) << rec.obs.t_s;
    }
    psi -= g * rudder * control_dt;
  }
  EXPECT_EQ(row, r.recording.rows.size());
  // It holds the heading: the error obeys e'' + g k_p e' + g k_i e = 0 (roots -0.056 and
  // -0.44 1/s) after the rudder leaves its limit, so from the overshoot of ~11 deg at 10 s it has
  // shrunk by about e^(-0.056 x 50) = 0.06 to under 1 deg at 60 s.
  EXPECT_LT(std::abs(core::wrap_pi(r.final_observation.heading_rad)), core::deg2rad(1.0));
  EXPECT_GT(std::abs(r.recording.rows[1].obs.rudder_rad), 0.1);  // it did steer
}

TEST(Registry, SnapshotAndRestoreCarryTheTestControllersMemory) {
  register_test_kinds();
  const sim::Scenario sc = io::parse_scenario(kRaftScenario, "test");
  auto sim = sim::make_simulator(sc);
  EXPECT_EQ(sim->boat_kind(), "test_raft");
  ASSERT_EQ(sim->state_fields().size(), 5u);
  sim->advance_to(20.0);
  const sim::Snapshot snap = sim->snapshot();
  ASSERT_EQ(snap.controller.size(), sizeof(hold::HeadingHold::Memory));
  hold::HeadingHold::Memory memory;
  std::memcpy(&memory, snap.controller.data(), sizeof memory);
  EXPECT_EQ(memory.updates, 200.0);  // t = 0, 0.1, ..., 19.9: the update at 20 s is the next step's
  EXPECT_NE(memory.integral_rad_s, 0.0);

  sim::Recorder a, b;
  sim->add_observer(a);
  sim->run();
  sim->remove_observer(a);
  // The memory moved on; restoring brings it back, bytes and all.
  EXPECT_NE(sim->snapshot().controller, snap.controller);
  sim->restore(snap);
  EXPECT_EQ(sim->snapshot().controller, snap.controller);
  sim->add_observer(b);
  sim->run();
  ASSERT_FALSE(a.recording().rows.empty());
  EXPECT_EQ(a.recording().rows.front().obs.t_s, 20.0);
  EXPECT_EQ(csv(a.recording()), csv(b.recording()));

  // Restoring only the boat's state, not the memory, would give another run: the integral
  // matters, so the test above could fail.
  sim::Snapshot no_memory = snap;
  std::memset(no_memory.controller.data(), 0, no_memory.controller.size());
  sim->restore(no_memory);
  sim::Recorder c;
  sim->remove_observer(b);
  sim->add_observer(c);
  sim->run();
  EXPECT_NE(csv(c.recording()), csv(a.recording()));
}

}  // namespace
}  // namespace leeway
