// The mission figure: the script names what it must draw, a figure without a track still shows
// the mission, and gnuplot draws it. The missions, tracks and scores here are made up (a fleet
// race with tacks up the first beat and gybes down the run, a station, a scan), so the test does
// not depend on the referee or a controller. The PNGs stay in the test's temporary folder for a
// reader to look at.

#include "leeway/report/mission_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway {
namespace {

namespace fs = std::filesystem;
using mission::Leg;
using mission::Point;

// A boat at 2.5 m/s along the polyline through `corners` (north, east), a row every 0.5 s.
sim::Recording along(const std::vector<Point>& corners) {
  sim::Recording rec;
  double t = 0.0;
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const Point a = corners[i - 1], b = corners[i];
    const double len = std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
    const int n = std::max(1, static_cast<int>(len / 1.25));
    for (int k = i == 1 ? 0 : 1; k <= n; ++k) {
      boat::Observation o;
      o.t_s = t;
      o.north_m = a.north_m + (b.north_m - a.north_m) * k / n;
      o.east_m = a.east_m + (b.east_m - a.east_m) * k / n;
      o.true_wind_speed_mps = 5.0;
      rec.rows.push_back({o, {}});
      t += 0.5;
    }
  }
  return rec;
}

Leg line(Point a, Point b) {
  Leg l;
  l.kind = Leg::Kind::kLine;
  l.line = {a, b};
  return l;
}

Leg mark(Point at, mission::Side side) {
  Leg l;
  l.kind = Leg::Kind::kMark;
  l.at = at;
  l.side = side;
  return l;
}

// A fleet race in a northerly: start line, mark 1 dead upwind (port), mark 2 (port), mark 3
// (starboard), finish line; tacks up the beat, gybes down the run.
struct Race {
  mission::Mission m;
  mission::Score score;
  sim::Recording rec;
  report::MissionFigure fig;
  Race() {
    m.task = mission::Task::kFleetRace;
    m.legs = {line({0, -25}, {0, 25}), mark({300, 0}, mission::Side::kPort),
              mark({150, -180}, mission::Side::kPort), mark({20, -80}, mission::Side::kStarboard),
              line({-10, -40}, {30, -40})};
    const std::vector<Point> tacks{{60, 45}, {130, -45}, {200, 40}, {265, -20}};
    const std::vector<Point> gybes{{110, -170}, {70, -100}};
    std::vector<Point> path{{-30, 0}};
    for (auto p : tacks) path.push_back(p);
    for (Point p : {Point{296, 10}, Point{308, 6}, Point{310, -6}, Point{160, -172}, Point{146, -190},
                    Point{140, -180}})
      path.push_back(p);
    for (auto p : gybes) path.push_back(p);
    for (Point p : {Point{22, -72}, Point{14, -80}, Point{18, -88}, Point{10, -60}}) path.push_back(p);
    rec = along(path);
    score.task = m.task;
    score.completed = true;
    score.status = "completed";
    score.legs_done = 5;
    score.elapsed_s = rec.rows.back().obs.t_s;
    for (auto p : tacks) score.manoeuvres.push_back({mission::Manoeuvre::Kind::kTack, 0.0, p});
    for (auto p : gybes) score.manoeuvres.push_back({mission::Manoeuvre::Kind::kGybe, 0.0, p});
    score.tacks = 4;
    score.gybes = 2;
    fig.title = "Fleet race (made-up run)";
    fig.mission = &m;
    fig.score = &score;
    fig.recording = &rec;
    fig.wind_from_rad = 0.0;
    fig.corridor_m = 40.0;
    fig.close_hauled_rad = core::deg2rad(45.0);
    fig.legs_sailed = {{{0, 0}, {300, 0}}, {{300, 0}, {150, -180}}, {{150, -180}, {20, -80}},
                       {{20, -80}, {10, -40}}};
  }
  Race(const Race&) = delete;
};

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The rows of a datablock `name` of the script (east, north), blank lines dropped.
std::vector<Point> block(const std::string& script, const std::string& name) {
  std::vector<Point> out;
  const auto at = script.find(name + " << EOD\n");
  if (at == std::string::npos) return out;
  std::istringstream in(script.substr(at + name.size() + 8));
  for (std::string row; std::getline(in, row) && row != "EOD";) {
    if (row.empty()) continue;
    const auto comma = row.find(',');
    out.push_back({std::stod(row.substr(comma + 1)), std::stod(row.substr(0, comma))});
  }
  return out;
}

TEST(MissionFigure, ScriptDrawsTheRaceItsManoeuvresAndTheWind) {
  const Race r;
  const std::string s = report::mission_figure_script("race.png", r.fig);
  for (const char* what : {"set output 'race.png'", "set size ratio -1", "east (m)", "north (m)",
                           "'mark 1 (P)'", "'mark 2 (P)'", "'mark 3 (S)'", "'start'", "'finish'",
                           "tack (4)", "gybe (2)", "laylines (45 deg off the wind)", "corridor +-40 m",
                           "wind 5.0 m/s\\nfrom 0 deg", "fleet race: completed", "tacks 4, gybes 2"})
    EXPECT_TRUE(contains(s, what)) << what;
  EXPECT_EQ(block(s, "$tacks").size(), 4u);
  EXPECT_EQ(block(s, "$gybes").size(), 2u);
  EXPECT_EQ(block(s, "$marks").size(), 3u);
  EXPECT_EQ(block(s, "$track").size(), r.rec.rows.size() + 1);  // every row, the last again
  // laylines only to mark 1, the one upwind of the leg before it: two lines, 4 rows
  EXPECT_EQ(block(s, "$laylines").size(), 4u);
}

// An unfinished race's title gives its status once and no elapsed time (it read "incomplete: 3
// of 5 legs done, 3 of 5 legs, elapsed 0.0 s"); a finished one gives both.
TEST(MissionFigure, AnUnfinishedRaceTitleHasNoElapsedTimeAndSaysTheLegsOnce) {
  Race r;
  EXPECT_TRUE(contains(report::mission_figure_script("race.png", r.fig), "5 of 5 legs, elapsed "));
  r.score.completed = false;
  r.score.legs_done = 3;
  r.score.status = "incomplete: 3 of 5 legs done";
  const std::string s = report::mission_figure_script("race.png", r.fig);
  EXPECT_TRUE(contains(s, "fleet race: incomplete: 3 of 5 legs done; tacks 4, gybes 2")) << s;
  EXPECT_FALSE(contains(s, "elapsed"));
}

// The rounding arrow turns the way the boat does: anticlockwise (to port) round a port mark,
// clockwise round a starboard one. The signed area swept round the mark says which.
TEST(MissionFigure, RoundingArrowsTurnTheWayTheBoatTurns) {
  const Race r;
  const auto arc = block(report::mission_figure_script("race.png", r.fig), "$rounding");
  ASSERT_EQ(arc.size(), 3u * 25u);
  for (int k = 0; k < 3; ++k) {
    const Point c = r.m.legs[1 + k].at;
    double swept = 0.0;  // sum of cross products, > 0 anticlockwise (east x, north y)
    for (int i = 1; i < 25; ++i) {
      const Point a = arc[k * 25 + i - 1], b = arc[k * 25 + i];
      swept += (a.east_m - c.east_m) * (b.north_m - c.north_m) - (a.north_m - c.north_m) * (b.east_m - c.east_m);
    }
    const bool port = r.m.legs[1 + k].side == mission::Side::kPort;
    EXPECT_EQ(swept > 0.0, port) << "mark " << k + 1;
  }
}

// Everything drawn lies inside the ranges: the track, the marks, the lines, the corridor.
TEST(MissionFigure, RangesHoldEverythingAtEqualScale) {
  const Race r;
  const std::string s = report::mission_figure_script("race.png", r.fig);
  double x0, x1, y0, y1;
  ASSERT_EQ(std::sscanf(s.substr(s.find("set xrange")).c_str(), "set xrange [%lf:%lf]", &x0, &x1), 2);
  ASSERT_EQ(std::sscanf(s.substr(s.find("set yrange")).c_str(), "set yrange [%lf:%lf]", &y0, &y1), 2);
  EXPECT_NEAR(x1 - x0, y1 - y0, 1e-2);
  for (const auto& row : r.rec.rows) {
    EXPECT_GT(row.obs.east_m, x0);
    EXPECT_LT(row.obs.east_m, x1);
    EXPECT_GT(row.obs.north_m, y0);
    EXPECT_LT(row.obs.north_m, y1);
  }
  // the corridor of the first leg reaches 40 m either side of east 0
  EXPECT_LT(x1 - x0, 1.3 * (190 + 80 + 2 * 40));  // no more than a modest margin
  EXPECT_GT(x1, 40.0);
}

// No track: the mission alone, said so in the title. Nothing at all to draw: an error.
TEST(MissionFigure, WithoutATrackDrawsTheMissionAlone) {
  Race r;
  r.fig.recording = nullptr;
  const std::string s = report::mission_figure_script("race.png", r.fig);
  EXPECT_TRUE(contains(s, "(no track recorded)"));
  EXPECT_FALSE(contains(s, "$track"));
  EXPECT_TRUE(contains(s, "'mark 1 (P)'"));
  sim::Recording empty;
  report::MissionFigure nothing;
  nothing.recording = &empty;
  EXPECT_THROW(report::mission_figure_script("x.png", nothing), core::InputError);
  mission::Mission none;  // a mission with nothing to show
  nothing.mission = &none;
  EXPECT_THROW(report::mission_figure_script("x.png", nothing), core::InputError);
}

mission::Mission scan_mission() {
  mission::Mission m;
  m.task = mission::Task::kAreaScanning;
  m.area.corner = {-50, -50};
  return m;
}

TEST(MissionFigure, CellsMustMatchTheGrid) {
  const auto m = scan_mission();
  mission::Score score;
  score.cells_visited.assign(15, true);  // the grid has 16
  const auto rec = along({{0, 0}, {10, 10}});
  report::MissionFigure f;
  f.mission = &m;
  f.score = &score;
  f.recording = &rec;
  EXPECT_THROW(report::mission_figure_script("x.png", f), core::InputError);
  score.cells_visited.assign(16, false);
  score.cells_visited[5] = true;
  const std::string s = report::mission_figure_script("x.png", f);
  EXPECT_NE(s.find("fc rgb '#b7e4b7' fs solid 1.0 border"), std::string::npos);  // one shaded
  EXPECT_EQ(s.find("fc rgb '#b7e4b7' fs solid 1.0 border"), s.rfind("fc rgb '#b7e4b7' fs solid 1.0 border"));
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return std::string(magic + 1, 3) == "PNG";
}

// gnuplot draws all three kinds in one batch (a race, a station, a scan) and a race's plan.
TEST(MissionFigure, GnuplotDrawsRaceStationAndScan) {
  const fs::path dir = fs::path(::testing::TempDir()) / "leeway_mission_figure";
  fs::create_directories(dir);
  report::FigureBatch batch;
  const Race race;
  report::add_mission_figure(batch, (dir / "race.png").string(), race.fig);

  mission::Mission st;
  st.task = mission::Task::kStationKeeping;
  st.station.anchor = {0, 0};
  std::vector<Point> path{{-90, -60}};
  for (int k = 0; k <= 40; ++k) {  // approach, then figures of eight round the anchor
    const double a = 0.5 * k;
    path.push_back({9 * std::sin(a), 12 * std::sin(a / 2)});
  }
  const auto st_rec = along(path);
  mission::Score st_score;
  st_score.task = st.task;
  st_score.status = "completed";
  st_score.completed = true;
  st_score.mean_distance_m = 7.9;
  st_score.manoeuvres = {{mission::Manoeuvre::Kind::kTack, 0, {8, 3}},
                         {mission::Manoeuvre::Kind::kGybe, 0, {-8, -3}}};
  st_score.tacks = st_score.gybes = 1;
  report::MissionFigure sf;
  sf.title = "Station keeping (made-up run)";
  sf.mission = &st;
  sf.score = &st_score;
  sf.recording = &st_rec;
  sf.wind_from_rad = core::deg2rad(250.0);
  report::add_mission_figure(batch, (dir / "station.png").string(), sf);

  const auto sc = scan_mission();
  std::vector<Point> lawn{{-60, -45}};
  for (int k = 0; k < 3; ++k) {
    const double e = -37.5 + 25 * k;
    lawn.push_back({k % 2 ? 45.0 : -45.0, e});
    lawn.push_back({k % 2 ? 45.0 : -45.0, e + 25});
  }
  const auto sc_rec = along(lawn);
  mission::Score sc_score;
  sc_score.task = sc.task;
  sc_score.status = "time allowed used";
  sc_score.cells_visited.assign(16, false);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 3; ++c) sc_score.cells_visited[r * 4 + c] = true;
  sc_score.cells_visited[3] = true;  // the run's last stretch, along the south edge
  sc_score.cells_share = 13.0 / 16.0;
  report::MissionFigure af;
  af.title = "Area scanning (made-up run)";
  af.mission = &sc;
  af.score = &sc_score;
  af.recording = &sc_rec;
  af.wind_from_rad = core::deg2rad(90.0);
  report::add_mission_figure(batch, (dir / "scan.png").string(), af);

  Race plan;  // the race before it is sailed: no track
  plan.fig.recording = nullptr;
  plan.fig.score = nullptr;
  report::add_mission_figure(batch, (dir / "plan.png").string(), plan.fig);

  ASSERT_EQ(batch.pending(), 4u);
  batch.draw();
  for (const char* name : {"race", "station", "scan", "plan"}) {
    EXPECT_TRUE(is_png(dir / (std::string(name) + ".png"))) << name;
    EXPECT_TRUE(fs::exists(dir / (std::string(name) + ".gp"))) << name;
  }
}

}  // namespace
}  // namespace leeway
