// A user's own controller stepping the 4-DOF boat: a PID heading hold that sails close hauled on
// port tack, tacks through the wind at half time and holds the other close-hauled heading.
//
// The scenario is the built-in "course_control" (paper 1's boat, wind from 310 deg at 5 m/s with
// gusts, 200 s); its own controller is removed and every control period is stepped with the
// command computed here, from the observation alone.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/sim/simulator.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::rad2deg;

// Rudder = kp e + ki (integral of e) + kd r, with e = wrap(heading - setpoint). Positive rudder
// turns the boat to port, so a boat to starboard of its setpoint (e > 0) or turning to starboard
// (r > 0) gets positive rudder. The integral stops growing while the rudder is at its limit.
struct PidHeading {
  double kp = 2.0;                        // rad of rudder per rad of error
  double ki = 0.1;                        // per s
  double kd = 2.0;                        // s
  double rudder_limit = deg2rad(35.0);    // the boat's sigma_sat (data/boats/wille2017.toml)
  double sail = deg2rad(5.0);             // boom angle off the centreline, always to leeward
                                          // (close hauled: boomed in; 25 deg halves the speed)
  double integral = 0.0;                  // the controller's memory (rad s)

  leeway::boat::Command update(const leeway::boat::Observation& obs, double setpoint, double dt) {
    const double e = leeway::core::wrap_pi(obs.heading_rad - setpoint);
    const double unclamped = kp * e + ki * integral + kd * obs.yaw_rate_rps;
    const double rudder = std::clamp(unclamped, -rudder_limit, rudder_limit);
    if (rudder == unclamped) integral += e * dt;
    // The boom goes to the side the wind blows toward: + (port) with the wind from starboard.
    return {rudder, leeway::boat::leeward_boom_sign(obs) * sail};
  }
};

}  // namespace

int main() {
  auto sim = leeway::sim::make_simulator(leeway::io::load_scenario("course_control"));
  sim->set_controller(nullptr);  // we steer

  // Wind from 310 deg: close hauled at 50 deg off the wind is 000 deg (port tack, the start)
  // and 260 deg (starboard tack). From 000 to 260 the shorter turn is to port, through the wind.
  const double first = deg2rad(0.0), second = deg2rad(260.0);
  const double tack_time = 0.5 * sim->end_time();
  const double dt = sim->settings().control_dt_s;

  PidHeading pid;
  std::printf("%7s %12s %11s\n", "t_s", "heading_deg", "speed_mps");
  double next_print = 0.0;
  // The last pass is at the end time itself: step() there finishes the run without integrating,
  // so the table ends with t = 200 s.
  while (!sim->done()) {
    const leeway::boat::Observation& obs = sim->observation();
    if (obs.t_s >= next_print - 1e-9) {
      std::printf("%7.1f %12.1f %11.2f\n", obs.t_s, leeway::core::compass_deg(obs.heading_rad, 1),
                  obs.speed_over_ground_mps);
      next_print += 20.0;
    }
    sim->step(pid.update(obs, obs.t_s < tack_time ? first : second, dt));
  }

  const double error_deg = rad2deg(leeway::core::wrap_pi(sim->observation().heading_rad - second));
  if (sim->status() == leeway::sim::Status::kFailed) {
    std::printf("FAIL: the run failed at t = %.2f s: %s\n", sim->failure_time(), sim->failure().c_str());
    return 1;
  }
  const bool ok = std::abs(error_deg) < 3.0;
  std::printf("%s: heading %.1f deg off the second tack's %.0f deg at the end (limit 3 deg)\n",
              ok ? "ok" : "FAIL", error_deg, rad2deg(second));
  return ok ? 0 : 1;
}
