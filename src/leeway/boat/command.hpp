#pragma once
// What a controller asks of either boat.

namespace leeway::boat {

// Actuator setpoints. Rudder: positive turns the boat to port (paper 1, Fig. 2 and eq 36).
// Sail (boom) angle: positive swings the boom to port, as the wind from starboard does.
struct Command {
  double rudder_rad = 0.0;  // desired rudder angle sigma_d / delta_r (rad)
  double sail_rad = 0.0;    // desired boom angle lambda_d / delta_s (rad)
};

}  // namespace leeway::boat
