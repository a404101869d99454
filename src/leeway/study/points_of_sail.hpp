#pragma once
// The course-control run of paper 1 repeated at true wind angles from 50 to 150 deg off the bow,
// on both tacks, under the heading and the course controller (leeway reproduce points-of-sail).

#include <string>
#include <vector>

#include "leeway/study/course_control_repro.hpp"

namespace leeway::study {

struct PointOfSail {
  double true_wind_angle_deg;  // off the desired course, 50..150
  const char* tack;            // "port" (wind from port) or "starboard"
  CourseRunFigures heading;    // under the heading controller
  CourseRunFigures course;     // under the course controller
};

// Runs every angle of [first, last] in `step` on both tacks, on `jobs` threads (0: one per core);
// extra overrides apply to all runs. `progress` hears the runs done of the total (two per
// point); its stop flag ends the work with sim::Interrupted thrown.
std::vector<PointOfSail> run_points_of_sail(double first_deg = 50, double last_deg = 150,
                                            double step_deg = 10,
                                            const std::vector<std::string>& overrides = {},
                                            const sim::Progress* progress = nullptr,
                                            unsigned jobs = 0);

// Runs them and writes points_of_sail.csv, points_of_sail.md and figures/points_of_sail.png under
// out_dir (not the figure when options.figures is false). Interrupted (sim::Interrupted), it
// writes nothing.
std::vector<PointOfSail> reproduce_points_of_sail(const std::string& out_dir,
                                                  const std::vector<std::string>& overrides = {},
                                                  const sim::Progress* progress = nullptr,
                                                  const ReproductionOptions& options = {});

}  // namespace leeway::study
