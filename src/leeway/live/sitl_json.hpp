#pragma once
// ArduPilot SITL's JSON physics interface (libraries/SITL/examples/JSON/readme.md in ArduPilot),
// so that an ArduPilot Rover in sailboat mode can sail Leeway's boat: ArduPilot sends its servo
// outputs as a binary UDP packet to the physics (port 9002 by default); the physics replies to the
// sender with one JSON line of its state. Written from that document and tested against a client
// written from it too; it has not been run against ArduPilot itself.
//
// Servo packet, little-endian: uint16 magic (18458 for 16 channels, 29569 for 32), uint16
// frame_rate (Hz), uint32 frame_count, uint16 pwm[16 or 32] (microseconds).
// Reply: {"timestamp": s, "imu": {"gyro": [p, q, r], "accel_body": [x, y, z]},
//         "position": [n, e, d], "velocity": [vn, ve, vd], "attitude": [roll, pitch, yaw],
//         "windvane": {"direction": rad, "speed": m/s}} and "\n".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"

namespace leeway::live {

inline constexpr std::uint16_t kSitlMagic16 = 18458;
inline constexpr std::uint16_t kSitlMagic32 = 29569;

struct ServoFrame {
  std::uint16_t frame_rate_hz = 0;
  std::uint32_t frame_count = 0;
  std::vector<std::uint16_t> pwm_us;  // 16 or 32 channels
};

// The frame in `bytes`, or nothing (with the reason in `why`) for a wrong size or magic.
std::optional<ServoFrame> parse_servo_frame(const unsigned char* bytes, std::size_t size, std::string& why);

// How servo outputs become Leeway's command. ArduPilot's ground steering: 1000 us full left,
// 2000 us full right; its main sail: 1000 us sheeted in, 2000 us let out (the sheet's length
// allows the boom that far out, on whichever side the wind puts it).
struct SitlMapping {
  int rudder_channel = 1;  // SERVO1_FUNCTION = 26 (GroundSteering), 1-based
  int sail_channel = 4;    // SERVO4_FUNCTION = 89 (MainSail), 1-based
  double max_rudder_rad = 0.6108652381980153;  // 35 deg at full deflection
  double max_sail_rad = 1.5707963267948966;    // 90 deg let out
};

// Leeway's command for the frame: rudder + to port, so full right (2000 us) is -max_rudder; the
// boom to leeward of the wind `obs` reports. A channel out of [900, 2100] us (or missing) is
// refused with the reason in `why`.
std::optional<boat::Command> command_from_servos(const ServoFrame& f, const SitlMapping& m,
                                                 const boat::Observation& obs, std::string& why);

// The JSON line of the state for ArduPilot. The accelerometer reads specific force in the body
// frame (front, right, down): at rest and upright (0, 0, -g); the boat's lateral acceleration is
// taken as u r (the models give no dv/dt to the sensors), heel tilts gravity into y and z.
std::string sitl_state_json(const boat::Observation& obs);

}  // namespace leeway::live
