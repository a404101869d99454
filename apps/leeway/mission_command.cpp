// leeway mission: the competition tasks as a benchmark on both boats (study/missions.hpp does the
// work).

#include "mission_command.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "leeway/io/atomic_file.hpp"
#include "leeway/study/missions.hpp"

namespace leeway::cli {

CLI::App* add_mission_command(CLI::App& app, MissionOptions& o) {
  auto* c = app.add_subcommand("mission", "The competition tasks (fleet race, upwind beat, WRSC station keeping, area "
                                          "scanning) and the station keeper's start points, on both boats, scored: "
                                          "DIR/missions.csv, missions.md, figures/");
  std::vector<std::string> names(std::begin(study::kMissionTasks), std::end(study::kMissionTasks));
  names.push_back(study::kKeeperStarts);
  c->add_option("tasks", o.tasks, "Tasks to run (default: all): " + fmt::format("{}", fmt::join(names, ", ")))
      ->check(CLI::IsMember(names));
  c->add_option("--set", o.overrides, "Override a value of every run's scenario: key=value (repeatable)")
      ->allow_extra_args(false);
  c->add_option("--seeds", o.seeds, "Seeds per case (default: 8)")->check(CLI::Range(1, 1000));
  c->add_option("--out", o.out_dir, "Output folder (default: out)");
  c->add_option("--jobs", o.jobs, "Runs in parallel (default 0: one per core); results do not depend on it");
  c->add_flag("--no-figures", o.no_figures, "Write the tables only");
  return c;
}

int mission_command(const MissionOptions& o, const sim::Progress* progress) {
  study::MissionStudyOptions s;
  s.tasks = o.tasks;
  s.seeds = o.seeds;
  const auto all = study::mission_cases(s);
  const auto cases = study::distinct_cases(all, o.overrides);
  if (cases.size() < all.size())
    fmt::print(stderr,
               "leeway mission: the overrides set a value the study varies: {} of its {} runs are the same run as "
               "another and are run once ({} runs)\n",
               all.size() - cases.size(), all.size(), cases.size());
  std::filesystem::create_directories(o.out_dir);
  const io::FolderLock lock(o.out_dir);
  // A preset fits one boat's model: the study gives it to that boat's runs only.
  const auto per_boat = study::overrides_per_boat(o.overrides);
  for (const auto& b : study::kMissionBoats)
    if (per_boat.at(b.name).size() != o.overrides.size())
      fmt::print(stderr, "leeway mission: the boat.preset given is not a {} preset: the {} runs keep their own ({})\n",
                 b.model, b.name, b.preset);
  const auto start = std::chrono::steady_clock::now();
  const auto runs = study::run_mission_study(cases, o.jobs, o.overrides, progress);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string md = study::write_mission_study(runs, o.out_dir, !o.no_figures);
  const auto failed = std::count_if(runs.begin(), runs.end(), [](const study::MissionRun& r) { return r.failed; });
  fmt::print("missions: {} runs in {:.1f} s, {} failed\n{}", runs.size(), wall, failed, md);
  fmt::print("  wrote {0}/missions.csv, {0}/missions.md{1}\n", o.out_dir, o.no_figures ? "" : fmt::format(", {}/figures/", o.out_dir));
  for (const auto& r : runs)
    if (r.failed) fmt::print(stderr, "leeway: {} {} seed {}: {}\n", r.c.task, r.c.boat, r.c.seed, r.failure);
  return failed ? 3 : 0;
}

}  // namespace leeway::cli
