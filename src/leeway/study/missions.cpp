#include "leeway/study/missions.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <numbers>
#include <set>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "leeway/control/mission_follower.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/core/rng.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/mission/geometry.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/report/mission_figure.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/study/parallel.hpp"

namespace leeway::study {

namespace {

constexpr double kWinds[] = {5.0, 8.0};
constexpr double kCurrentToward[] = {0.0, 90.0, 180.0, 270.0};
constexpr double kStationCurrent = 0.3;  // m/s, WRSC station keeping in the current
constexpr int kKeeperStartCount = 16;

const BoatChoice& boat_choice(const std::string& name) {
  for (const auto& b : kMissionBoats)
    if (name == b.name) return b;
  throw std::invalid_argument("no such boat choice: " + name);
}

bool wanted(const MissionStudyOptions& o, const std::string& task) {
  return o.tasks.empty() || std::find(o.tasks.begin(), o.tasks.end(), task) != o.tasks.end();
}

std::string num(double x) { return fmt::format("{}", x); }

// A CSV field of `decimals` decimals; empty when undefined (a station window that never opened, a
// race not finished) or when the figure is not the task's, as max_distance_settled_m is for a
// run that never settled: an empty field is not mistaken for a perfect 0.
std::string defined(double x, bool applies = true, int decimals = 3) {
  return applies && std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : "";
}

double mean_speed(const env::NorsokWindParams& w) { return w.U_m10; }
double mean_speed(const env::ScriptedWindParams& w) { return w.speed_mean; }

void add_common(MissionCase& c) {
  const BoatChoice& b = boat_choice(c.boat);
  c.overrides.insert(c.overrides.begin(),
                     {fmt::format("boat.model=\"{}\"", b.model), fmt::format("boat.preset=\"{}\"", b.preset),
                      "wind.speed_10m_mps=" + num(c.wind_mps), fmt::format("run.seed={}", c.seed),
                      "current.speed_mps=" + num(c.current_mps), "current.toward_deg=" + num(c.current_toward_deg)});
}

// The distances (m) from the anchor from kSettle_s after the first entry into the radius.
void settle_figures(MissionRun& r, const mission::Point& anchor, double radius_m) {
  double entry = -1.0;
  for (const auto& row : r.recording.rows) {
    const double d = mission::distance({row.obs.north_m, row.obs.east_m}, anchor);
    if (entry < 0.0 && d <= radius_m) entry = row.obs.t_s;
    if (entry >= 0.0 && row.obs.t_s >= entry + kSettle_s) {
      r.settled = true;
      r.max_distance_settled_m = std::max(r.max_distance_settled_m, d);
    }
  }
}

}  // namespace

std::vector<MissionCase> mission_cases(const MissionStudyOptions& o) {
  std::vector<MissionCase> out;
  for (const char* task : kMissionTasks) {
    if (!wanted(o, task)) continue;
    for (const auto& b : kMissionBoats) {
      const bool station = std::string(task) == "wrsc_station_keeping";
      const int variants = station ? 4 : 2;
      for (int v = 0; v < variants; ++v)
        for (int s = 1; s <= o.seeds; ++s) {
          MissionCase c;
          c.task = task;
          c.boat = b.name;
          c.seed = static_cast<std::uint64_t>(s);
          if (station) {
            c.current_mps = kStationCurrent;
            c.current_toward_deg = kCurrentToward[v];
          } else {
            c.wind_mps = kWinds[v];
          }
          add_common(c);
          out.push_back(std::move(c));
        }
    }
  }
  if (wanted(o, kKeeperStarts)) {
    // Seeded start points round the anchor, 30-120 m off, in winds from anywhere, half of them
    // in a 0.3 m/s current across the wind.
    core::Rng rng = core::make_rng(2026, 12);
    for (const auto& b : kMissionBoats)
      for (int k = 0; k < kKeeperStartCount; ++k) {
        MissionCase c;
        c.task = kKeeperStarts;
        c.boat = b.name;
        c.seed = static_cast<std::uint64_t>(k + 1);
        const double bearing = 2 * std::numbers::pi * core::uniform01(rng);
        const double dist = 30.0 + 90.0 * core::uniform01(rng);
        const double wind_from = 360.0 * core::uniform01(rng);
        c.start_north_m = dist * std::cos(bearing);
        c.start_east_m = dist * std::sin(bearing);
        if (k % 2) {
          c.current_mps = kStationCurrent;
          c.current_toward_deg = std::fmod(wind_from + 90.0, 360.0);
        }
        add_common(c);
        const double facing = std::fmod(std::atan2(-c.start_east_m, -c.start_north_m) * 180.0 / std::numbers::pi + 360.0, 360.0);
        c.overrides.insert(c.overrides.end(),
                           {"wind.from_deg=" + num(wind_from), "initial.north_m=" + num(c.start_north_m),
                            "initial.east_m=" + num(c.start_east_m), "initial.heading_deg=" + num(facing)});
        out.push_back(std::move(c));
      }
  }
  return out;
}

std::vector<std::string> overrides_for_boat(const BoatChoice& b, const std::vector<std::string>& overrides) {
  const auto is_preset = [](const std::string& o) { return o.rfind("boat.preset", 0) == 0; };
  if (std::none_of(overrides.begin(), overrides.end(), is_preset)) return overrides;
  MissionCase c;
  c.boat = b.name;
  add_common(c);
  const auto loads = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> o = c.overrides;
    o.insert(o.end(), extra.begin(), extra.end());
    try {
      io::load_scenario(kMissionTasks[0], o);
      return true;
    } catch (const core::InputError&) {
      return false;
    }
  };
  std::vector<std::string> without;
  std::copy_if(overrides.begin(), overrides.end(), std::back_inserter(without), [&](const std::string& o) { return !is_preset(o); });
  // Only a preset this boat cannot read is left out; any other error is the run's to report.
  return !loads(overrides) && loads(without) ? without : overrides;
}

std::map<std::string, std::vector<std::string>> overrides_per_boat(const std::vector<std::string>& overrides) {
  std::map<std::string, std::vector<std::string>> per_boat;
  for (const auto& b : kMissionBoats) per_boat[b.name] = overrides_for_boat(b, overrides);
  if (std::none_of(per_boat.begin(), per_boat.end(), [&](const auto& e) { return e.second.size() == overrides.size(); }))
    for (auto& e : per_boat) e.second = overrides;
  return per_boat;
}

std::vector<MissionCase> distinct_cases(const std::vector<MissionCase>& cases, const std::vector<std::string>& overrides) {
  const auto per_boat = overrides_per_boat(overrides);
  std::set<std::string> seen;
  std::vector<MissionCase> out;
  for (const auto& c : cases) {
    // Each key's last value, as the loader applies them: the case's own, then the caller's.
    std::map<std::string, std::string> last;
    for (const auto* list : {&c.overrides, &per_boat.at(c.boat)})
      for (const auto& o : *list) {
        const auto eq = o.find('=');
        last[o.substr(0, eq)] = eq == std::string::npos ? "" : o.substr(eq + 1);
      }
    std::string key = c.task + '\n' + c.boat;
    for (const auto& [k, v] : last) key += '\n' + k + '=' + v;
    if (seen.insert(key).second) out.push_back(c);
  }
  return out;
}

std::vector<MissionRun> run_mission_study(const std::vector<MissionCase>& cases, unsigned jobs,
                                          const std::vector<std::string>& overrides, const sim::Progress* progress) {
  std::vector<MissionRun> runs(cases.size());
  const auto per_boat = overrides_per_boat(overrides);
  parallel_for(
      cases.size(), jobs,
      [&](std::size_t i) {
        if (sim::stop_requested(progress)) throw sim::Interrupted("the mission study was interrupted");
        MissionRun& r = runs[i];
        r.c = cases[i];
        std::vector<std::string> o = r.c.overrides;
        const auto& mine = per_boat.at(r.c.boat);
        o.insert(o.end(), mine.begin(), mine.end());
        const bool keeper = r.c.task == kKeeperStarts;
        const std::string task = keeper ? "wrsc_station_keeping" : r.c.task;
        sim::Scenario sc;
        try {
          sc = io::load_scenario(task, o);
        } catch (const core::InputError& e) {
          // Which of the study's runs could not be loaded: one boat's may refuse what fits the other's.
          throw core::InputError(fmt::format("{} on the {} boat ({}), seed {}: {}", r.c.task, r.c.boat,
                                             boat_choice(r.c.boat).model, r.c.seed, e.what()));
        }
        const bool station = sc.mission.task == mission::Task::kStationKeeping;
        const bool figure = r.c.seed == 1 && r.c.wind_mps == 5.0 &&
                            (r.c.current_mps == 0.0 || (station && r.c.current_toward_deg == 90.0));
        // The table and the figures say what was run: the caller's overrides come last and win.
        r.c.overrides = o;
        r.c.seed = sc.seed;
        r.c.boat = sc.boat.kind;
        for (const auto& b : kMissionBoats)
          if (sc.boat.kind == b.model) r.c.boat = b.name;
        r.c.wind_mps = std::visit([](const auto& w) { return mean_speed(w); }, sc.wind);
        r.c.current_mps = sc.current.speed_mps;
        r.c.current_toward_deg = sc.current.speed_mps > 0.0 ? std::fmod(core::rad2deg(sc.current.toward_rad) + 360.0, 360.0) : 0.0;
        sim::ScenarioResult res = sim::run_scenario(sc, nullptr, nullptr, station || figure);
        r.score = res.score;
        r.failed = res.failed;
        if (res.failed) r.failure = fmt::format("t = {:.2f} s: {}", res.failure_time_s, res.failure);
        r.recording = std::move(res.recording);
        if (station) settle_figures(r, sc.mission.station.anchor, sc.mission.station.radius_m);
        if (!figure) r.recording = {};
      },
      progress);
  return runs;
}

namespace {

struct Group {
  std::string task, boat;
  double wind = 0, current = 0;
  std::vector<const MissionRun*> runs;
};

template <class F>
std::pair<double, double> mean_max(const std::vector<const MissionRun*>& runs, F f) {
  double sum = 0, worst = -1e300;
  for (const auto* r : runs) {
    sum += f(*r);
    worst = std::max(worst, f(*r));
  }
  return {runs.empty() ? 0.0 : sum / runs.size(), worst};
}

std::string group_figure(const Group& g) {
  const auto& rs = g.runs;
  std::vector<const MissionRun*> done;
  for (const auto* r : rs)
    if (r->score.completed) done.push_back(r);
  // Distances after settling, over the runs that settled (one that never did has none).
  std::vector<const MissionRun*> settled;
  for (const auto* r : rs)
    if (r->settled) settled.push_back(r);
  const auto [settled_mean, settled_worst] =
      mean_max(settled, [](const MissionRun& r) { return r.max_distance_settled_m; });
  if (g.task == kKeeperStarts) {
    if (settled.empty()) return fmt::format("0 of {} settled", rs.size());
    return fmt::format("{} of {} settled; max distance after settling {:.1f} m (mean of the settled runs' maxima {:.1f} m)",
                       settled.size(), rs.size(), settled_worst, settled_mean);
  }
  if (done.empty()) return "none completed";
  if (g.task == "fleet_race") {
    const auto [mean, worst] = mean_max(done, [](const MissionRun& r) { return r.score.elapsed_s; });
    return fmt::format("elapsed {:.0f} s mean, {:.0f} s worst", mean, worst);
  }
  if (g.task == "upwind_beat") {
    const auto [mean, worst] = mean_max(done, [](const MissionRun& r) { return r.score.elapsed_s; });
    const auto [vmg, neg_worst] = mean_max(done, [](const MissionRun& r) { return -r.score.mean_vmg_mps; });
    return fmt::format("elapsed {:.0f} s mean, {:.0f} s worst; VMG {:.2f} m/s mean, {:.2f} worst", mean, worst, -vmg,
                       -neg_worst);
  }
  if (g.task == "wrsc_station_keeping") {
    // Over the runs whose window opened: one that never came within the radius has no mean distance.
    std::vector<const MissionRun*> reached;
    for (const auto* r : rs)
      if (std::isfinite(r->score.mean_distance_m)) reached.push_back(r);
    const auto [mean, worst] = mean_max(reached, [](const MissionRun& r) { return r.score.mean_distance_m; });
    const std::string never =
        reached.size() < rs.size() ? fmt::format("; {} of {} never within the radius", rs.size() - reached.size(), rs.size()) : "";
    const std::string after = settled.empty() ? "none settled" : fmt::format("max after settling {:.1f} m", settled_worst);
    return fmt::format("mean distance {:.2f} m mean, {:.2f} m worst; {}{}", mean, worst, after, never);
  }
  const auto [mean, neg_worst] = mean_max(rs, [](const MissionRun& r) { return -r.score.cells_share; });
  return fmt::format("cells {:.0f} % mean, {:.0f} % worst", -100 * mean, -100 * neg_worst);
}

// The current the group's runs had, as run (the caller's overrides included).
std::string current_label(const Group& g) {
  const MissionRun& first = *g.runs.front();
  const auto with = std::count_if(g.runs.begin(), g.runs.end(), [](const MissionRun* r) { return r->c.current_mps > 0.0; });
  const bool same = std::all_of(g.runs.begin(), g.runs.end(), [&](const MissionRun* r) {
    return r->c.current_mps == first.c.current_mps && r->c.current_toward_deg == first.c.current_toward_deg;
  });
  if (with == 0) return "none";
  if (same) return fmt::format("{:g} m/s toward {:g} deg", first.c.current_mps, first.c.current_toward_deg);
  std::vector<double> speeds;
  for (const auto* r : g.runs)
    if (r->c.current_mps > 0.0 && std::find(speeds.begin(), speeds.end(), r->c.current_mps) == speeds.end())
      speeds.push_back(r->c.current_mps);
  return fmt::format("{} of {}: {:g} m/s", with, g.runs.size(), fmt::join(speeds, "/"));
}

// The mean direction the true wind came from over a recording (rad).
double mean_wind_from(const sim::Recording& rec) {
  double n = 0, e = 0;
  for (const auto& row : rec.rows) {
    n += std::cos(row.obs.true_wind_from_rad);
    e += std::sin(row.obs.true_wind_from_rad);
  }
  return std::atan2(e, n);
}

void add_figures(report::FigureBatch& batch, const std::vector<MissionRun>& runs, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir + "/figures");
  for (const auto& r : runs) {
    if (r.recording.rows.empty()) continue;
    const bool keeper = r.c.task == kKeeperStarts;
    const sim::Scenario sc = io::load_scenario(keeper ? "wrsc_station_keeping" : r.c.task, r.c.overrides);
    const auto& params = sc.controller.get<control::MissionFollowerParams>();
    report::MissionFigure f;
    const std::string what = keeper ? fmt::format("station keeper from start {} ({:.0f} m off)", r.c.seed,
                                                  std::hypot(r.c.start_north_m, r.c.start_east_m))
                                    : sc.name;
    f.title = fmt::format("{}, {} boat, U_m10 = {:g} m/s{}, seed {}", what, r.c.boat, r.c.wind_mps,
                          r.c.current_mps > 0 ? fmt::format(", current {:g} m/s toward {:g} deg", r.c.current_mps,
                                                            r.c.current_toward_deg)
                                              : "",
                          r.c.seed);
    f.mission = &sc.mission;
    f.score = &r.score;
    f.recording = &r.recording;
    f.wind_from_rad = mean_wind_from(r.recording);
    if (sc.mission.task != mission::Task::kStationKeeping) {
      f.corridor_m = params.line.corridor_m;
      f.close_hauled_rad = params.line.close_hauled_rad;
    }
    report::add_mission_figure(batch, fmt::format("{}/figures/{}_{}.png", out_dir, r.c.task, r.c.boat), f);
  }
}

}  // namespace

std::string write_mission_study(const std::vector<MissionRun>& runs, const std::string& out_dir, bool figures) {
  std::filesystem::create_directories(out_dir);
  {
    std::string csv(
        "task,boat,wind_mps,current_mps,current_toward_deg,seed,start_north_m,start_east_m,run,completed,status,"
        "elapsed_s,mean_vmg_mps,mean_distance_m,outside_share,cells_share,tacks,gybes,longest_no_go_s,"
        "max_distance_settled_m\n");
    for (const auto& r : runs) {
      const auto& s = r.score;
      // Each task's own figures: the elapsed time of a finished route, the VMG of a finished beat,
      // the station's window, the area's cells.
      const bool route = mission::is_route(s.task);
      const bool station = s.task == mission::Task::kStationKeeping;
      csv += fmt::format("{},{},{:g},{:g},{:g},{},{:.1f},{:.1f},{},{},\"{}\",{},{},{},{},{},{},{},{:.1f},{}\n",
                            r.c.task, r.c.boat, r.c.wind_mps, r.c.current_mps, r.c.current_toward_deg, r.c.seed,
                            r.c.start_north_m, r.c.start_east_m, r.failed ? "failed" : "ok", s.completed ? 1 : 0,
                            s.status, defined(s.elapsed_s, route && s.completed, 2),
                            defined(s.mean_vmg_mps, s.task == mission::Task::kUpwindBeat && s.completed),
                            defined(s.mean_distance_m, station), defined(s.outside_share, station),
                            defined(s.cells_share, s.task == mission::Task::kAreaScanning), s.tacks, s.gybes,
                            s.longest_no_go_s, defined(r.max_distance_settled_m, r.settled, 2));
    }
    io::write_file_atomically(out_dir + "/missions.csv", csv);
  }
  std::vector<Group> groups;
  for (const auto& r : runs) {
    const double current = r.c.task == "wrsc_station_keeping" ? r.c.current_toward_deg : -1.0;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.task == r.c.task && g.boat == r.c.boat && g.wind == r.c.wind_mps && g.current == current;
    });
    if (it == groups.end()) {
      groups.push_back({r.c.task, r.c.boat, r.c.wind_mps, current, {}});
      it = groups.end() - 1;
    }
    it->runs.push_back(&r);
  }
  std::string md = "| task | boat | wind (m/s) | current | runs | completed | score | tacks | gybes | longest in no-go (s) | failed |\n"
                   "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& g : groups) {
    const auto& rs = g.runs;
    const auto completed = std::count_if(rs.begin(), rs.end(), [](const MissionRun* r) { return r->score.completed; });
    const auto failed = std::count_if(rs.begin(), rs.end(), [](const MissionRun* r) { return r->failed; });
    const auto [tacks, tacks_max] = mean_max(rs, [](const MissionRun& r) { return double(r.score.tacks); });
    const auto [gybes, gybes_max] = mean_max(rs, [](const MissionRun& r) { return double(r.score.gybes); });
    const auto [nogo, nogo_max] = mean_max(rs, [](const MissionRun& r) { return r.score.longest_no_go_s; });
    const std::string current = current_label(g);
    md += fmt::format("| {} | {} | {:g} | {} | {} | {} | {} | {:.1f} (max {:g}) | {:.1f} (max {:g}) | {:.1f} | {} |\n", g.task,
                      g.boat, g.wind, current, rs.size(), completed, group_figure(g), tacks, tacks_max, gybes,
                      gybes_max, nogo_max, failed);
  }
  io::write_file_atomically(out_dir + "/missions.md", md);
  if (figures) {
    report::FigureBatch batch;
    add_figures(batch, runs, out_dir);
    batch.draw();
  }
  return md;
}

}  // namespace leeway::study
