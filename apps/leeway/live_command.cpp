#include "live_command.hpp"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/geo/geo_settings.hpp"
#include "leeway/geo/utc_time.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/live/live_settings.hpp"
#include "leeway/live/session.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/mission_observer.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::app {

namespace {

// As main.cpp's.
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 3;
constexpr int kExitInterrupted = 130;

nlohmann::ordered_json report_json(const live::LiveReport& r, const live::LiveSettings& s, const geo::GeoSettings& g,
                                   int tcp_port) {
  nlohmann::ordered_json j;
  j["speed"] = s.speed;
  j["wall_s"] = r.wall_s;
  j["simulated_s"] = r.simulated_s;
  j["origin"] = {{"lat_deg", g.origin_lat_deg}, {"lon_deg", g.origin_lon_deg}};
  j["start_utc"] = geo::iso_utc(g.start_epoch_s);
  j["tcp_port"] = tcp_port;
  if (s.speed > 0.0) {
    nlohmann::ordered_json minutes = nlohmann::ordered_json::array();
    for (const auto& m : r.lag_minutes)
      minutes.push_back({{"minute", m.minute + 1}, {"steps", m.steps}, {"mean_lag_ms", m.mean_s * 1e3},
                         {"worst_lag_ms", m.worst_s * 1e3}, {"slipped_s", m.slipped_s}});
    j["lag"] = {{"mean_ms", r.mean_lag_s * 1e3}, {"worst_ms", r.worst_lag_s * 1e3}, {"slipped_s", r.slipped_s},
                {"kept_up", r.slipped_s == 0.0}, {"per_minute", minutes}};
  }
  nlohmann::ordered_json sent;
  for (live::Sentence k : live::kAllSentences) sent[live::sentence_key(k)] = r.sent[static_cast<std::size_t>(k)];
  j["sentences_sent"] = sent;
  j["tcp_bytes_sent"] = r.tcp_bytes;
  j["most_tcp_clients"] = r.max_clients;
  if (s.sitl_port >= 0) j["sitl_frames"] = r.sitl_frames;
  j["commands"] = {{"accepted", r.commands_accepted}, {"refused", r.commands_refused},
                   {"watchdog_trips", r.watchdog_trips}};
  return j;
}

}  // namespace

int live_command(const LiveOptions& o, const std::atomic<bool>& stop) {
  geo::GeoSettings geo_settings;
  live::LiveSettings live_settings;
  const std::vector<io::SectionReader> sections = {
      {"geo", [&](core::ParamReader& r, const sim::Scenario&) { geo_settings = geo::read_geo_settings(r); }},
      {"live",
       [&](core::ParamReader& r, const sim::Scenario& sc) {
         live_settings = live::read_live_settings(r, sc.run.control_dt_s);
       }},
  };
  const sim::Scenario sc = io::load_scenario(o.scenario, o.overrides, sections);
  if (o.speed) {
    if (!(*o.speed >= 0.0 && *o.speed <= 1000.0))
      throw core::InputError(fmt::format("--speed {}: outside [0, 1000] (0: as fast as possible)", *o.speed));
    live_settings.speed = *o.speed;
  }

  // The sockets first: a port in use or a bad address is refused before the output folder is
  // made, so a refusal leaves nothing behind.
  auto simulator = sim::make_simulator(sc);
  std::unique_ptr<live::LiveSession> session;
  try {
    session = std::make_unique<live::LiveSession>(*simulator, live_settings, geo_settings, sc.seed);
  } catch (const std::runtime_error& e) {
    // An address that is not one is named where live.bind was given (a --set, a file's line).
    const std::string what = e.what();
    if (what.rfind("live.bind", 0) == 0) throw core::InputError(fmt::format("{}: {}", live_settings.bind_at, what));
    throw core::InputError(fmt::format("{}: [live]: {}", sc.source, what));
  }

  std::filesystem::create_directories(o.out_dir);
  const io::FolderLock lock(o.out_dir);
  const std::string csv = o.out_dir + "/trajectory.csv", json = o.out_dir + "/summary.json";
  io::remove_stale_temporaries(o.out_dir, "trajectory.csv");
  io::remove_stale_temporaries(o.out_dir, "summary.json");
  io::AtomicFile csv_file(csv);
  io::TrajectoryCsvWriter writer(csv_file.stream(), sc.record_forces);
  sim::Recorder recorder(sc.record_forces);
  simulator->add_observer(writer);
  simulator->add_observer(recorder);
  // A [mission] is judged as `leeway run` judges it, every control instant; the live run goes on
  // past the finish until its end or Ctrl-C (the boat on the network does not vanish there).
  sim::MissionObserver referee(sc.mission, {}, {});
  if (sc.mission.task != mission::Task::kNone) simulator->add_observer(referee, sc.run.control_dt_s);

  // What is served where, on one line, before the run starts.
  std::string served = fmt::format("NMEA 0183 on tcp://{}:{} (helm commands in on it too)", live_settings.bind,
                                   session->tcp_port());
  if (const auto p = session->command_udp_port()) served += fmt::format(", helm commands on udp://{}:{}", live_settings.bind, *p);
  if (const auto d = session->udp_destination(); !d.empty()) served += ", NMEA 0183 by udp to " + d;
  if (const auto p = session->sitl_port())
    served += fmt::format(", ArduPilot SITL JSON physics on udp://{}:{} (lockstep: ArduPilot sets the pace)",
                          live_settings.bind, *p);
  fmt::print("leeway live: {} ({}), seed {}, from {} at {:.5f} {:.5f}; {}; {}; Ctrl-C stops and writes {}\n", sc.name,
             sc.source, sc.seed, geo::iso_utc(geo_settings.start_epoch_s), geo_settings.origin_lat_deg,
             geo_settings.origin_lon_deg, served,
             live_settings.sitl_port >= 0 ? std::string("paced by ArduPilot")
             : live_settings.speed > 0.0 ? fmt::format("{:g} x real time", live_settings.speed)
                                       : std::string("as fast as possible"),
             o.out_dir);
  std::fflush(stdout);

  const live::LiveReport rep = session->run(&stop, [](const std::string& line) {
    fmt::print("{}\n", line);
    std::fflush(stdout);
  });
  const int tcp_port = session->tcp_port();
  session.reset();  // the ports close before the files are written

  writer.finish();
  sim::ScenarioResult result;
  result.recording = recorder.take();
  result.failed = simulator->status() == sim::Status::kFailed;
  result.failure = simulator->failure();
  result.failure_time_s = simulator->failure_time();
  result.interrupted = rep.interrupted;
  result.score = referee.score();
  result.final_observation = result.recording.rows.empty() ? simulator->observation()
                                                           : result.recording.rows.back().obs;
  const sim::RunMetrics metrics = sim::compute_metrics(result.recording, sc.metrics_from_s);
  csv_file.finish();
  auto summary = io::summary_json(sc, result, metrics);
  summary["live"] = report_json(rep, live_settings, geo_settings, tcp_port);
  io::publish_run_outputs(csv_file, json, summary);

  const auto& f = result.final_observation;
  fmt::print("leeway live: {:.1f} s simulated in {:.1f} s", rep.simulated_s, rep.wall_s);
  if (live_settings.speed > 0.0)
    fmt::print("; lag mean {:.2f} ms, worst {:.2f} ms{}", rep.mean_lag_s * 1e3, rep.worst_lag_s * 1e3,
               rep.slipped_s > 0.0 ? fmt::format(", COULD NOT KEEP UP (slipped {:.2f} s)", rep.slipped_s)
                                   : std::string(", kept up"));
  fmt::print("; commands {} accepted, {} refused; watchdog tripped {} times\n", rep.commands_accepted,
             rep.commands_refused, rep.watchdog_trips);
  fmt::print("  final position north {:.1f} m, east {:.1f} m; heading {:.1f} deg\n", f.north_m, f.east_m,
             core::compass_deg(f.heading_rad, 1));
  if (sc.mission.task != mission::Task::kNone)
    fmt::print("  mission {}: {}\n", mission::to_string(result.score.task), mission::describe(result.score));
  fmt::print("  wrote {} ({} rows) and {}\n", csv, result.recording.rows.size(), json);
  if (result.failed) {
    fmt::print(stderr, "leeway: {} (run stopped at t = {:.2f} s; rows up to then kept in {})\n", result.failure,
               result.failure_time_s, csv);
    return kExitRunFailed;
  }
  if (result.interrupted) {
    fmt::print(stderr, "leeway: live run stopped at t = {:.2f} s; the {} rows up to then kept in {}, and {} says "
               "\"interrupted\"\n", f.t_s, result.recording.rows.size(), csv, json);
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace leeway::app
