#pragma once
// The competition tasks as a benchmark (leeway mission): each built-in task scenario on both
// boats, in NORSOK gusts at 5 and 8 m/s, from several seeds, scored by the referee; WRSC station
// keeping in a current from four directions; and the station keeper from seeded start points.
// The numbers docs/missions.md quotes come from here.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "leeway/mission/referee.hpp"
#include "leeway/sim/progress.hpp"
#include "leeway/sim/recorder.hpp"

namespace leeway::study {

// The task scenarios (scenarios/*.toml) the benchmark runs, in order.
inline constexpr const char* kMissionTasks[] = {"fleet_race", "upwind_beat", "wrsc_station_keeping", "area_scanning"};
// The start points of the keeper test: this task name runs wrsc_station_keeping from them.
inline constexpr const char* kKeeperStarts = "keeper_starts";

struct BoatChoice {
  const char* name;       // "4dof", "3dof"
  const char* model;      // boat.model
  const char* preset;     // boat.preset
};
inline constexpr BoatChoice kMissionBoats[] = {{"4dof", "wille4dof", "wille2017"}, {"3dof", "melin3dof", "viel2018"}};

struct MissionCase {
  std::string task;        // a kMissionTasks entry or kKeeperStarts
  std::string boat;        // a kMissionBoats name
  double wind_mps = 5.0;   // U_m10
  double current_mps = 0.0;
  double current_toward_deg = 0.0;
  std::uint64_t seed = 1;
  double start_north_m = 0.0, start_east_m = 0.0;  // kKeeperStarts only
  std::vector<std::string> overrides;               // what the case sets on the task's scenario (in a
                                                    // MissionRun: and the study's, as run)
};

struct MissionRun {
  MissionCase c;
  mission::Score score;
  bool failed = false;
  std::string failure;
  // Station tasks: the largest distance from the anchor from kSettle_s after the first entry
  // into the radius to the end (m), and whether the run got that far.
  bool settled = false;
  double max_distance_settled_m = 0.0;
  sim::Recording recording;  // kept for the cases a figure is drawn of
};

// Settled: this long after first coming within the station radius (s).
inline constexpr double kSettle_s = 60.0;

struct MissionStudyOptions {
  std::vector<std::string> tasks;  // empty: every task and the keeper starts
  int seeds = 8;
  unsigned jobs = 0;               // 0: one per core
  std::vector<std::string> overrides;  // applied to every run after the case's own
};

// Every case of the benchmark, in a fixed order (task, boat, wind or current, seed).
std::vector<MissionCase> mission_cases(const MissionStudyOptions& options);

// The caller's overrides that the runs of boat `b` take: all of them, except a boat.preset that
// b's model cannot read (a 4-DOF preset given to the study is meant for the 4-DOF boat, not the
// 3-DOF one), which that boat's runs leave out.
std::vector<std::string> overrides_for_boat(const BoatChoice& b, const std::vector<std::string>& overrides);
// overrides_for_boat for each kMissionBoats name; when no boat can take the whole set (a preset
// that fits neither), every boat gets it all and its runs' loading says what is wrong.
std::map<std::string, std::vector<std::string>> overrides_per_boat(const std::vector<std::string>& overrides);

// The cases that stay different runs under the caller's overrides: a case whose every key ends
// with the same value as an earlier case's (the caller set a key the study varies, as
// wind.speed_10m_mps or current.toward_deg) is the same run, and is left out.
std::vector<MissionCase> distinct_cases(const std::vector<MissionCase>& cases, const std::vector<std::string>& overrides);

// Runs the cases (recording kept only for seed 1 at 5 m/s with no current, one per task and
// boat, for figures), each with overrides_per_boat(overrides) of its boat after its own; a run that
// cannot be loaded throws InputError naming its task, boat and seed. `progress` hears the runs
// done; its stop flag ends with sim::Interrupted.
std::vector<MissionRun> run_mission_study(const std::vector<MissionCase>& cases, unsigned jobs,
                                          const std::vector<std::string>& overrides = {},
                                          const sim::Progress* progress = nullptr);

// missions.csv (one row per run) and missions.md (per task, boat and wind: runs completed, the
// score's mean and worst, tacks, gybes, the longest stretch in the no-go zone) in out_dir;
// figures of the kept recordings there too unless `figures` is false. Returns missions.md's text.
std::string write_mission_study(const std::vector<MissionRun>& runs, const std::string& out_dir, bool figures);

}  // namespace leeway::study
