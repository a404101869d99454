#pragma once
// Paper 2's section 5: the 3-DOF boat reaching the target and keeping it in six wind cases, from
// several starts (leeway reproduce position-keeping).

#include <string>
#include <vector>

#include "leeway/sim/progress.hpp"
#include "leeway/sim/recorder.hpp"
#include "leeway/study/reproduction_options.hpp"

namespace leeway::study {

// One of section 5.1's wind cases: a_tw = speed + speed_amp sin(2 pi t), psi_tw = pi/2 +
// dir_amp sin(2 pi t) (toward), so the wind comes from 270 deg + dir_amp sin(2 pi t).
struct WindCase {
  int number;
  double speed_mps, speed_amplitude_mps, direction_amplitude_deg;
};
inline constexpr WindCase kPaper2Cases[] = {
    {1, 10, 0, 0}, {2, 5, 0, 0}, {3, 10, 5, 0}, {4, 10, 0, 15}, {5, 10, 5, 15}, {6, 10, 5, 30}};

// A start position relative to the target and the mean wind, at rest, facing the target.
struct Start {
  const char* name;  // "downwind", "upwind", "north", "south"
  double north_m, east_m;
};
// 60 m downwind (east), upwind (west) and to either side (north, south) of the target (0, 0).
inline constexpr Start kPaper2Starts[] = {
    {"downwind", 0, 60}, {"upwind", 0, -60}, {"north", 60, 0}, {"south", -60, 0}};

struct KeepingFigures {
  bool reached = false;            // came within d_T of the target
  double time_to_reach_s = 0;      // first time within d_T (s)
  double max_distance_after_entry_m = 0;
  // From kSettleAfterEntry_s after entry on: the boat crosses d_T at entry, so the maximum from
  // entry is the entry distance itself (just under d_T) and cannot be set against the paper's
  // 6.4 m; this one can. `settled` is false when the run ends first (nothing measured).
  bool settled = false;
  double max_distance_settled_m = 0;
  double mean_distance_after_entry_m = 0;
  double final_distance_m = 0;
};

inline constexpr double kSettleAfterEntry_s = 10.0;

// Distance statistics of a recording against target (0, 0) and radius d_T.
KeepingFigures keeping_figures(const sim::Recording& rec, double d_T_m);

struct KeepingRun {
  int wind_case;                   // 1-6 for paper 2's cases, 0 for the 4-DOF boat's NORSOK wind
  std::string start;
  double start_north_m, start_east_m;
  double d_T_m, d_M_m;             // the controller's target and pre-arrival radii (m)
  double duration_s;
  KeepingFigures figures;
  bool failed = false;
  std::string failure;
  sim::Recording recording;
};

// The run with the largest `figure` among those where `measured` holds (the first on a tie);
// null if none. E.g. worst_run(runs, &KeepingFigures::max_distance_settled_m, &KeepingFigures::settled).
const KeepingRun* worst_run(const std::vector<KeepingRun>& runs, double KeepingFigures::*figure,
                            bool KeepingFigures::*measured);

// The built-in scenario `scenario` (position_keeping or a variant) for every case and start;
// `overrides` apply to all runs. `progress` hears the runs done of the total; its stop flag ends
// the work with sim::Interrupted thrown (as for the 4-DOF runs below). The runs go to `jobs`
// threads (0: one per core).
std::vector<KeepingRun> run_position_keeping(const std::string& scenario = "position_keeping",
                                             const std::vector<std::string>& overrides = {},
                                             const sim::Progress* progress = nullptr,
                                             unsigned jobs = 0);

// The same strategy on paper 1's 4-DOF boat (scenarios/station_keeping_4dof.toml) from the same
// four starts, 60 m from the target, at rest, facing it.
std::vector<KeepingRun> run_station_keeping_4dof(const std::vector<std::string>& overrides = {},
                                                 const sim::Progress* progress = nullptr,
                                                 unsigned jobs = 0);

struct PositionKeepingReproduction {
  std::vector<KeepingRun> paper;     // the 3-DOF boat in the six cases
  std::vector<KeepingRun> four_dof;  // paper 1's boat
};

// Runs both (`overrides` on every run) and writes under out_dir: case<N>_<start>.csv and
// 4dof_<start>.csv per run, summary.json, report.md, figures/tracks_case<N>.png, tracks_4dof.png
// and distance.png (not figures/ when options.figures is false). The 3-DOF and 4-DOF runs share
// one pool of options.jobs threads. Interrupted (sim::Interrupted), it writes nothing.
PositionKeepingReproduction reproduce_position_keeping(const std::string& out_dir,
                                                       const std::vector<std::string>& overrides = {},
                                                       const sim::Progress* progress = nullptr,
                                                       const ReproductionOptions& options = {});

}  // namespace leeway::study
