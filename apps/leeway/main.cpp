// The leeway command line. No physics here: it loads, runs and writes through the library.

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitRunFailed = 3;

int run_command(const std::string& scenario_path, const std::vector<std::string>& overrides,
                const std::string& out_dir) {
  using namespace leeway;
  const sim::Scenario sc = io::load_scenario(scenario_path, overrides);
  std::filesystem::create_directories(out_dir);
  const sim::ScenarioResult result = sim::run_scenario(sc);
  const sim::RunMetrics metrics = sim::compute_metrics(result.recording, sc.metrics_from_s);
  // Written whether or not the run went bad: what was recorded is kept.
  const std::string csv = out_dir + "/trajectory.csv", json = out_dir + "/summary.json";
  io::write_trajectory_csv(csv, result.recording);
  io::write_json(json, io::summary_json(sc, result, metrics));

  const auto& f = result.final_observation;
  fmt::print("scenario {} ({}), seed {}: {:.1f} s simulated\n", sc.name, sc.source, sc.seed, f.t_s);
  fmt::print("  final position  north {:.1f} m, east {:.1f} m; heading {:.1f} deg, course {:.1f} deg\n",
             f.north_m, f.east_m, core::rad2deg(f.heading_rad), core::rad2deg(f.course_rad));
  fmt::print("  from t = {:.0f} s: speed over ground {:.2f} m/s, through water {:.2f} m/s, heel {:.1f} deg "
             "and drift {:.2f} deg to leeward\n",
             metrics.from_s, metrics.mean_speed_over_ground_mps, metrics.mean_speed_through_water_mps,
             metrics.mean_heel_leeward_deg, metrics.mean_drift_leeward_deg);
  fmt::print("  wrote {} and {}\n", csv, json);
  if (result.failed) {
    fmt::print(stderr, "leeway: {} (run stopped at t = {:.2f} s; {} rows up to then kept in {})\n",
               result.failure, result.failure_time_s, result.recording.rows.size(), csv);
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Leeway: simulation and control of autonomous sailboats"};
  app.set_version_flag("--version", std::string("leeway ") + LEEWAY_VERSION);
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
    return run_command(scenario, overrides, out_dir);
  } catch (const leeway::core::InputError& e) {
    fmt::print(stderr, "leeway: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    fmt::print(stderr, "leeway: {}\n", e.what());
    return kExitBadInput;
  }
}
