#include "leeway/study/position_keeping_repro.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "leeway/control/position_keeping.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/study/course_control_repro.hpp"
#include "leeway/study/parallel.hpp"

namespace leeway::study {

namespace {

constexpr double kPaperBound = 6.4;                       // the paper's reported bound (m)
constexpr double kFigureHalfWidth = 75.0;                 // (m)

std::vector<std::string> case_overrides(const WindCase& c) {
  return {"wind.model=scripted",
          fmt::format("wind.speed_mps={}", c.speed_mps),
          fmt::format("wind.speed_amplitude_mps={}", c.speed_amplitude_mps),
          "wind.speed_frequency_hz=1",
          "wind.from_deg=270",
          fmt::format("wind.from_amplitude_deg={}", c.direction_amplitude_deg),
          "wind.from_frequency_hz=1"};
}

std::string run_name(const KeepingRun& r) {
  return r.wind_case == 0 ? fmt::format("4dof_{}", r.start) : fmt::format("case{}_{}", r.wind_case, r.start);
}

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

// The tracks of `runs` with the target and pre-arrival circles and a wind arrow (Fig. 3 of
// paper 2). The wind comes from the west in every run here.
void plot_tracks(report::FigureBatch& batch, const std::string& out_dir, const std::string& name,
                 const std::string& title, const std::vector<const KeepingRun*>& runs, double d_T, double d_M,
                 double half_width) {
  std::string plot;
  for (std::size_t i = 0; i < runs.size(); ++i)
    plot += fmt::format("{}{} using 3:2 every ::1 with lines lw 1.6 lc rgb '{}' title 'start {}: north {:.0f} m, east {:.0f} m'",
                        plot.empty() ? "" : ", \\\n     ",
                        report::gp_quote(out_dir + "/" + run_name(*runs[i]) + ".csv"), kColours[i % 4],
                        runs[i]->start, runs[i]->start_north_m, runs[i]->start_east_m);
  const std::string fig = out_dir + "/figures/" + name;
  batch.add(
      fig + ".gp",
      report::png_preamble(fig + ".png", 850, 850) +
          fmt::format("set title '{}'\nset xlabel 'east (m)'\nset ylabel 'north (m)'\n"
                      "set size ratio -1\nset xrange [-{w}:{w}]\nset yrange [-{w}:{w}]\n"
                      "set key bottom left font ',10'\n"
                      "set object 1 circle at 0,0 size {dt} lw 2 fs empty border lc rgb '#2ca02c'\n"
                      "set object 2 circle at 0,0 size {dm} lw 1.5 fs empty border lc rgb '#d62728'\n"
                      "set arrow 1 from graph 0.04, graph 0.88 to graph 0.2, graph 0.88 lw 3 lc rgb '#d62728' head filled size screen 0.02,20\n"
                      "set label 1 'wind' at graph 0.04, graph 0.84 tc rgb '#d62728'\n"
                      "set label 2 'target area d_T = {dt:g} m (green), pre-arrival d_M = {dm:g} m (red)' at graph 0.02, graph 0.96\n"
                      "plot {plot}\n",
                      title, fmt::arg("w", half_width), fmt::arg("dt", d_T), fmt::arg("dm", d_M),
                      fmt::arg("plot", plot)));
}

void write_figures(report::FigureBatch& batch, const std::string& out_dir, const std::vector<KeepingRun>& runs,
                   const std::vector<KeepingRun>& four_dof) {
  for (const auto& c : kPaper2Cases) {
    std::vector<const KeepingRun*> subset;
    for (const auto& r : runs)
      if (r.wind_case == c.number) subset.push_back(&r);
    const std::string title = fmt::format(
        "Case {}: a_{{tw}} = {:g}{} m/s, wind from 270{} deg", c.number, c.speed_mps,
        c.speed_amplitude_mps > 0 ? fmt::format(" + {:g} sin(2{{/Symbol p}}t)", c.speed_amplitude_mps) : "",
        c.direction_amplitude_deg > 0 ? fmt::format(" + {:g} sin(2{{/Symbol p}}t)", c.direction_amplitude_deg) : "");
    plot_tracks(batch, out_dir, fmt::format("tracks_case{}", c.number), title, subset, subset.front()->d_T_m,
                subset.front()->d_M_m, kFigureHalfWidth);
  }
  if (!four_dof.empty()) {
    std::vector<const KeepingRun*> subset;
    for (const auto& r : four_dof) subset.push_back(&r);
    plot_tracks(batch, out_dir, "tracks_4dof", "Paper 1 boat (4-DOF), NORSOK gusts, U_{m10} = 5 m/s from 270 deg",
                subset, subset.front()->d_T_m, subset.front()->d_M_m, 150.0);
  }
  // Distance to the target against time, one panel per case.
  const double d_T = runs.front().d_T_m;
  std::string script = report::png_preamble(out_dir + "/figures/distance.png", 1400, 900) +
                       fmt::format("set multiplot layout 2,3 title 'Distance to the target against time (d_T = {:g} m dashed, paper bound {:g} m dotted)'\n"
                                   "set key top right font ',9'\nset xrange [0:{:g}]\nset yrange [0:70]\n",
                                   d_T, kPaperBound, runs.front().duration_s) +
                       "set xlabel 'time (s)'\nset ylabel 'distance to the target (m)'\n";
  for (const auto& c : kPaper2Cases) {
    std::string plot;
    int i = 0;
    for (const auto& r : runs) {
      if (r.wind_case != c.number) continue;
      plot += fmt::format("{}{} using 1:(sqrt($2**2 + $3**2)) every ::1 with lines lw 1.3 lc rgb '{}' title '{}'",
                          plot.empty() ? "" : ", \\\n     ",
                          report::gp_quote(out_dir + "/" + run_name(r) + ".csv"), kColours[i % 4], r.start);
      ++i;
    }
    script += fmt::format("set title 'case {}'\nplot {}, \\\n     {} with lines dt 2 lc rgb '#2ca02c' notitle, \\\n"
                          "     {} with lines dt 3 lc rgb '#444444' notitle\n",
                          c.number, plot, d_T, kPaperBound);
  }
  script += "unset multiplot\n";
  batch.add(out_dir + "/figures/distance.gp", script);
}

void write_table(std::ostream& out, const std::vector<KeepingRun>& runs, double bound) {
  out << fmt::format("| case | start | reached | time to reach (s) | max distance after entry (m) | max distance from {:g} s after entry (m) | mean distance after entry (m) | final distance (m) |\n"
                     "|---|---|---|---|---|---|---|---|\n", kSettleAfterEntry_s);
  int reached = 0;
  for (const auto& r : runs) {
    const auto& f = r.figures;
    fmt::print(out, "| {} | {} | {} | {} | {} | {} | {} | {:.2f} |{}\n", r.wind_case == 0 ? std::string("4-DOF") : std::to_string(r.wind_case),
               r.start, f.reached ? "yes" : "no", f.reached ? fmt::format("{:.1f}", f.time_to_reach_s) : "-",
               f.reached ? fmt::format("{:.2f}", f.max_distance_after_entry_m) : "-",
               f.settled ? fmt::format("{:.2f}", f.max_distance_settled_m) : "-",
               f.reached ? fmt::format("{:.2f}", f.mean_distance_after_entry_m) : "-", f.final_distance_m,
               r.failed ? " FAILED: " + r.failure : "");
    if (f.reached) ++reached;
  }
  const KeepingRun* worst = worst_run(runs, &KeepingFigures::max_distance_after_entry_m, &KeepingFigures::reached);
  fmt::print(out, "\n{} of {} runs reached the target area.", reached, runs.size());
  if (worst)
    fmt::print(out, " The worst distance after entry is {:.2f} m, from the {} start{}; {} runs stayed within {:g} m after entry.\n",
               worst->figures.max_distance_after_entry_m, worst->start,
               worst->wind_case ? fmt::format(" in case {}", worst->wind_case) : std::string(),
               std::count_if(runs.begin(), runs.end(), [&](const KeepingRun& r) {
                 return r.figures.reached && r.figures.max_distance_after_entry_m <= bound;
               }),
               bound);
  if (const KeepingRun* settled = worst_run(runs, &KeepingFigures::max_distance_settled_m, &KeepingFigures::settled))
    fmt::print(out, "From {:g} s after entry on, the worst distance is {:.2f} m, from the {} start{}{}.\n",
               kSettleAfterEntry_s, settled->figures.max_distance_settled_m, settled->start,
               settled->wind_case ? fmt::format(" in case {}", settled->wind_case) : std::string(),
               std::all_of(runs.begin(), runs.end(), [](const KeepingRun& r) { return r.figures.settled; })
                   ? ""
                   : " (runs that entered too late to settle are left out)");
  out << "\n";
}

void write_report(const std::string& path, const std::vector<KeepingRun>& runs,
                  const std::vector<KeepingRun>& four_dof) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw core::OutputError(path + ": cannot be written");
  const auto& first = runs.front();
  fmt::print(out,
             "# Paper 2, section 5: reaching and keeping the target\n\n"
             "Paper: in all six cases the boat reaches the target area (d_T = 7 m), stops, comes back "
             "when pushed out, and after entering stays under {:g} m from the target. Leeway: the paper's "
             "3-DOF boat (Table 1) and controllers, {:g} s, d_T = {:g} m, d_M = {:g} m, starting at rest "
             "60 m from the target, facing it. Regenerate with `leeway reproduce position-keeping --out DIR`.\n\n",
             kPaperBound, first.duration_s, first.d_T_m, first.d_M_m);
  write_table(out, runs, first.d_T_m);
  if (!four_dof.empty()) {
    const auto& f4 = four_dof.front();
    fmt::print(out,
               "\n## The same strategy on paper 1's 4-DOF boat\n\n"
               "scenarios/station_keeping_4dof.toml: NORSOK gusts, U_m10 = 5 m/s from 270 deg, {:g} s, "
               "d_T = {:g} m and d_M = {:g} m from the boat's turning radius r_t = l4 / sin(sigma_sat) = 6.45 m.\n\n",
               f4.duration_s, f4.d_T_m, f4.d_M_m);
    write_table(out, four_dof, four_dof.front().d_T_m);
  }
}

}  // namespace

const KeepingRun* worst_run(const std::vector<KeepingRun>& runs, double KeepingFigures::*figure,
                            bool KeepingFigures::*measured) {
  const KeepingRun* worst = nullptr;
  for (const auto& r : runs)
    if (r.figures.*measured && (!worst || r.figures.*figure > worst->figures.*figure)) worst = &r;
  return worst;
}

KeepingFigures keeping_figures(const sim::Recording& rec, double d_T_m) {
  KeepingFigures f;
  double sum = 0.0;
  int n = 0;
  for (const auto& row : rec.rows) {
    const double d = std::hypot(row.obs.north_m, row.obs.east_m);
    if (!f.reached && d < d_T_m) {
      f.reached = true;
      f.time_to_reach_s = row.obs.t_s;
    }
    if (f.reached) {
      f.max_distance_after_entry_m = std::max(f.max_distance_after_entry_m, d);
      // Times are t0 + k dt: a hair of tolerance so the row 10 s after entry always counts.
      if (row.obs.t_s >= f.time_to_reach_s + kSettleAfterEntry_s - 1e-9) {
        f.settled = true;
        f.max_distance_settled_m = std::max(f.max_distance_settled_m, d);
      }
      sum += d;
      ++n;
    }
    f.final_distance_m = d;
  }
  if (n > 0) f.mean_distance_after_entry_m = sum / n;
  return f;
}

namespace {

KeepingRun run_one(const std::string& scenario, int wind_case, const Start& s, std::vector<std::string> o,
                   const std::vector<std::string>& overrides, const sim::Progress* progress) {
  o.push_back(fmt::format("initial.north_m={}", s.north_m));
  o.push_back(fmt::format("initial.east_m={}", s.east_m));
  // At rest, facing the target.
  o.push_back(fmt::format("initial.heading_deg={}", core::rad2deg(std::atan2(-s.east_m, -s.north_m))));
  o.insert(o.end(), overrides.begin(), overrides.end());
  const sim::Scenario sc = io::load_scenario(scenario, o);
  const auto& pk = sc.controller.get<control::PositionKeepingParams>();
  sim::ScenarioResult result = run_for_reproduction(sc, progress);
  KeepingRun r{wind_case,  s.name,          s.north_m, s.east_m, pk.d_T_m, pk.d_M_m,
               sc.run.duration_s, {}, result.failed, result.failure, std::move(result.recording)};
  sim::Recording shifted = r.recording;  // distances are to the target
  for (auto& row : shifted.rows) {
    row.obs.north_m -= pk.target_north_m;
    row.obs.east_m -= pk.target_east_m;
  }
  r.figures = keeping_figures(shifted, pk.d_T_m);
  return r;
}

}  // namespace

namespace {

// One run of the position-keeping study: its scenario, wind case and start.
struct KeepingJob {
  std::string scenario;
  int wind_case;
  Start start;
  std::vector<std::string> case_overrides;
};

std::vector<KeepingJob> paper_jobs(const std::string& scenario) {
  std::vector<KeepingJob> jobs;
  for (const auto& c : kPaper2Cases)
    for (const auto& s : kPaper2Starts) jobs.push_back({scenario, c.number, s, case_overrides(c)});
  return jobs;
}

std::vector<KeepingJob> four_dof_jobs() {
  std::vector<KeepingJob> jobs;
  for (const auto& s : kPaper2Starts) jobs.push_back({"station_keeping_4dof", 0, s, {}});
  return jobs;
}

std::vector<KeepingRun> run_jobs(const std::vector<KeepingJob>& jobs, const std::vector<std::string>& overrides,
                                 const sim::Progress* progress, unsigned threads) {
  std::vector<KeepingRun> runs(jobs.size());
  parallel_for(
      jobs.size(), threads,
      [&](std::size_t i) {
        const auto& j = jobs[i];
        runs[i] = run_one(j.scenario, j.wind_case, j.start, j.case_overrides, overrides, progress);
      },
      progress);
  return runs;
}

void reject_position_overrides(const std::vector<std::string>& overrides, bool wind_too) {
  std::vector<std::string> owned = {"initial.north_m", "initial.east_m", "initial.heading_deg"};
  if (wind_too) owned.insert(owned.begin(), "wind.");
  io::reject_overrides_of(overrides, owned, "the position-keeping reproduction");
}

}  // namespace

std::vector<KeepingRun> run_position_keeping(const std::string& scenario,
                                             const std::vector<std::string>& overrides,
                                             const sim::Progress* progress, unsigned jobs) {
  reject_position_overrides(overrides, true);
  return run_jobs(paper_jobs(scenario), overrides, progress, jobs);
}

std::vector<KeepingRun> run_station_keeping_4dof(const std::vector<std::string>& overrides,
                                                 const sim::Progress* progress, unsigned jobs) {
  reject_position_overrides(overrides, false);
  return run_jobs(four_dof_jobs(), overrides, progress, jobs);
}

PositionKeepingReproduction reproduce_position_keeping(const std::string& out_dir,
                                                       const std::vector<std::string>& overrides,
                                                       const sim::Progress* progress,
                                                       const ReproductionOptions& options) {
  reject_position_overrides(overrides, true);
  // Both sets of runs in one pool (and one count): the 4-DOF runs are the longest, and a pool per
  // set would leave cores idle at the end of each.
  auto jobs = paper_jobs("position_keeping");
  const std::size_t paper_runs = jobs.size();
  for (auto& j : four_dof_jobs()) jobs.push_back(std::move(j));
  auto all = run_jobs(jobs, overrides, progress, options.jobs);
  const std::vector<KeepingRun> four_dof(std::make_move_iterator(all.begin() + static_cast<std::ptrdiff_t>(paper_runs)),
                                         std::make_move_iterator(all.end()));
  all.resize(paper_runs);
  const std::vector<KeepingRun>& runs = all;
  std::filesystem::create_directories(out_dir);
  nlohmann::ordered_json summary;
  summary["paper"] = "Viel, Vautier, Wan, Jaulin: Position keeping control of an autonomous sailboat, section 5";
  summary["d_T_m"] = runs.front().d_T_m;
  summary["d_M_m"] = runs.front().d_M_m;
  summary["runs"] = nlohmann::ordered_json::array();
  summary["four_dof"] = nlohmann::ordered_json::array();
  for (const auto* set : {&runs, &four_dof})
  for (const auto& r : *set) {
    io::write_trajectory_csv(out_dir + "/" + run_name(r) + ".csv", r.recording);
    const auto& f = r.figures;
    summary[set == &runs ? "runs" : "four_dof"].push_back({{"case", r.wind_case},
                               {"start", r.start},
                               {"start_north_m", r.start_north_m},
                               {"start_east_m", r.start_east_m},
                               {"reached", f.reached},
                               {"time_to_reach_s", f.reached ? nlohmann::ordered_json(f.time_to_reach_s) : nlohmann::ordered_json()},
                               {"max_distance_after_entry_m", f.reached ? nlohmann::ordered_json(f.max_distance_after_entry_m) : nlohmann::ordered_json()},
                               {"max_distance_settled_m", f.settled ? nlohmann::ordered_json(f.max_distance_settled_m) : nlohmann::ordered_json()},
                               {"mean_distance_after_entry_m", f.reached ? nlohmann::ordered_json(f.mean_distance_after_entry_m) : nlohmann::ordered_json()},
                               {"final_distance_m", f.final_distance_m},
                               {"status", r.failed ? "failed" : "ok"}});
  }
  io::write_json(out_dir + "/summary.json", summary);
  write_report(out_dir + "/report.md", runs, four_dof);
  if (options.figures) {
    std::filesystem::create_directories(out_dir + "/figures");
    report::FigureBatch own;
    write_figures(options.batch ? *options.batch : own, out_dir, runs, four_dof);
    own.draw();
  }
  return {runs, four_dof};
}

}  // namespace leeway::study
