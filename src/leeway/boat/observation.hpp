#pragma once
// The sensor view both boats share: what a GPS, compass, IMU, log and wind vane report. Model-free
// controllers see only this, so they run unchanged on either boat.

namespace leeway::boat {

struct Observation {
  double t_s = 0.0;                  // time (s)
  double north_m = 0.0;              // position in n (m)
  double east_m = 0.0;               // (m)
  double heading_rad = 0.0;          // psi / theta, clockwise from north (rad)
  double course_rad = 0.0;           // course over ground chi, clockwise from north (rad)
  double speed_over_ground_mps = 0.0;
  double surge_mps = 0.0;            // body velocity over ground, forward (u) (m/s)
  double surge_accel_mps2 = 0.0;     // its rate of change du/dt, as an IMU would give it (m/s^2)
  double sway_mps = 0.0;             // body velocity over ground, to starboard (v) (m/s)
  double surge_water_mps = 0.0;      // forward speed through the water (u_r) (m/s)
  double sway_water_mps = 0.0;       // sideways speed through the water (v_r) (m/s)
  double roll_rad = 0.0;             // phi, positive heeling to starboard (rad)
  double roll_rate_rps = 0.0;        // p (rad/s)
  double yaw_rate_rps = 0.0;         // r (rad/s)
  double apparent_wind_speed_mps = 0.0;
  double apparent_wind_angle_rad = 0.0;  // where it comes FROM, off the bow, + starboard (rad)
  double true_wind_speed_mps = 0.0;
  double true_wind_from_rad = 0.0;   // direction it comes FROM, clockwise from north (rad)
  double rudder_rad = 0.0;           // actuator positions (rad)
  double sail_rad = 0.0;
};

// Below this speed over ground (m/s) the course is undefined and the drift angle taken as 0.
inline constexpr double kMinCourseSpeed = 1e-3;

// Drift angle beta = course - heading (rad), wrapped; 0 at rest.
double drift_angle(const Observation& obs);

// +1 when the apparent wind comes from starboard, -1 from port (starboard at exactly 0 or pi):
// the side the boom goes to is the opposite, and leeward is -windward_side.
double windward_side(const Observation& obs);

// The sign of a boom angle on the leeward side (boom angles are + to port): +1 with the wind from
// starboard, -1 from port. Numerically windward_side(), in the boom's convention.
double leeward_boom_sign(const Observation& obs);

}  // namespace leeway::boat
