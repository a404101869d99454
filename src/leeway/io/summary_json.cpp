#include "leeway/io/summary_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/version.hpp"

namespace leeway::io {

using core::rad2deg;

nlohmann::ordered_json observation_json(const boat::Observation& o) {
  return {{"t_s", o.t_s},
          {"north_m", o.north_m},
          {"east_m", o.east_m},
          {"heading_deg", rad2deg(o.heading_rad)},
          {"course_deg", rad2deg(o.course_rad)},
          {"speed_over_ground_mps", o.speed_over_ground_mps},
          {"surge_mps", o.surge_mps},
          {"sway_mps", o.sway_mps},
          {"roll_deg", rad2deg(o.roll_rad)},
          {"roll_rate_dps", rad2deg(o.roll_rate_rps)},
          {"yaw_rate_dps", rad2deg(o.yaw_rate_rps)},
          {"rudder_deg", rad2deg(o.rudder_rad)},
          {"sail_deg", rad2deg(o.sail_rad)},
          {"apparent_wind_speed_mps", o.apparent_wind_speed_mps},
          {"apparent_wind_angle_deg", rad2deg(o.apparent_wind_angle_rad)},
          {"true_wind_speed_mps", o.true_wind_speed_mps},
          {"true_wind_from_deg", rad2deg(o.true_wind_from_rad)}};
}

nlohmann::ordered_json metrics_json(const sim::RunMetrics& m) {
  // With no row in the window the means are undefined: null, not 0.
  const auto mean = [&](double v) { return m.samples > 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  return {{"from_s", m.from_s},
          {"samples", m.samples},
          {"distance_north_m", m.distance_north_m},
          {"distance_east_m", m.distance_east_m},
          {"path_length_m", m.path_length_m},
          {"mean_speed_over_ground_mps", mean(m.mean_speed_over_ground_mps)},
          {"mean_speed_through_water_mps", mean(m.mean_speed_through_water_mps)},
          {"mean_heel_leeward_deg", mean(m.mean_heel_leeward_deg)},
          {"max_heel_deg", mean(m.max_heel_deg)},
          {"mean_drift_leeward_deg", mean(m.mean_drift_leeward_deg)},
          {"mean_abs_rudder_deg", mean(m.mean_abs_rudder_deg)},
          {"mean_true_wind_angle_deg", mean(m.mean_true_wind_angle_deg)}};
}

namespace {
nlohmann::ordered_json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
}  // namespace

nlohmann::ordered_json mission_score_json(const mission::Score& s) {
  nlohmann::ordered_json j;
  j["task"] = mission::to_string(s.task);
  j["completed"] = s.completed;
  j["status"] = s.status;
  switch (s.task) {
    case mission::Task::kNone:
      break;
    case mission::Task::kRoute:
    case mission::Task::kFleetRace:
    case mission::Task::kUpwindBeat:
      j["legs_done"] = s.legs_done;
      j["leg_times_s"] = s.leg_times_s;
      j["start_s"] = s.start_s;
      if (s.completed) j["elapsed_s"] = s.elapsed_s;
      if (s.task == mission::Task::kUpwindBeat && s.completed) j["mean_vmg_mps"] = s.mean_vmg_mps;
      break;
    case mission::Task::kStationKeeping:
      j["window_start_s"] = s.start_s;
      // Null when the boat never came within the radius (no window to average over).
      j["mean_distance_m"] = finite_or_null(s.mean_distance_m);
      j["outside_share"] = finite_or_null(s.outside_share);
      break;
    case mission::Task::kAreaScanning:
      j["cells_share"] = s.cells_share;
      j["cells_visited"] = std::count(s.cells_visited.begin(), s.cells_visited.end(), true);
      j["cells"] = s.cells_visited.size();
      break;
  }
  j["tacks"] = s.tacks;
  j["gybes"] = s.gybes;
  j["longest_no_go_s"] = s.longest_no_go_s;
  auto& m = j["manoeuvres"] = nlohmann::ordered_json::array();
  for (const auto& e : s.manoeuvres)
    m.push_back({{"kind", e.kind == mission::Manoeuvre::Kind::kTack ? "tack" : "gybe"},
                 {"t_s", e.t_s},
                 {"north_m", e.at.north_m},
                 {"east_m", e.at.east_m}});
  return j;
}

nlohmann::ordered_json summary_json(const sim::Scenario& sc, const sim::ScenarioResult& r,
                                    const sim::RunMetrics& metrics) {
  nlohmann::ordered_json j;
  j["leeway_version"] = kVersionString;
  j["scenario"] = {{"name", sc.name},
                   {"source", sc.source},
                   {"boat_preset", sc.boat_preset},
                   {"seed", sc.seed},
                   {"duration_s", sc.run.duration_s},
                   {"dt_s", sc.run.dt_s},
                   {"control_dt_s", sc.run.control_dt_s},
                   {"overrides", sc.overrides},
                   {"text", sc.text}};
  j["status"] = r.failed ? "failed" : "ok";
  if (r.failed) j["failure"] = {{"t_s", r.failure_time_s}, {"why", r.failure}};
  j["final"] = observation_json(r.final_observation);
  j["metrics"] = metrics_json(metrics);
  if (r.score.task != mission::Task::kNone) j["mission"] = mission_score_json(r.score);
  // A run cut short on request: the summary says so and where it stopped (its final state is
  // the trajectory's last row).
  if (r.interrupted) {
    j["status"] = "interrupted";
    j["interrupted"] = {{"t_s", r.final_observation.t_s}, {"duration_s", sc.run.duration_s}};
  }
  return j;
}

std::string json_text(const nlohmann::ordered_json& j) {
  // A string that is not UTF-8 (a file name, an override) is written with U+FFFD in place of
  // its invalid bytes rather than refused: the summary of a sound run is always written.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + '\n';
}

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  write_file_atomically(path, json_text(j));
}

void publish_run_outputs(AtomicFile& trajectory, const std::string& summary_path,
                         const nlohmann::ordered_json& summary) {
  AtomicFile json_file(summary_path);
  json_file.stream() << json_text(summary);
  json_file.finish();
  std::error_code ec;
  std::filesystem::remove(summary_path, ec);
  if (ec) throw core::OutputError(fmt::format("{}: cannot be replaced ({})", summary_path, ec.message()));
  trajectory.publish();
  json_file.publish();
}

}  // namespace leeway::io
