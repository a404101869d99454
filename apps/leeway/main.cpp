// The leeway command line. No physics here: it loads, runs and writes through the library.

#include <malloc.h>
#include <signal.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/registry.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/study/course_control_repro.hpp"
#include "leeway/study/points_of_sail.hpp"
#include "leeway/study/position_keeping_repro.hpp"
#include "leeway/study/progress.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/study/sweep.hpp"
#include "leeway/study/sweep_shards.hpp"
#include "leeway/version.hpp"
#include "live_command.hpp"
#include "mission_command.hpp"
#include "polar_command.hpp"

namespace {

// A study runs many simulations in one process, each allocating and freeing the same large
// buffers (the gust table, FFTW's work arrays). By default glibc gives such blocks back to the
// kernel when they are freed (munmap, or trimming the heap's top), and the next run faults the
// pages in again: about 150 page faults a run of the Table 2 scenario, 10 us each on this
// machine (docs/performance.md). Kept in the process, they are reused. The peak does not change:
// freed memory is only held, up to 64 MiB, not added to.
void keep_freed_memory_for_reuse() {
#ifdef __GLIBC__
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest; bigger blocks are still mapped
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitRunFailed = 3;
constexpr int kExitOutput = 4;
// Stopped by SIGINT (Ctrl-C) or SIGTERM: what was finished is written. 128 + SIGINT, as a shell
// reports a command that Ctrl-C ended, for both signals.
constexpr int kExitInterrupted = 130;

// Set by the SIGINT and SIGTERM handlers, read by the work (through sim::Progress). The handler
// does nothing else; it is installed with SA_RESETHAND, so a second Ctrl-C ends the process at once.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_stop_signal(int) { g_stop.store(true, std::memory_order_relaxed); }

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

// The stop flag and, on a terminal, the progress line of `line`.
leeway::sim::Progress progress_to(leeway::study::ProgressLine& line) {
  leeway::sim::Progress p;
  p.stop = &g_stop;
  if (line.enabled()) p.report = [&line](double done, double total) { line.update(done, total); };
  return p;
}

int run_command(const std::string& scenario_path, const std::vector<std::string>& overrides,
                const std::string& out_dir) {
  using namespace leeway;
  const sim::Scenario sc = io::load_scenario(scenario_path, overrides);
  std::filesystem::create_directories(out_dir);
  // One run at a time per folder: a second one exits 4 (the lock goes with the process).
  const io::FolderLock lock(out_dir);
  const std::string csv = out_dir + "/trajectory.csv", json = out_dir + "/summary.json";
  io::remove_stale_temporaries(out_dir, "trajectory.csv");
  io::remove_stale_temporaries(out_dir, "summary.json");
  // The trajectory streams to a temporary as the run goes; both files are renamed into place at
  // the end, the old summary removed first and the new one last, so that summary.json is only
  // ever beside the trajectory it describes, and its presence means the run was complete.
  io::AtomicFile csv_file(csv);
  io::TrajectoryCsvWriter writer(csv_file.stream(), sc.record_forces);
  study::ProgressLine line("s simulated");
  const sim::Progress progress = progress_to(line);
  // The rows stream to the CSV and the metrics are computed as they come: nothing of the run is
  // kept in memory (a 24-hour run at 10 Hz would hold 150 MB of rows).
  const sim::ScenarioResult result = sim::run_scenario(sc, &writer, &progress, /*keep_recording=*/false);
  line.clear();
  writer.finish();
  const sim::RunMetrics& metrics = result.metrics;
  // Written whether or not the run went bad: what was recorded is kept.
  csv_file.finish();
  io::publish_run_outputs(csv_file, json, io::summary_json(sc, result, metrics));

  const auto& f = result.final_observation;
  fmt::print("scenario {} ({}), seed {}: {:.1f} s simulated\n", sc.name, sc.source, sc.seed, f.t_s);
  fmt::print("  final position  north {:.1f} m, east {:.1f} m; heading {:.1f} deg, course {:.1f} deg\n",
             f.north_m, f.east_m, core::compass_deg(f.heading_rad, 1), core::compass_deg(f.course_rad, 1));
  if (metrics.samples > 0)
    fmt::print("  from t = {:.0f} s: speed over ground {:.2f} m/s, through water {:.2f} m/s, heel {:.1f} deg "
               "and drift {:.2f} deg to leeward\n",
               metrics.from_s, metrics.mean_speed_over_ground_mps, metrics.mean_speed_through_water_mps,
               metrics.mean_heel_leeward_deg, metrics.mean_drift_leeward_deg);
  else  // summary.json has null for these
    fmt::print("  no metrics: the run ended before t = {:.0f} s, where they start (run.metrics_from_s)\n", metrics.from_s);
  if (result.score.task != leeway::mission::Task::kNone)
    fmt::print("  mission {}: {}\n", leeway::mission::to_string(result.score.task), leeway::mission::describe(result.score));
  fmt::print("  wrote {} and {}\n", csv, json);
  if (result.failed) {
    fmt::print(stderr, "leeway: {} (run stopped at t = {:.2f} s; {} rows up to then kept in {})\n",
               result.failure, result.failure_time_s, result.rows, csv);
    return kExitRunFailed;
  }
  if (result.interrupted) {
    fmt::print(stderr, "leeway: interrupted at t = {:.2f} s of {:g} s; the {} rows up to then kept in {}, "
               "and {} says \"interrupted\"\n",
               f.t_s, sc.run.duration_s, result.rows, csv, json);
    return kExitInterrupted;
  }
  return kExitOk;
}

// Runs `reproduce(progress)` with a progress line of runs.
template <class F>
auto with_progress(F&& reproduce) {
  leeway::study::ProgressLine line("runs");
  const leeway::sim::Progress progress = progress_to(line);
  auto result = reproduce(&progress);
  line.clear();
  return result;
}

int reproduce_course_control(const std::string& out_dir, const std::vector<std::string>& overrides,
                             const leeway::study::ReproductionOptions& options) {
  const auto runs = with_progress(
      [&](const leeway::sim::Progress* p) { return leeway::study::reproduce_course_control(out_dir, overrides, p, options); });
  fmt::print("paper 1, Table 2 (wind from 310 deg, U_m10 = 5 m/s, 200 s, desired course 0 deg):\n");
  fmt::print("  {:<12} {:>9} {:>9} {:>10} {:>10}   paper\n", "run", "north_m", "east_m", "error_deg", "speed_mps");
  bool failed = false;
  for (const auto& r : runs) {
    const auto& f = r.figures;
    std::string paper = "-";
    for (const auto& p : leeway::study::kPaperTable2)
      if (f.name == p.run) paper = fmt::format("{:.1f} / {:.2f} m, {:.2f} deg", p.north_m, p.east_m, p.error_deg);
    fmt::print("  {:<12} {:>9.1f} {:>9.2f} {:>10.2f} {:>10.2f}   {}{}\n", f.name, f.north_m, f.east_m,
               f.drift_error_deg, f.mean_speed_mps, paper, f.failed ? "  FAILED: " + f.failure : "");
    failed = failed || f.failed;
  }
  fmt::print("  wrote {}/{{heading,course,course_drag}}.csv, summary.json, report.md{}\n", out_dir,
             options.figures ? ", figures/" : "");
  return failed ? kExitRunFailed : kExitOk;
}

int reproduce_points_of_sail(const std::string& out_dir, const std::vector<std::string>& overrides,
                             const leeway::study::ReproductionOptions& options) {
  const auto points = with_progress(
      [&](const leeway::sim::Progress* p) { return leeway::study::reproduce_points_of_sail(out_dir, overrides, p, options); });
  double worst = 0.0;
  bool failed = false;
  for (const auto& p : points) {
    worst = std::max(worst, p.course.drift_error_deg);
    failed = failed || p.course.failed || p.heading.failed;
  }
  fmt::print("points of sail: {} runs per controller; worst course-controller drift {:.3f} deg\n",
             points.size(), worst);
  fmt::print("  wrote {}/points_of_sail.csv, points_of_sail.md{}\n", out_dir,
             options.figures ? ", figures/points_of_sail.png" : "");
  return failed ? kExitRunFailed : kExitOk;
}

int reproduce_position_keeping(const std::string& out_dir, const std::vector<std::string>& overrides,
                               const leeway::study::ReproductionOptions& options) {
  const auto repro = with_progress(
      [&](const leeway::sim::Progress* p) { return leeway::study::reproduce_position_keeping(out_dir, overrides, p, options); });
  bool failed = false;
  for (const auto* set : {&repro.paper, &repro.four_dof}) {
    using leeway::study::KeepingFigures;
    int reached = 0;
    for (const auto& r : *set) {
      failed = failed || r.failed;
      if (r.figures.reached) ++reached;
    }
    const auto* worst = leeway::study::worst_run(*set, &KeepingFigures::max_distance_after_entry_m, &KeepingFigures::reached);
    fmt::print("{}: {} of {} runs reached the target area (d_T = {:g} m)\n",
               set == &repro.paper ? "paper 2, position keeping" : "  the same on paper 1's 4-DOF boat",
               reached, set->size(), set->front().d_T_m);
    if (worst)
      fmt::print("  worst distance after entry {:.2f} m ({}start {}){}\n", worst->figures.max_distance_after_entry_m,
                 worst->wind_case ? fmt::format("case {}, ", worst->wind_case) : std::string(), worst->start,
                 set == &repro.paper ? "; paper: under 6.4 m" : "");
    if (const auto* settled = leeway::study::worst_run(*set, &KeepingFigures::max_distance_settled_m, &KeepingFigures::settled))
      fmt::print("  from {:g} s after entry on: {:.2f} m ({}start {})\n", leeway::study::kSettleAfterEntry_s,
                 settled->figures.max_distance_settled_m,
                 settled->wind_case ? fmt::format("case {}, ", settled->wind_case) : std::string(), settled->start);
  }
  fmt::print("  wrote {}/case*.csv, 4dof_*.csv, summary.json, report.md{}\n", out_dir,
             options.figures ? ", figures/" : "");
  return failed ? kExitRunFailed : kExitOk;
}

int sweep_command(const std::string& scenario, const std::vector<std::string>& overrides,
                  const std::vector<std::string>& vary, const std::string& out_dir, unsigned jobs,
                  const std::string& shard) {
  std::vector<leeway::study::SweepAxis> axes;
  for (const auto& v : vary) axes.push_back(leeway::study::parse_axis(v));
  leeway::study::SweepOptions options;
  options.jobs = jobs;
  if (!shard.empty()) std::tie(options.shard, options.shards) = leeway::study::parse_shard(shard);
  std::filesystem::create_directories(out_dir);
  const leeway::io::FolderLock lock(out_dir);  // one sweep or run at a time per folder
  leeway::io::remove_stale_temporaries(out_dir, "sweep.csv");
  leeway::io::remove_stale_temporaries(out_dir, leeway::study::kShardManifest);
  leeway::study::ProgressLine line("runs");
  const leeway::sim::Progress progress = progress_to(line);
  options.progress = &progress;
  const std::string csv = out_dir + "/sweep.csv";
  // The rows stream into sweep.csv's temporary as the runs end; it is renamed into place at the end.
  const auto out = leeway::study::sweep_to_csv(csv, scenario, overrides, axes, options);
  line.clear();
  if (!shard.empty()) {
    const auto sc = leeway::io::load_scenario(scenario, overrides);
    leeway::study::ShardManifest m;
    m.shard = options.shard;
    m.shards = options.shards;
    m.combinations = out.combinations;
    m.runs = out.selected;
    m.finished = out.finished;
    m.complete = !out.interrupted;
    m.grid = leeway::study::grid_fingerprint(sc.text, sc.source, overrides, axes);
    m.scenario = scenario;
    m.overrides = overrides;
    m.vary = vary;
    leeway::study::write_shard_manifest(out_dir, m);
  }
  fmt::print("sweep of {}{}: {} runs, {} failed, {} refused as bad input; wrote {}{}\n", scenario,
             shard.empty() ? std::string() : fmt::format(", shard {} of {} ({} of {} combinations)", options.shard,
                                                         options.shards, out.selected, out.combinations),
             out.finished, out.failed, out.bad_input, csv,
             shard.empty() ? std::string() : " and " + out_dir + "/" + leeway::study::kShardManifest);
  if (out.bad_input)
    fmt::print(stderr, "leeway: {} of {} combinations refused as bad input (their rows in {}); the first, {}: {}\n",
               out.bad_input, out.finished, csv, fmt::join(out.first_bad_overrides, " "), out.first_bad_message);
  if (out.interrupted) {
    fmt::print(stderr, "leeway: sweep interrupted: {} of {} runs finished, their rows written to {} "
               "(the runs not finished are omitted)\n", out.finished, out.selected, csv);
    return kExitInterrupted;
  }
  return out.bad_input ? kExitBadInput : out.failed ? kExitRunFailed : kExitOk;
}

int sweep_merge_command(const std::string& out_dir, const std::vector<std::string>& shard_dirs) {
  std::filesystem::create_directories(out_dir);
  const leeway::io::FolderLock lock(out_dir);
  leeway::io::remove_stale_temporaries(out_dir, "sweep.csv");
  const std::string csv = out_dir + "/sweep.csv";
  const std::size_t rows = leeway::study::merge_sweep_shards(csv, shard_dirs);
  fmt::print("sweep merge: {} shards, {} rows; wrote {}\n", shard_dirs.size(), rows, csv);
  return kExitOk;
}

int boats_command(const std::string& model) {
  const auto& reg = leeway::sim::registry();
  if (model.empty()) {
    for (const auto& name : reg.boat_names()) {
      const auto* b = reg.boat(name);
      fmt::print("{:<12} {} (preset: {})\n", name, b->description,
                 b->default_preset.empty() ? "none" : b->default_preset);
    }
    return kExitOk;
  }
  const auto* b = reg.boat(model);
  if (!b)
    throw leeway::core::InputError(fmt::format("leeway boats {}: no such boat model (known: {})", model,
                                               fmt::join(reg.boat_names(), ", ")));
  fmt::print("{}: {}; its [boat] parameters (a preset gives them all, a scenario may override any):\n",
             model, b->description);
  for (const auto& p : b->parameters)
    fmt::print("  {:<24} {:<20} {:<9} {}\n", p.key,
               std::isnan(p.min) ? std::string("text") : fmt::format("[{:g}, {:g}]", p.min, p.max), p.unit, p.meaning);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory_for_reuse();
  CLI::App app{"Leeway: simulation and control of autonomous sailboats"};
  app.set_version_flag("--version", std::string("leeway ") + leeway::kVersionString);
  app.require_subcommand(1);

  std::string scenario = leeway::io::kDefaultScenario;
  std::vector<std::string> overrides;
  std::string out_dir = "out";
  auto* run = app.add_subcommand("run", "Run a scenario and write DIR/trajectory.csv and DIR/summary.json");
  run->add_option("scenario", scenario,
                  "Scenario file, or the name of a built-in scenario (default: " +
                      std::string(leeway::io::kDefaultScenario) + ")");
  run->add_option("--set", overrides, "Override a scenario value: key=value (repeatable), e.g. wind.from_deg=300")
      ->allow_extra_args(false);  // one key=value per --set: a scenario file may follow
  run->add_option("--out", out_dir, "Output folder (default: out)");

  auto* list = app.add_subcommand("scenarios", "List the built-in scenarios");
  std::string boat_name;
  auto* boats = app.add_subcommand("boats", "List the boat models (boat.model), or one model's parameters");
  boats->add_option("model", boat_name, "A boat model: list its [boat] parameters with units and ranges");
  auto* controllers = app.add_subcommand("controllers", "List the controllers (controller.type)");

  std::string what = "all";
  std::vector<std::string> repro_overrides;
  std::string repro_out = "out";
  auto* repro = app.add_subcommand("reproduce", "Reproduce a paper's results: figures, tables, summary.json");
  repro->add_option("what", what,
                    "course-control (paper 1), points-of-sail (paper 1's run at 50-150 deg), "
                    "position-keeping (paper 2), or all (default)")
      ->check(CLI::IsMember({"course-control", "points-of-sail", "position-keeping", "all"}));
  repro->add_option("--set", repro_overrides, "Override a value in every run: key=value (repeatable)")
      ->allow_extra_args(false);
  repro->add_option("--out", repro_out,
                    "Output folder (default: out); `all` writes one subfolder per reproduction");
  unsigned repro_jobs = 0;
  repro->add_option("--jobs", repro_jobs, "Runs in parallel (default 0: one per core); results do not depend on it");
  bool repro_no_figures = false;
  repro->add_flag("--no-figures", repro_no_figures, "Write the tables and data only: no figures/ (no gnuplot)");

  std::string sweep_scenario;
  std::vector<std::string> sweep_overrides, sweep_vary;
  std::string sweep_out = "out";
  auto* sweep = app.add_subcommand("sweep", "Run a scenario over a grid of values and tabulate its metrics");
  // Required unless `sweep merge` is given (checked after parsing).
  sweep->add_option("scenario", sweep_scenario, "Scenario file or built-in name");
  sweep->add_option("--vary", sweep_vary, "key=v1,v2,... or key=start:stop:step (repeatable: the grid is their product)")
      ->allow_extra_args(false);
  sweep->add_option("--set", sweep_overrides, "Override a value in every run: key=value (repeatable)")
      ->allow_extra_args(false);
  sweep->add_option("--out", sweep_out, "Output folder (default: out); writes sweep.csv");
  unsigned sweep_jobs = 0;
  sweep->add_option("--jobs", sweep_jobs, "Runs in parallel (default 0: one per core); results do not depend on it");
  std::string sweep_shard;
  sweep->add_option("--shard", sweep_shard,
                    "K/N: run only shard K of N (the combinations whose index mod N is K, 0 <= K < N) and write "
                    "its sweep.csv and shard.json; `leeway sweep merge` joins the N shards");
  std::string merge_out;
  std::vector<std::string> merge_dirs;
  auto* merge = sweep->add_subcommand(
      "merge", "Join the --out folders of the N shards of a sweep into OUT/sweep.csv, the same as one unsharded run");
  merge->add_option("out", merge_out, "Output folder: writes OUT/sweep.csv")->required();
  merge->add_option("shards", merge_dirs, "The shards' --out folders, all N of them, in any order")->required();

  leeway::app::LiveOptions live_options;
  double live_speed = 1.0;
  auto* live = app.add_subcommand("live", "Run a scenario in real time as a boat on the network: NMEA 0183 out, "
                                          "the helm in (docs/live.md); Ctrl-C stops and writes DIR/trajectory.csv, summary.json");
  live->add_option("scenario", live_options.scenario, "Scenario file or built-in name (default: live_harbour)");
  live->add_option("--set", live_options.overrides, "Override a scenario value: key=value (repeatable), e.g. live.tcp_port=0")
      ->allow_extra_args(false);
  live->add_option("--out", live_options.out_dir, "Output folder (default: out)");
  auto* live_speed_opt = live->add_option("--speed", live_speed, "Multiple of real time (0: as fast as possible; default: live.speed)");

  leeway::cli::PolarOptions polar_options;
  auto* polar = leeway::cli::add_polar_command(app, polar_options);
  leeway::cli::MissionOptions mission_options;
  auto* mission = leeway::cli::add_mission_command(app, mission_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (*list) {
      for (const auto& name : leeway::io::builtin_scenarios()) fmt::print("{}\n", name);
      return kExitOk;
    }
    if (*boats) return boats_command(boat_name);
    if (*controllers) {
      const auto& reg = leeway::sim::registry();
      for (const auto& name : reg.controller_names())
        fmt::print("{:<20} {}\n", name, reg.controller(name)->description);
      return kExitOk;
    }
    if (*repro || *sweep || *run || *live || *polar || *mission) install_stop_handlers();
    if (*live) {
      if (*live_speed_opt) live_options.speed = live_speed;
      return leeway::app::live_command(live_options, g_stop);
    }
    if (*polar) {
      leeway::study::ProgressLine line("points");
      const leeway::sim::Progress progress = progress_to(line);
      try {
        const int rc = leeway::cli::polar_command(polar_options, &progress);
        line.clear();
        return rc;
      } catch (const leeway::sim::Interrupted&) {
        line.clear();
        fmt::print(stderr, "leeway: polar interrupted: nothing written\n");
        return kExitInterrupted;
      }
    }
    if (*mission) {
      leeway::study::ProgressLine line("runs");
      const leeway::sim::Progress progress = progress_to(line);
      try {
        const int rc = leeway::cli::mission_command(mission_options, &progress);
        line.clear();
        return rc;
      } catch (const leeway::sim::Interrupted&) {
        line.clear();
        fmt::print(stderr, "leeway: mission interrupted: nothing written\n");
        return kExitInterrupted;
      }
    }
    if (*repro) {
      // Every scenario the reproductions load must take the overrides, checked before any runs.
      if (what == "course-control" || what == "points-of-sail" || what == "all")
        leeway::io::load_scenario("course_control", repro_overrides);
      if (what == "position-keeping" || what == "all") {
        leeway::io::load_scenario("position_keeping", repro_overrides);
        leeway::io::load_scenario("station_keeping_4dof", repro_overrides);
      }
      int rc = kExitOk;
      std::string current;
      // Every figure of the command drawn by one gnuplot process, at the end (or when interrupted:
      // those of the reproductions already complete).
      leeway::report::FigureBatch figures;
      leeway::study::ReproductionOptions options;
      options.jobs = repro_jobs;
      options.figures = !repro_no_figures;
      options.batch = &figures;
      try {
        if (what == "course-control" || what == "all") {
          current = what == "all" ? repro_out + "/course-control" : repro_out;
          rc = std::max(rc, reproduce_course_control(current, repro_overrides, options));
        }
        if (what == "points-of-sail" || what == "all") {
          current = what == "all" ? repro_out + "/points-of-sail" : repro_out;
          rc = std::max(rc, reproduce_points_of_sail(current, repro_overrides, options));
        }
        if (what == "position-keeping" || what == "all") {
          current = what == "all" ? repro_out + "/position-keeping" : repro_out;
          rc = std::max(rc, reproduce_position_keeping(current, repro_overrides, options));
        }
      } catch (const leeway::sim::Interrupted&) {
        figures.draw();
        fmt::print(stderr, "leeway: reproduction interrupted: nothing written to {} (a reproduction is "
                   "written whole or not at all){}\n", current,
                   what == "all" && current != repro_out + "/course-control" ? "; the ones before it are complete" : "");
        return kExitInterrupted;
      }
      figures.draw();
      return rc;
    }
    if (*merge) return sweep_merge_command(merge_out, merge_dirs);
    if (*sweep) {
      if (sweep_scenario.empty() || sweep_vary.empty())
        throw leeway::core::InputError("sweep: a scenario and at least one --vary are required "
                                       "(or `leeway sweep merge OUT SHARD_DIRS...`)");
      return sweep_command(sweep_scenario, sweep_overrides, sweep_vary, sweep_out, sweep_jobs, sweep_shard);
    }
    return run_command(scenario, overrides, out_dir);
  } catch (const leeway::core::InputError& e) {
    fmt::print(stderr, "leeway: {}\n", e.what());
    return kExitBadInput;
  } catch (const leeway::core::OutputError& e) {
    fmt::print(stderr, "leeway: {}\n", e.what());
    return kExitOutput;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "leeway: {}\n", e.what());
    return kExitOutput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "leeway: internal error: {}\n", e.what());
    return kExitInternal;
  }
}
