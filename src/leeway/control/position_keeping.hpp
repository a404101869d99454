#pragma once
// Paper 2's strategy to reach a point and keep it (section 4): the velocity control of eq 18
// drives the adaptive sail law, and the orientation control of section 4.3 (direct path, going
// round the target, one tack with its memory q, the upwind stop of eqs 19-22) drives the rudder
// law of eqs 10-11. Model-free: it sees only the observation.

#include <numbers>
#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/control/rudder_course.hpp"
#include "leeway/control/sail_actuator.hpp"
#include "leeway/control/sail_adaptive.hpp"
#include "leeway/core/any_params.hpp"
#include "leeway/core/param_reader.hpp"

namespace leeway::control {

struct PositionKeepingParams {
  double target_north_m = 0.0;  // p_T (m)
  double target_east_m = 0.0;
  double d_T_m = 7.0;           // target area radius (m)
  double d_M_m = 14.0;          // pre-arrival area radius (m)
  double delta_rad = std::numbers::pi / 4;  // close-hauled angle delta: half the dead zone, pi/4 (rad)
  double k_p = 1.0;             // eq 18, per second squared
  double k_v = 8.0;             // eq 18, per second; k_v > 2 sqrt(k_p) for no overshoot
  // The strategy steers by the true wind direction low-pass filtered with this time constant (s);
  // 0 uses each reading as it comes (docs/model-notes.md).
  double wind_filter_s = 0.0;
  // How the boat takes the sail command: as a sheet that only limits how far the wind may push
  // the sail out (paper 2's boat), or as a boom angle that a servo holds (paper 1's). It decides
  // how eq 20's luffing sail is realised between control updates (docs/model-notes.md). The
  // default is paper 2's; the scenario loader sets it from the boat.
  SailActuator sail_actuator = SailActuator::kSheet;
  RudderCourseParams rudder;
  SailAdaptiveParams sail;
};

// The branch of section 4.3 that set the last command.
enum class PositionBranch {
  kDirect,        // step 1: straight for the target (or its tack-free direction)
  kGoRound,       // step 2: pre-arrival area, turning round the target to arrive upwind
  kTack,          // step 3: the target lies in the dead zone, close hauled on tack q
  kUpwindStop,    // step 4, v > 0: head to wind, sail luffing (eqs 19-20)
  kUpwindDrift,   // step 4, v <= 0: close hauled to regain way (eqs 21-22)
};

const char* to_string(PositionBranch b);

class PositionKeeping {
 public:
  // What the strategy remembers between updates: all that a snapshot must hold.
  struct Memory {
    bool started = false;
    double wind_n = 0.0, wind_e = 0.0;  // filtered unit vector of the true wind (toward)
    int q = 0;                          // the tack, +1 or -1, 0 before any
    PositionBranch branch = PositionBranch::kDirect;
    double theta_bar = 0.0;
    double vdot_star = 0.0;
  };

  // Throws InputError unless 0 < d_T < d_M, k_p > 0 and k_v > 2 sqrt(k_p) (section 4.2).
  explicit PositionKeeping(const PositionKeepingParams& params);
  boat::Command update(const boat::Observation& obs, double dt_s);

  // What the last update decided, for tests and plots.
  PositionBranch branch() const { return m_.branch; }
  double desired_orientation() const { return m_.theta_bar; }  // theta_bar (rad)
  double desired_acceleration() const { return m_.vdot_star; } // vdot* of eq 18 (m/s^2)
  int tack() const { return m_.q; }                             // q: +1 or -1, 0 before any tack
  const Memory& memory() const { return m_; }
  void restore(const Memory& m) { m_ = m; }

 private:
  PositionKeepingParams p_;
  Memory m_;
};

// The turning radius r_t = p8 / sin(delta_r,max) of section 4.1 (m), with which d_T >= 2 r_t and
// d_M >= d_T + 2 r_t are chosen.
double turning_radius(double p8_m, double rudder_max_rad);

// The [controller] section of type "position_keeping" for the boat `plant`: the sail actuator
// defaults to the plant's (a sheet on paper 2's boat, a boom servo on paper 1's) and d_T, d_M are
// checked against the boat's turning radius (section 4.1), given or from paper 2's boat.
PositionKeepingParams read_position_keeping_params(core::ParamReader& r, const core::AnyParams& plant);

}  // namespace leeway::control
