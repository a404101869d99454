#include "leeway/study/course_control_repro.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/course_control.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/env/wind.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/study/parallel.hpp"

namespace leeway::study {

namespace {

constexpr const char* kScenario = "course_control";
constexpr const char* kModes[] = {"heading", "course", "course_drag"};
constexpr const char* kLabels[] = {"heading controller (beta_b = 0)",
                                   "course controller (eq 57)",
                                   "course controller with drag (eq 56)"};

// Fig. 3 of paper 1: the wind at h1 over 100 s for U_m10 = 10 m/s.
constexpr double kFig3Speed = 10.0, kFig3Duration = 100.0, kFig3Step = 0.05;

void write_fig3(const std::string& dir, const sim::Scenario& sc, report::FigureBatch& batch) {
  const auto& boat = sc.boat.get<boat::wille4dof::Params>();
  auto wind = std::get<env::NorsokWindParams>(sc.wind);
  wind.U_m10 = kFig3Speed;
  wind.direction_noise = 0.0;
  const env::Wind w(wind, kFig3Duration, {boat.h1}, sc.seed);
  const std::string csv = dir + "/fig3_wind.csv";
  std::ofstream out(csv, std::ios::binary);
  out << "t_s,wind_speed_mps,mean_speed_mps\n";
  for (int k = 0; k <= static_cast<int>(std::lround(kFig3Duration / kFig3Step)); ++k) {
    const double t = k * kFig3Step;
    fmt::print(out, "{:.2f},{:.5f},{:.5f}\n", t, w.at(t, boat.h1).norm(), w.mean_speed(boat.h1));
  }
  out.close();
  if (!out) throw core::OutputError(csv + ": cannot be written");
  batch.add(dir + "/fig3_wind.gp",
                      report::png_preamble(dir + "/fig3_wind.png", 1000, 550) +
                          fmt::format("set title 'Wind speed at the sail, h_1 = {:.1f} m, U_{{m10}} = {:.0f} m/s (NORSOK gusts, seed {})'\n"
                                      "set xlabel 'time (s)'\nset ylabel 'wind speed (m/s)'\n"
                                      "set xrange [0:{:.0f}]\nset key bottom right\n"
                                      "plot {} using 1:2 with lines lw 1.5 lc rgb '#1f77b4' title 'U(h_1) = U_m(h_1) + U_g(h_1)', \\\n"
                                      "     '' using 1:3 with lines dt 2 lw 1.5 lc rgb '#444444' title 'mean U_m(h_1), eq 40'\n",
                                      boat.h1, kFig3Speed, sc.seed, kFig3Duration, report::gp_quote(csv)));
}

void write_fig4_fig5(const std::string& dir, const std::string& out_dir, report::FigureBatch& batch) {
  std::string tracks, courses;
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c"};
  for (int i = 0; i < 3; ++i) {
    const std::string csv = report::gp_quote(out_dir + "/" + kModes[i] + ".csv");
    const std::string sep = i < 2 ? ", \\\n     " : "\n";
    // columns: 2 north_m, 3 east_m, 5 course_deg
    tracks += fmt::format("{} using 3:2 every ::1 with lines lw 2 lc rgb '{}' title '{}'{}", csv,
                          colours[i], kLabels[i], sep);
    courses += fmt::format("{} using 1:(($5 > 180) ? $5 - 360 : $5) every ::1 with lines lw 1.2 lc rgb '{}' title '{}'{}",
                           csv, colours[i], kLabels[i], i < 2 ? ", \\\n     " : "");
  }
  batch.add(dir + "/fig4_position.gp",
                      report::png_preamble(dir + "/fig4_position.png", 800, 900) +
                          "set title 'Tracks over 200 s, wind from 310 deg (dashed: the desired track, course 0 deg)'\n"
                          "set xlabel 'east (m)'\nset ylabel 'north (m)'\n"
                          "set key top left\nset xrange [-40:60]\nset yrange [0:*]\n"
                          "set arrow from first 0, graph 0 to first 0, graph 1 nohead dt 2 lc rgb '#444444'\n"
                          "plot " + tracks);
  batch.add(dir + "/fig5_course.gp",
                      report::png_preamble(dir + "/fig5_course.png", 1000, 600) +
                          "set title 'Course over ground against time'\n"
                          "set xlabel 'time (s)'\nset ylabel 'course over ground (deg)'\n"
                          "set key top right\nset xrange [0:200]\nset yrange [-3:8]\n"
                          "plot " + courses +
                          ", \\\n     0 with lines dt 2 lw 2 lc rgb '#000000' title 'desired course chi_d = 0 deg'\n");
}

void write_report(const std::string& path, const std::vector<CourseControlRun>& runs) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw core::OutputError(path + ": cannot be written");
  out << "# Paper 1, Table 2: drift under the heading and course controllers\n\n"
         "Run: U_m10 = 5 m/s, mean wind from 310 deg (toward 130 deg), NORSOK gusts, no current, "
         "200 s, desired course 0 deg. Error = |atan(east / north)|, as the paper computes it. "
         "Regenerate with `leeway reproduce course-control --out DIR`.\n\n"
         "| run | paper north (m) | paper east (m) | paper error (deg) | Leeway north (m) | Leeway east (m) | Leeway error (deg) | signed, + leeward (deg) | mean speed (m/s) | mean heel (deg) |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) {
    const auto& f = r.figures;
    const PaperTable2Row* paper = nullptr;
    for (const auto& p : kPaperTable2)
      if (f.name == p.run) paper = &p;
    const std::string pn = paper ? fmt::format("{:.1f}", paper->north_m) : "-";
    const std::string pe = paper ? fmt::format("{:.2f}", paper->east_m) : "-";
    const std::string pr = paper ? fmt::format("{:.2f}", paper->error_deg) : "-";
    fmt::print(out, "| {} | {} | {} | {} | {:.1f} | {:.2f} | {:.2f} | {:+.2f} | {:.2f} | {:.1f} |\n", f.name, pn,
               pe, pr, f.north_m, f.east_m, f.drift_error_deg, f.signed_drift_deg, f.mean_speed_mps,
               f.mean_roll_deg);
  }
  const double h = runs[0].figures.drift_error_deg, c = runs[1].figures.drift_error_deg;
  if (h > 0.0)
    fmt::print(out, "\nReduction of the error by the course controller: {:.0f} % (paper: 93 %).\n", 100.0 * (1.0 - c / h));
  for (const auto& r : runs)
    if (r.figures.failed) fmt::print(out, "\nRun {} FAILED: {}\n", r.figures.name, r.figures.failure);
}

}  // namespace

CourseRunFigures course_run_figures(const std::string& name, const sim::Recording& rec,
                                    double course_rad, double wind_from_rad) {
  CourseRunFigures f;
  f.name = name;
  if (rec.rows.empty()) return f;
  const auto m = sim::compute_metrics(rec, 0.0);
  f.north_m = m.distance_north_m;
  f.east_m = m.distance_east_m;
  f.along_m = f.north_m * std::cos(course_rad) + f.east_m * std::sin(course_rad);
  f.cross_m = -f.north_m * std::sin(course_rad) + f.east_m * std::cos(course_rad);
  const double angle = core::rad2deg(std::atan2(f.cross_m, f.along_m));
  f.drift_error_deg = std::abs(angle);
  // Wind from port of the desired course pushes to starboard: leeward is + cross.
  const double leeward = core::wrap_pi(wind_from_rad - course_rad) < 0.0 ? 1.0 : -1.0;
  f.signed_drift_deg = leeward * angle;
  f.mean_speed_mps = m.mean_speed_over_ground_mps;
  f.mean_roll_deg = m.mean_heel_leeward_deg;
  return f;
}

sim::ScenarioResult run_for_reproduction(const sim::Scenario& scenario, const sim::Progress* progress) {
  if (!progress) return sim::run_scenario(scenario);
  if (progress->stop_requested()) throw sim::Interrupted("interrupted between runs");
  sim::Progress stop_only;
  stop_only.stop = progress->stop;
  auto result = sim::run_scenario(scenario, nullptr, &stop_only);
  if (result.interrupted) throw sim::Interrupted("interrupted during a run");
  return result;
}

std::vector<CourseControlRun> run_course_control(const std::vector<std::string>& overrides,
                                                 const sim::Progress* progress, unsigned jobs) {
  io::reject_overrides_of(overrides, {"controller.mode"}, "the course-control reproduction");
  std::vector<CourseControlRun> runs(std::size(kModes));
  parallel_for(
      runs.size(), jobs,
      [&](std::size_t i) {
        const char* mode = kModes[i];
        auto o = overrides;
        o.push_back(std::string("controller.mode=") + mode);
        CourseControlRun r{io::load_scenario(kScenario, o), {}, {}};
        r.result = run_for_reproduction(r.scenario, progress);
        const auto& ctl = r.scenario.controller.get<control::CourseControlParams>();
        const auto& wind = std::get<env::NorsokWindParams>(r.scenario.wind);
        r.figures = course_run_figures(mode, r.result.recording, ctl.course_rad, wind.from_rad);
        r.figures.failed = r.result.failed;
        r.figures.failure = r.result.failure;
        runs[i] = std::move(r);
      },
      progress);
  return runs;
}

std::vector<CourseControlRun> reproduce_course_control(const std::string& out_dir,
                                                       const std::vector<std::string>& overrides,
                                                       const sim::Progress* progress,
                                                       const ReproductionOptions& options) {
  auto runs = run_course_control(overrides, progress, options.jobs);
  std::filesystem::create_directories(out_dir);

  nlohmann::ordered_json summary;
  summary["paper"] = "Wille, Hassani, Sprenger: Modeling and Course Control of Sailboats, Table 2";
  for (const auto& r : runs) {
    io::write_trajectory_csv(out_dir + "/" + r.figures.name + ".csv", r.result.recording);
    const auto& f = r.figures;
    summary["runs"][f.name] = {{"north_m", f.north_m},
                               {"east_m", f.east_m},
                               {"drift_error_deg", f.drift_error_deg},
                               {"signed_drift_deg", f.signed_drift_deg},
                               {"mean_speed_mps", f.mean_speed_mps},
                               {"mean_roll_deg", f.mean_roll_deg},
                               {"distance_m", std::hypot(f.north_m, f.east_m)},
                               {"status", f.failed ? "failed" : "ok"},
                               {"overrides", r.scenario.overrides}};
    if (f.failed) summary["runs"][f.name]["failure"] = f.failure;
  }
  const double h = runs[0].figures.drift_error_deg, c = runs[1].figures.drift_error_deg;
  summary["reduction_percent"] = h > 0.0 ? nlohmann::ordered_json(100.0 * (1.0 - c / h)) : nlohmann::ordered_json();
  io::write_json(out_dir + "/summary.json", summary);
  write_report(out_dir + "/report.md", runs);
  if (options.figures) {
    const std::string fig_dir = out_dir + "/figures";
    std::filesystem::create_directories(fig_dir);
    report::FigureBatch own;
    report::FigureBatch& batch = options.batch ? *options.batch : own;
    write_fig3(fig_dir, runs.front().scenario, batch);
    write_fig4_fig5(fig_dir, out_dir, batch);
    own.draw();
  }
  return runs;
}

}  // namespace leeway::study
