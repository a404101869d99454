#include "leeway/study/points_of_sail.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "leeway/control/course_control.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/study/parallel.hpp"

namespace leeway::study {

namespace {

CourseRunFigures run_one(const char* mode, double from_deg, const std::vector<std::string>& overrides,
                         const sim::Progress* progress) {
  auto o = overrides;
  o.push_back(std::string("controller.mode=") + mode);
  o.push_back(fmt::format("wind.from_deg={}", from_deg));
  const sim::Scenario sc = io::load_scenario("course_control", o);
  const sim::ScenarioResult r = run_for_reproduction(sc, progress);
  const auto& ctl = sc.controller.get<control::CourseControlParams>();
  auto f = course_run_figures(mode, r.recording, ctl.course_rad, core::deg2rad(from_deg));
  f.failed = r.failed;
  f.failure = r.failure;
  return f;
}

}  // namespace

std::vector<PointOfSail> run_points_of_sail(double first_deg, double last_deg, double step_deg,
                                            const std::vector<std::string>& overrides,
                                            const sim::Progress* progress, unsigned jobs) {
  io::reject_overrides_of(overrides, {"controller.mode", "wind.from_deg"}, "the points-of-sail sweep");
  const long n = std::lround((last_deg - first_deg) / step_deg);
  // Point k = 2 i + tack (port, then starboard); its runs 2 k (heading) and 2 k + 1 (course).
  std::vector<PointOfSail> out(2 * static_cast<std::size_t>(n + 1));
  const auto from_deg = [&](std::size_t k) {
    const double twa = first_deg + static_cast<double>(k / 2) * step_deg;
    // Desired course 0 deg: wind from port comes from 360 - twa, from starboard from twa.
    return k % 2 == 0 ? 360.0 - twa : twa;
  };
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = {first_deg + static_cast<double>(k / 2) * step_deg, k % 2 == 0 ? "port" : "starboard", {}, {}};
  parallel_for(
      2 * out.size(), jobs,
      [&](std::size_t j) {
        auto& p = out[j / 2];
        if (j % 2 == 0)
          p.heading = run_one("heading", from_deg(j / 2), overrides, progress);
        else
          p.course = run_one("course", from_deg(j / 2), overrides, progress);
      },
      progress);
  return out;
}

std::vector<PointOfSail> reproduce_points_of_sail(const std::string& out_dir,
                                                  const std::vector<std::string>& overrides,
                                                  const sim::Progress* progress,
                                                  const ReproductionOptions& options) {
  const auto points = run_points_of_sail(50, 150, 10, overrides, progress, options.jobs);
  std::filesystem::create_directories(out_dir);

  const std::string csv = out_dir + "/points_of_sail.csv";
  {
    std::ofstream out(csv, std::ios::binary);
    if (!out) throw core::OutputError(csv + ": cannot be written");
    out << "true_wind_angle_deg,tack,heading_signed_drift_deg,course_signed_drift_deg,"
           "course_drift_error_deg,heading_speed_mps,course_speed_mps,course_heel_deg,status\n";
    for (const auto& p : points)
      fmt::print(out, "{:.0f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{}\n", p.true_wind_angle_deg,
                 p.tack, p.heading.signed_drift_deg, p.course.signed_drift_deg,
                 p.course.drift_error_deg, p.heading.mean_speed_mps, p.course.mean_speed_mps,
                 p.course.mean_roll_deg, p.heading.failed || p.course.failed ? "failed" : "ok");
  }
  const std::string md = out_dir + "/points_of_sail.md";
  {
    std::ofstream out(md, std::ios::binary);
    out << "| true wind angle (deg) | tack | heading controller: drift to leeward (deg) | course controller: drift to leeward (deg) | course controller: speed (m/s) | heel (deg) |\n"
           "|---|---|---|---|---|---|\n";
    for (const auto& p : points)
      fmt::print(out, "| {:.0f} | {} | {:+.2f} | {:+.3f} | {:.2f} | {:.1f} |{}\n", p.true_wind_angle_deg, p.tack,
                 p.heading.signed_drift_deg, p.course.signed_drift_deg, p.course.mean_speed_mps,
                 p.course.mean_roll_deg, p.heading.failed || p.course.failed ? " FAILED" : "");
  }
  if (!options.figures) return points;
  const std::string fig_dir = out_dir + "/figures";
  std::filesystem::create_directories(fig_dir);
  // The plot reads one block per tack (gnuplot's index), so each tack's points join up.
  const std::string dat = fig_dir + "/points_of_sail.dat";
  {
    std::ofstream out(dat, std::ios::binary);
    for (const char* tack : {"port", "starboard"}) {
      fmt::print(out, "# {} tack: true_wind_angle_deg,heading_signed_drift_deg,course_signed_drift_deg\n", tack);
      for (const auto& p : points)
        if (std::string(p.tack) == tack)
          fmt::print(out, "{:.0f},{:.4f},{:.4f}\n", p.true_wind_angle_deg, p.heading.signed_drift_deg,
                     p.course.signed_drift_deg);
      out << "\n\n";
    }
  }
  const std::string q = report::gp_quote(dat);
  report::FigureBatch own;
  (options.batch ? *options.batch : own).add(
      fig_dir + "/points_of_sail.gp",
      report::png_preamble(fig_dir + "/points_of_sail.png", 1000, 650) +
          "set title 'Drift over 200 s against the true wind angle (U_{m10} = 5 m/s, NORSOK gusts)'\n"
          "set xlabel 'true wind angle off the desired course (deg)'\n"
          "set ylabel 'drift to leeward, atan(cross-track / along-track) (deg)'\n"
          "set xrange [45:155]\nset xtics 50,10,150\nset yrange [-1:4]\nset key top right\n"
          "set arrow from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 3 lc rgb '#888888'\n"
          "set arrow from graph 0, first -0.5 to graph 1, first -0.5 nohead dt 3 lc rgb '#888888'\n"
          "set label 'dotted: +-0.5 deg' at graph 0.02, first 0.62 tc rgb '#666666'\n"
          "plot " + q + " index 0 using 1:2 with linespoints pt 7 lc rgb '#d62728' title 'heading controller, port tack', \\\n"
          "     " + q + " index 1 using 1:2 with linespoints pt 5 dt 2 lc rgb '#ff7f0e' title 'heading controller, starboard tack', \\\n"
          "     " + q + " index 0 using 1:3 with linespoints pt 7 lc rgb '#1f77b4' title 'course controller, port tack', \\\n"
          "     " + q + " index 1 using 1:3 with linespoints pt 5 dt 2 lc rgb '#17becf' title 'course controller, starboard tack'\n");
  own.draw();
  return points;
}

}  // namespace leeway::study
