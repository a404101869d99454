#pragma once
// Where and how a run starts, in terms every boat shares. A boat turns these into its own state
// (initial_state) and ignores what it lacks (roll on the 3-DOF boat).

namespace leeway::boat {

struct InitialConditions {
  double north_m = 0.0;
  double east_m = 0.0;
  double heading_rad = 0.0;
  double roll_rad = 0.0;
  double surge_mps = 0.0;      // body velocity over ground (m/s)
  double sway_mps = 0.0;
  double roll_rate_rps = 0.0;
  double yaw_rate_rps = 0.0;
  double rudder_rad = 0.0;     // actuator positions (rad)
  double sail_rad = 0.0;
};

// Throws InputError unless the actuators start within their limits (paper 1: |sigma| <= sigma_sat
// always), naming initial.rudder_deg or initial.sail_deg and the boat's limit keys.
void check_actuator_start(double rudder_rad, double rudder_limit_rad, double sail_rad,
                          double sail_limit_rad, const char* rudder_limit_key,
                          const char* sail_limit_key);

}  // namespace leeway::boat
