#pragma once
// The [live] section of a scenario: what `leeway live` serves, where, how fast, and how it takes
// the helm. Read through core::ParamReader with the loader's messages (file, line, key, value,
// range). The physics does not read it; `leeway run` accepts it unread.

#include <array>
#include <optional>
#include <string>

#include "leeway/core/param_reader.hpp"
#include "leeway/live/nmea.hpp"

namespace leeway::live {

enum class WatchdogAction {
  kHold,  // keep the last command (a rudder angle, or a heading to hold)
  kSafe,  // rudder amidships, sail let out to luff on the leeward side
};

// Noise (standard deviation, white, drawn anew at every control step) and delay of one
// instrument. Seeded from the run's seed, one random stream per instrument.
struct InstrumentError {
  double noise = 0.0;    // in the instrument's unit: m, rad, m/s (see the keys)
  double delay_s = 0.0;  // its reading is the state this long ago (a whole number of control periods)
};

struct LiveSettings {
  double speed = 1.0;                // multiple of real time; 0: as fast as it can
  std::string bind = "127.0.0.1";    // address the TCP server and the command port listen on
  std::string bind_at;               // where live.bind was given (file:line:col, the --set text), for messages
  int tcp_port = 10110;              // NMEA out to every client, commands in from any; 0: any free port
  int command_udp_port = 10111;      // commands in over UDP; 0: any free port; -1: none
  std::string udp_host;              // NMEA out over UDP to udp_host:udp_port (empty: none)
  int udp_port = 10110;
  double watchdog_s = 5.0;           // no command for this long after the last: the action (0: off)
  WatchdogAction watchdog_action = WatchdogAction::kHold;
  double safe_sail_rad = 1.3962634015954636;  // the boom's angle in the safe state (80 deg), to leeward
  double variation_rad = 0.0;        // magnetic variation, + east
  std::optional<double> depth_m;     // DPT is sent only with a depth
  double max_rudder_rad = 0.6108652381980153;  // commands beyond +-35 deg are refused
  double max_sail_rad = 1.5707963267948966;    // +-90 deg
  double lookahead_m = 100.0;        // RMB/XTE: the heading hold steers atan(xte / lookahead) back
  double heading_kp = 1.0;           // the heading hold's gains (control::PdHeading)
  double heading_kd_s = 1.0;
  double heading_sail_rad = 0.5235987755982988;  // its boom angle to leeward (30 deg)
  std::array<double, kSentenceCount> rate_hz{};  // per Sentence; 0: not sent
  InstrumentError gps, compass, wind, wind_speed, log, attitude, rudder;
  double max_lag_s = 1.0;            // behind real time by more than this: the run says it cannot keep up
  int sitl_port = -1;                // ArduPilot SITL JSON physics on this UDP port (9002); -1: off
  int sitl_rudder_channel = 1;       // servo channels (1-based) of the steering and the main sail
  int sitl_sail_channel = 4;
};

// The defaults of rate_hz: 1 Hz for position, motion, wind and speed, 5 Hz heading, 2 Hz heel and
// rudder, DPT 1 Hz when a depth is given.
std::array<double, kSentenceCount> default_rates();

// Reads [live] (with [live.rates] and [live.instruments]); `control_dt_s` bounds the rates (one
// sentence of a kind per control step at most) and makes the delays whole control periods.
LiveSettings read_live_settings(core::ParamReader& r, double control_dt_s);

}  // namespace leeway::live
