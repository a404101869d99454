#include "leeway/live/helm.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "leeway/core/angles.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/live/nmea.hpp"

namespace leeway::live {

using core::deg2rad;
using core::rad2deg;

const char* mode_name(Helm::Mode m) {
  switch (m) {
    case Helm::Mode::kScenario: return "scenario controller";
    case Helm::Mode::kManual: return "manual";
    case Helm::Mode::kHeading: return "heading hold";
  }
  return "?";
}

std::string Helm::accept(double t_s, std::string what) {
  ++accepted_;
  last_command_t_ = t_s;
  if (tripped_) {
    tripped_ = false;
    what += "; watchdog cleared";
  }
  return what;
}

std::string Helm::refuse(std::string why) {
  ++refused_;
  return "refused: " + why;
}

std::string Helm::take(const std::string& from, const std::string& text, double t_s, const boat::Command& in_force) {
  std::string shown = text.substr(0, 100);
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) c = '?';
  if (text.size() > 100) shown += "...";
  std::size_t i = text.find_first_not_of(" \t");
  std::string result;
  if (i == std::string::npos) result = refuse("an empty line");
  else if (text[i] == '{') result = take_json(text, t_s, in_force);
  else if (text[i] == '$' || text[i] == '!') result = take_nmea(text.substr(i), t_s);
  else result = refuse("neither a JSON object nor an NMEA 0183 sentence");
  return fmt::format("{} \"{}\": {}", from, shown, result);
}

std::string Helm::take_json(const std::string& text, double t_s, const boat::Command& in_force) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return refuse(R"(not valid JSON (expected e.g. {"rudder_deg": -5, "sail_deg": 30}))");
  }
  if (!j.is_object() || j.empty()) return refuse(R"(expected a JSON object with rudder_deg, sail_deg or heading_deg)");
  std::optional<double> rudder, sail, heading;
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::optional<double>* slot = it.key() == "rudder_deg" ? &rudder : it.key() == "sail_deg" ? &sail
                                  : it.key() == "heading_deg" ? &heading : nullptr;
    if (!slot) return refuse(fmt::format("unknown key \"{}\" (known: rudder_deg, sail_deg, heading_deg)", it.key()));
    if (!it.value().is_number()) return refuse(fmt::format("{} is not a number", it.key()));
    const double v = it.value().get<double>();
    if (!std::isfinite(v)) return refuse(fmt::format("{} is not finite", it.key()));
    *slot = v;
  }
  const double max_r = rad2deg(s_.max_rudder_rad), max_s = rad2deg(s_.max_sail_rad);
  if (rudder && std::abs(*rudder) > max_r)
    return refuse(fmt::format("rudder_deg = {} is outside [-{:g}, {:g}] (live.max_rudder_deg)", *rudder, max_r, max_r));
  if (sail && std::abs(*sail) > max_s)
    return refuse(fmt::format("sail_deg = {} is outside [-{:g}, {:g}] (live.max_sail_deg)", *sail, max_s, max_s));
  if (heading && (*heading < 0.0 || *heading > 360.0))
    return refuse(fmt::format("heading_deg = {} is outside [0, 360]", *heading));
  if (heading && (rudder || sail)) return refuse("heading_deg goes alone (the heading hold sets rudder and sail)");
  if (heading) {
    mode_ = Mode::kHeading;
    heading_rad_ = core::wrap_2pi(deg2rad(*heading));
    bearing_rad_ = heading_rad_;
    return accept(t_s, fmt::format("heading hold to {:.1f} deg", *heading));
  }
  if (mode_ != Mode::kManual) manual_ = in_force;
  mode_ = Mode::kManual;
  if (rudder) manual_.rudder_rad = deg2rad(*rudder);
  if (sail) manual_.sail_rad = deg2rad(*sail);
  return accept(t_s, fmt::format("rudder {:.1f} deg, sail {:.1f} deg", rad2deg(manual_.rudder_rad),
                                 rad2deg(manual_.sail_rad)));
}

std::string Helm::take_nmea(const std::string& text, double t_s) {
  std::string why;
  const auto parsed = parse_sentence(text, why);
  if (!parsed) return refuse(why);
  const auto q = steer_request(*parsed, s_.variation_rad, why);
  if (!q) return refuse(why);
  // Back towards the line at atan(xte / lookahead), at most 45 deg off the bearing.
  const auto correction = [&](double xte_m, double sign) {
    return sign * std::min(std::atan(xte_m / s_.lookahead_m), core::kPi / 4);
  };
  double heading = 0.0;
  switch (q->kind) {
    case SteerRequest::Kind::kHeading:
      heading = q->heading_rad;
      bearing_rad_ = heading;
      break;
    case SteerRequest::Kind::kBearing:
      bearing_rad_ = q->heading_rad;
      heading = q->heading_rad + correction(q->cross_track_m, q->steer_sign);
      break;
    case SteerRequest::Kind::kCrossTrack:
      if (!bearing_rad_) return refuse("XTE needs a bearing to correct first (an RMB, APB or heading_deg)");
      heading = *bearing_rad_ + correction(q->cross_track_m, q->steer_sign);
      break;
  }
  mode_ = Mode::kHeading;
  heading_rad_ = core::wrap_2pi(heading);
  return accept(t_s, fmt::format("{}: heading hold to {:.1f} deg", parsed->type, core::compass_deg(heading_rad_, 1)));
}

std::optional<boat::Command> Helm::command(const boat::Observation& obs, double t_s, double dt_s, std::string& log) {
  if (mode_ == Mode::kScenario) return std::nullopt;
  if (s_.watchdog_s > 0.0 && !tripped_ && t_s - last_command_t_ > s_.watchdog_s + 1e-9) {
    tripped_ = true;
    ++trips_;
    log = fmt::format("watchdog: no command for {:g} s: {}", s_.watchdog_s,
                      s_.watchdog_action == WatchdogAction::kHold
                          ? fmt::format("holding the last one ({})", mode_ == Mode::kManual ? "rudder and sail" : "heading")
                          : std::string("safe state (rudder amidships, sail let out)"));
  }
  if (tripped_ && s_.watchdog_action == WatchdogAction::kSafe)
    return boat::Command{0.0, boat::leeward_boom_sign(obs) * s_.safe_sail_rad};
  if (mode_ == Mode::kManual) return manual_;
  control::PdHeadingParams p;
  p.heading_rad = heading_rad_;
  p.kp = s_.heading_kp;
  p.kd_s = s_.heading_kd_s;
  p.sail_rad = s_.heading_sail_rad;
  boat::Command c = control::PdHeading(p).update(obs, dt_s);
  c.rudder_rad = std::clamp(c.rudder_rad, -s_.max_rudder_rad, s_.max_rudder_rad);
  return c;
}

}  // namespace leeway::live
