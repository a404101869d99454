#pragma once
// The helm from outside: command lines (JSON or NMEA 0183 autopilot sentences) in, the command
// for each control step out, with the watchdog. Until the first accepted command the scenario's
// own controller steers (or the command stays at zero when it has none).
//
// JSON, one object per line:
//   {"rudder_deg": -5.0, "sail_deg": 30.0}   either or both; Leeway's signs: rudder + turns to
//                                             port, boom + to port
//   {"heading_deg": 45.0}                     the heading hold steers to it (true, 0-360)
// NMEA 0183: APB (heading to steer), RMB (bearing to destination and cross-track error), XTE
// (cross-track error against the last bearing), all steered by the heading hold (control::
// PdHeading): the line follower of the missions issue will take over here once it lands.
// Anything else, malformed, out of range or not finite, is refused with a log line.

#include <optional>
#include <string>

#include "leeway/boat/command.hpp"
#include "leeway/boat/observation.hpp"
#include "leeway/live/live_settings.hpp"

namespace leeway::live {

class Helm {
 public:
  enum class Mode { kScenario, kManual, kHeading };

  explicit Helm(const LiveSettings& s) : s_(s) {}

  // One received line at simulated time t_s, with the command in force then (the start of a
  // manual command that gives one actuator only). Returns the log line: what was accepted, or
  // why it was refused.
  std::string take(const std::string& from, const std::string& text, double t_s, const boat::Command& in_force);

  // The command for the control step at t_s; nothing while the scenario's controller steers.
  // Sets `log` when the watchdog trips.
  std::optional<boat::Command> command(const boat::Observation& obs, double t_s, double dt_s, std::string& log);

  Mode mode() const { return mode_; }
  double heading_setpoint_rad() const { return heading_rad_; }
  long accepted() const { return accepted_; }
  long refused() const { return refused_; }
  long watchdog_trips() const { return trips_; }
  bool watchdog_tripped() const { return tripped_; }

 private:
  std::string take_json(const std::string& text, double t_s, const boat::Command& in_force);
  std::string take_nmea(const std::string& text, double t_s);
  std::string accept(double t_s, std::string what);
  std::string refuse(std::string why);

  LiveSettings s_;
  Mode mode_ = Mode::kScenario;
  boat::Command manual_;
  double heading_rad_ = 0.0;
  std::optional<double> bearing_rad_;  // the last RMB bearing or APB heading, for XTE
  double last_command_t_ = 0.0;
  bool tripped_ = false;
  long accepted_ = 0, refused_ = 0, trips_ = 0;
};

const char* mode_name(Helm::Mode m);

}  // namespace leeway::live
