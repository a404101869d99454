#include "leeway/live/sitl_json.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace leeway::live {

namespace {

std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

constexpr double kGravity = 9.80665;

}  // namespace

std::optional<ServoFrame> parse_servo_frame(const unsigned char* bytes, std::size_t size, std::string& why) {
  if (size < 8) {
    why = fmt::format("a {}-byte packet is too short for a servo frame", size);
    return std::nullopt;
  }
  const std::uint16_t magic = u16(bytes);
  const std::size_t channels = magic == kSitlMagic16 ? 16 : magic == kSitlMagic32 ? 32 : 0;
  if (!channels) {
    why = fmt::format("magic {} is neither {} (16 channels) nor {} (32)", magic, kSitlMagic16, kSitlMagic32);
    return std::nullopt;
  }
  if (size != 8 + 2 * channels) {
    why = fmt::format("a {}-channel servo frame has {} bytes, not {}", channels, 8 + 2 * channels, size);
    return std::nullopt;
  }
  ServoFrame f;
  f.frame_rate_hz = u16(bytes + 2);
  f.frame_count = u32(bytes + 4);
  for (std::size_t i = 0; i < channels; ++i) f.pwm_us.push_back(u16(bytes + 8 + 2 * i));
  return f;
}

std::optional<boat::Command> command_from_servos(const ServoFrame& f, const SitlMapping& m,
                                                 const boat::Observation& obs, std::string& why) {
  const auto channel = [&](int c, const char* what) -> std::optional<double> {
    if (c < 1 || static_cast<std::size_t>(c) > f.pwm_us.size()) {
      why = fmt::format("the {} channel {} is not in the frame's {}", what, c, f.pwm_us.size());
      return std::nullopt;
    }
    const double us = f.pwm_us[static_cast<std::size_t>(c - 1)];
    if (us < 900.0 || us > 2100.0) {
      why = fmt::format("the {} channel {} reads {} us, outside [900, 2100]", what, c, us);
      return std::nullopt;
    }
    return std::clamp((us - 1500.0) / 500.0, -1.0, 1.0);  // -1 .. 1
  };
  const auto rudder = channel(m.rudder_channel, "rudder");
  if (!rudder) return std::nullopt;
  const auto sail = channel(m.sail_channel, "sail");
  if (!sail) return std::nullopt;
  boat::Command c;
  c.rudder_rad = -*rudder * m.max_rudder_rad;
  c.sail_rad = boat::leeward_boom_sign(obs) * 0.5 * (*sail + 1.0) * m.max_sail_rad;
  return c;
}

std::string sitl_state_json(const boat::Observation& o) {
  const double ax = o.surge_accel_mps2 - o.sway_mps * o.yaw_rate_rps;
  const double ay = o.surge_mps * o.yaw_rate_rps - kGravity * std::sin(o.roll_rad);
  const double az = -kGravity * std::cos(o.roll_rad);
  const double vn = o.speed_over_ground_mps * std::cos(o.course_rad);
  const double ve = o.speed_over_ground_mps * std::sin(o.course_rad);
  return fmt::format(
      "{{\"timestamp\":{:.6f},\"imu\":{{\"gyro\":[{:.17g},0,{:.17g}],\"accel_body\":[{:.17g},{:.17g},{:.17g}]}},"
      "\"position\":[{:.6f},{:.6f},0],\"velocity\":[{:.17g},{:.17g},0],\"attitude\":[{:.17g},0,{:.17g}],"
      "\"windvane\":{{\"direction\":{:.17g},\"speed\":{:.17g}}}}}\n",
      o.t_s, o.roll_rate_rps, o.yaw_rate_rps, ax, ay, az, o.north_m, o.east_m, vn, ve, o.roll_rad, o.heading_rad,
      o.apparent_wind_angle_rad, o.apparent_wind_speed_mps);
}

}  // namespace leeway::live
