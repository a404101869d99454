#pragma once
// Paper 1's section 4: the heading controller, the course controller and Leeway's drag-inclusive
// variant on the paper's run, with Table 2 and Figures 3-5 (leeway reproduce course-control).

#include <string>
#include <vector>

#include "leeway/sim/metrics.hpp"
#include "leeway/sim/progress.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"
#include "leeway/study/reproduction_options.hpp"

namespace leeway::study {

// Table 2 of paper 1 (the x/y labels swapped back, see NOTES.md): displacement and the error
// |atan(east/north)|. Typed in from the paper, for comparison only.
struct PaperTable2Row {
  const char* run;
  double north_m, east_m, error_deg;
};
inline constexpr PaperTable2Row kPaperTable2[] = {{"heading", 583.1, 32.9, 3.23},
                                                  {"course", 543.7, -2.15, 0.22}};

// How far a run strayed from its desired course.
struct CourseRunFigures {
  std::string name;             // "heading", "course", "course_drag"
  double north_m = 0, east_m = 0;
  double along_m = 0;           // along the desired course (m)
  double cross_m = 0;           // across it, positive to starboard (m)
  double drift_error_deg = 0;   // |atan(cross / along)|: the paper's error
  double signed_drift_deg = 0;  // atan(cross / along), positive to leeward
  double mean_speed_mps = 0;    // over ground, whole run
  double mean_roll_deg = 0;     // heel, positive to leeward, whole run
  bool failed = false;
  std::string failure;
};

// The figures of one run of the course-control scenario, judged against course chi_d with the
// wind coming from `wind_from_rad`.
CourseRunFigures course_run_figures(const std::string& name, const sim::Recording& rec,
                                    double course_rad, double wind_from_rad);

struct CourseControlRun {
  sim::Scenario scenario;
  sim::ScenarioResult result;
  CourseRunFigures figures;
};

// Runs scenarios/course_control.toml in the three modes (extra `overrides` on all three), on
// `jobs` threads (0: one per core), and returns the runs in the order heading, course,
// course_drag. `progress` hears the runs done of 3; its stop flag ends the work between runs or
// within one, with sim::Interrupted thrown.
std::vector<CourseControlRun> run_course_control(const std::vector<std::string>& overrides = {},
                                                 const sim::Progress* progress = nullptr,
                                                 unsigned jobs = 0);

// Runs them and writes, under out_dir: heading.csv, course.csv, course_drag.csv, summary.json,
// report.md and figures/fig3_wind.png, fig4_position.png, fig5_course.png (with their .gp and
// .csv sources; none of figures/ when options.figures is false). Returns the runs. Interrupted
// (sim::Interrupted), it writes nothing.
std::vector<CourseControlRun> reproduce_course_control(const std::string& out_dir,
                                                       const std::vector<std::string>& overrides = {},
                                                       const sim::Progress* progress = nullptr,
                                                       const ReproductionOptions& options = {});

// Runs `scenario` for a reproduction: with `progress`'s stop flag only (a reproduction reports
// runs, not seconds); throws sim::Interrupted when the flag is set before or during the run.
sim::ScenarioResult run_for_reproduction(const sim::Scenario& scenario, const sim::Progress* progress);

}  // namespace leeway::study
