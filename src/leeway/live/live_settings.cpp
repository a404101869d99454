#include "leeway/live/live_settings.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::live {

std::array<double, kSentenceCount> default_rates() {
  std::array<double, kSentenceCount> r{};
  r.fill(1.0);
  r[static_cast<std::size_t>(Sentence::kHdt)] = 5.0;
  r[static_cast<std::size_t>(Sentence::kXdr)] = 2.0;
  r[static_cast<std::size_t>(Sentence::kRsa)] = 2.0;
  return r;
}

namespace {

int port(core::ParamReader& r, const char* key, int fallback, int min) {
  return static_cast<int>(r.integer(key, min, 65535, fallback));
}

InstrumentError instrument(core::ParamReader& r, const std::string& name, const char* noise_unit, double noise_max,
                           bool degrees, double control_dt_s) {
  InstrumentError e;
  const std::string noise_key = name + (degrees ? "_noise_deg" : noise_unit == std::string("m") ? "_noise_m" : "_noise_mps");
  const std::string delay_key = name + "_delay_s";
  e.noise = degrees ? r.degrees(noise_key, 0.0, noise_max, 0.0) : r.number(noise_key, 0.0, noise_max, noise_unit, 0.0);
  e.delay_s = r.number(delay_key, 0.0, 10.0, "s", 0.0);
  const double periods = e.delay_s / control_dt_s;
  if (std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods))
    throw core::InputError(fmt::format("{}: {} = {} s is not a whole number of control periods (run.control_dt_s = {} s)",
                                       r.where(delay_key), r.dotted(delay_key), e.delay_s, control_dt_s));
  return e;
}

}  // namespace

LiveSettings read_live_settings(core::ParamReader& r, double control_dt_s) {
  LiveSettings s;
  s.speed = r.number("speed", 0.0, 1000.0, "x real time", 1.0);
  s.bind = r.string("bind", {}, "127.0.0.1");
  s.bind_at = r.where("bind");
  s.tcp_port = port(r, "tcp_port", 10110, 0);
  s.command_udp_port = port(r, "command_udp_port", 10111, -1);
  s.udp_host = r.string("udp_host", {}, "");
  s.udp_port = port(r, "udp_port", 10110, 1);
  s.watchdog_s = r.number("watchdog_s", 0.0, 3600.0, "s", 5.0);
  s.watchdog_action = r.string("watchdog_action", {"hold", "safe"}, "hold") == "safe" ? WatchdogAction::kSafe
                                                                                       : WatchdogAction::kHold;
  s.safe_sail_rad = r.degrees("safe_sail_deg", 0.0, 90.0, 80.0);
  s.variation_rad = r.degrees("magnetic_variation_deg", -90.0, 90.0, 0.0);
  if (r.has("depth_m")) s.depth_m = r.number("depth_m", 0.0, 11000.0, "m");
  s.max_rudder_rad = r.degrees("max_rudder_deg", 1.0, 90.0, 35.0);
  s.max_sail_rad = r.degrees("max_sail_deg", 1.0, 180.0, 90.0);
  s.lookahead_m = r.number("lookahead_m", 1.0, 10000.0, "m", 100.0);
  s.heading_kp = r.number("heading_kp", 0.0, 100.0, "rad/rad", 1.0);
  s.heading_kd_s = r.number("heading_kd_s", 0.0, 100.0, "s", 1.0);
  s.heading_sail_rad = r.degrees("heading_sail_deg", 0.0, 90.0, 30.0);
  s.max_lag_s = r.number("max_lag_s", 0.001, 60.0, "s", 1.0);
  s.sitl_port = port(r, "sitl_port", -1, -1);
  s.sitl_rudder_channel = static_cast<int>(r.integer("sitl_rudder_channel", 1, 32, 1));
  s.sitl_sail_channel = static_cast<int>(r.integer("sitl_sail_channel", 1, 32, 4));

  s.rate_hz = default_rates();
  const double max_rate = 1.0 / control_dt_s;
  {
    auto rates = r.section("rates");
    for (Sentence k : kAllSentences) {
      auto& rate = s.rate_hz[static_cast<std::size_t>(k)];
      const std::string key = std::string(sentence_key(k)) + "_hz";
      rate = rates->number(key, 0.0, max_rate, "Hz (at most one per control period, 1 / run.control_dt_s)",
                           std::min(rate, max_rate));
    }
    rates->reject_unknown();
  }
  {
    auto in = r.section("instruments");
    s.gps = instrument(*in, "gps", "m", 100.0, false, control_dt_s);
    s.compass = instrument(*in, "compass", "", 45.0, true, control_dt_s);
    s.wind = instrument(*in, "wind", "", 45.0, true, control_dt_s);
    s.wind_speed.noise = in->number("wind_speed_noise_mps", 0.0, 10.0, "m/s", 0.0);
    s.wind_speed.delay_s = s.wind.delay_s;
    s.log = instrument(*in, "log", "m/s", 5.0, false, control_dt_s);
    s.attitude = instrument(*in, "heel", "", 45.0, true, control_dt_s);
    s.rudder = instrument(*in, "rudder", "", 45.0, true, control_dt_s);
    in->reject_unknown();
  }
  r.reject_unknown();
  return s;
}

}  // namespace leeway::live
