#include "leeway/report/mission_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::report {

namespace {

using mission::Leg;
using mission::Point;

// Colours, one per kind of thing, kept apart from the track's blue.
constexpr const char* kTrack = "#1f77b4";
constexpr const char* kMark = "#d62728";
constexpr const char* kLine = "#9467bd";
constexpr const char* kLeg = "#ff7f0e";
constexpr const char* kLayline = "#7f7f7f";
constexpr const char* kWind = "#17becf";
constexpr const char* kTack = "#2ca02c";
constexpr const char* kGybe = "#e377c2";
constexpr const char* kStation = "#8c564b";

// The most track points drawn: enough for a smooth line at any zoom a PNG allows.
constexpr std::size_t kMaxTrackPoints = 4000;

// The bounding box of what is drawn (east x, north y).
struct Box {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  double y0 = x0, y1 = -x0;
  void add(double east, double north, double r = 0.0) {
    x0 = std::min(x0, east - r);
    x1 = std::max(x1, east + r);
    y0 = std::min(y0, north - r);
    y1 = std::max(y1, north + r);
  }
  void add(const Point& p, double r = 0.0) { add(p.east_m, p.north_m, r); }
  bool empty() const { return !(x0 <= x1); }
};

// A datablock: rows of comma-separated values (the preamble's separator).
struct Block {
  explicit Block(std::string n) : name(std::move(n)) {}
  std::string name, body;
  void row(double east, double north) { body += fmt::format("{:.3f},{:.3f}\n", east, north); }
  void gap() { body += "\n"; }
  bool empty() const { return body.empty(); }
  std::string text() const { return fmt::format("{} << EOD\n{}EOD\n", name, body); }
};

Point midpoint(const mission::Segment& s) {
  return {(s.a.north_m + s.b.north_m) / 2, (s.a.east_m + s.b.east_m) / 2};
}

// Where a leg is, for the one after it to start from: the point, or a line's middle.
Point leg_point(const Leg& l) { return l.kind == Leg::Kind::kLine ? midpoint(l.line) : l.at; }

std::string line_name(std::size_t i, std::size_t n_legs, int gate) {
  if (n_legs == 1) return "line";
  if (i == 0) return "start";
  if (i + 1 == n_legs) return "finish";
  return fmt::format("gate {}", gate);
}

std::string deg(double rad) {
  double d = std::fmod(core::rad2deg(rad), 360.0);
  if (d < 0) d += 360.0;
  return fmt::format("{:.0f} deg", d);
}

std::string score_line(const mission::Mission& m, const mission::Score& s) {
  using mission::Task;
  std::string what;
  switch (m.task) {
    // An unfinished route has no elapsed time, and its status already counts the legs.
    case Task::kRoute:
    case Task::kFleetRace:
      if (s.completed) what = fmt::format("{} of {} legs, elapsed {:.1f} s", s.legs_done, m.legs.size(), s.elapsed_s);
      break;
    case Task::kUpwindBeat:
      if (s.completed) what = fmt::format("elapsed {:.1f} s, mean VMG {:.2f} m/s", s.elapsed_s, s.mean_vmg_mps);
      break;
    case Task::kStationKeeping:
      what = !std::isfinite(s.mean_distance_m) ? s.status
                             : fmt::format("mean distance {:.1f} m, {:.0f} % of the window outside", s.mean_distance_m,
                                           100.0 * s.outside_share);
      break;
    case Task::kAreaScanning:
      what = fmt::format("{:.0f} % of the cells visited", 100.0 * s.cells_share);
      break;
    case Task::kNone: break;
  }
  std::string task = mission::to_string(m.task);  // "fleet_race": a title says "fleet race"
  std::replace(task.begin(), task.end(), '_', ' ');
  std::string out = fmt::format("{}: {}", task, s.status);
  if (!what.empty()) out += ", " + what;
  return out + fmt::format("; tacks {}, gybes {}", s.tacks, s.gybes);
}

}  // namespace

std::string mission_figure_script(const std::string& png_path, const MissionFigure& f) {
  const mission::Mission* m = f.mission;
  const bool has_track = f.recording && !f.recording->rows.empty();
  const bool station = m && m->task == mission::Task::kStationKeeping;
  const bool area = m && m->task == mission::Task::kAreaScanning;
  if (!has_track && !(m && (!m->legs.empty() || station || area)))
    throw core::InputError(png_path + ": a mission figure needs a track or a mission to draw");
  if (area && f.score && !f.score->cells_visited.empty() &&
      f.score->cells_visited.size() != static_cast<std::size_t>(m->area.rows * m->area.columns))
    throw core::InputError(fmt::format("{}: the score has {} cells, the scan grid {} x {}", png_path,
                                       f.score->cells_visited.size(), m->area.rows, m->area.columns));

  // What is drawn, in data blocks and the box round it.
  Box box;
  Block track{"$track"}, ends{"$ends"}, tacks{"$tacks"}, gybes{"$gybes"};
  Block marks{"$marks"}, waypoints{"$waypoints"}, lines{"$lines"}, legs{"$legs"};
  Block anchor{"$anchor"}, laylines{"$laylines"}, rounding{"$rounding"};
  std::string labels, objects;
  int n_obj = 0;
  double mean_wind = 0.0;
  if (has_track) {
    const auto& rows = f.recording->rows;
    const std::size_t step = (rows.size() + kMaxTrackPoints - 1) / kMaxTrackPoints;
    for (std::size_t i = 0; i < rows.size(); i += step) track.row(rows[i].obs.east_m, rows[i].obs.north_m);
    track.row(rows.back().obs.east_m, rows.back().obs.north_m);
    for (const auto& r : rows) {
      box.add(r.obs.east_m, r.obs.north_m);
      mean_wind += r.obs.true_wind_speed_mps;
    }
    mean_wind /= static_cast<double>(rows.size());
  }
  int n_tacks = 0, n_gybes = 0;
  if (f.score)
    for (const auto& mv : f.score->manoeuvres) {
      const bool tack = mv.kind == mission::Manoeuvre::Kind::kTack;
      (tack ? tacks : gybes).row(mv.at.east_m, mv.at.north_m);
      ++(tack ? n_tacks : n_gybes);
      box.add(mv.at);
    }

  // The route's legs. A mark's rounding arrow goes round it the way the boat turns: keeping it to
  // port is a turn to port, anticlockwise on the chart.
  std::vector<std::pair<Point, Point>> upwind;  // (from, mark) for the laylines
  std::vector<Point> mark_points;
  if (m) {
    Point from{};
    bool have_from = has_track;
    if (has_track) from = {f.recording->rows.front().obs.north_m, f.recording->rows.front().obs.east_m};
    int gate = 0, n_mark = 0, n_wp = 0;
    for (std::size_t i = 0; i < m->legs.size(); ++i) {
      const Leg& l = m->legs[i];
      if (l.kind == Leg::Kind::kLine) {
        lines.row(l.line.a.east_m, l.line.a.north_m);
        lines.row(l.line.b.east_m, l.line.b.north_m);
        lines.gap();
        box.add(l.line.a);
        box.add(l.line.b);
        const std::string name = line_name(i, m->legs.size(), ++gate);
        const Point c = midpoint(l.line);
        labels += fmt::format("set label {} at {:.3f},{:.3f} offset 0.8,0.8 tc rgb '{}' boxed back\n",
                              gp_quote(name), c.east_m, c.north_m, kLine);
      } else {
        const bool is_mark = l.kind == Leg::Kind::kMark;
        const std::string name =
            is_mark ? fmt::format("mark {} ({})", ++n_mark, l.side == mission::Side::kPort ? "P" : "S")
                    : fmt::format("WP {}", ++n_wp);
        (is_mark ? marks : waypoints).row(l.at.east_m, l.at.north_m);
        labels += fmt::format("set label {} at {:.3f},{:.3f} offset 1.2,-1.2 tc rgb '{}' boxed back\n",
                              gp_quote(name), l.at.east_m, l.at.north_m, is_mark ? kMark : "#000000");
        if (!is_mark)
          objects += fmt::format("set object {} circle at {:.3f},{:.3f} size {:.3f} fs empty border "
                                 "lc rgb '#000000' dt 3 lw 1 front\n",
                                 ++n_obj, l.at.east_m, l.at.north_m, m->acceptance_radius_m);
        box.add(l.at, is_mark ? 0.0 : m->acceptance_radius_m);
        if (is_mark) mark_points.push_back(l.at);
        if (have_from) {
          const double bearing = std::atan2(l.at.east_m - from.east_m, l.at.north_m - from.north_m);
          if (std::abs(core::wrap_pi(bearing - f.wind_from_rad)) < core::kPi / 2) upwind.push_back({from, l.at});
        }
      }
      from = leg_point(l);
      have_from = true;
    }
    if (station) {
      const auto& st = m->station;
      anchor.row(st.anchor.east_m, st.anchor.north_m);
      objects += fmt::format("set object {} circle at {:.3f},{:.3f} size {:.3f} fs empty border "
                             "lc rgb '{}' dt 2 lw 2 front\n",
                             ++n_obj, st.anchor.east_m, st.anchor.north_m, st.radius_m, kStation);
      box.add(st.anchor, st.radius_m);
    }
    if (area) {
      const auto& a = m->area;
      const double dn = a.north_size_m / a.rows, de = a.east_size_m / a.columns;
      for (int r = 0; r < a.rows; ++r)
        for (int c = 0; c < a.columns; ++c) {
          const std::size_t k = static_cast<std::size_t>(r * a.columns + c);
          const bool visited = f.score && k < f.score->cells_visited.size() && f.score->cells_visited[k];
          const double e0 = a.corner.east_m + c * de, n0 = a.corner.north_m + r * dn;
          objects += fmt::format(
              "set object {} rect from {:.3f},{:.3f} to {:.3f},{:.3f} {} border lc rgb '#a0a0a0' behind\n",
              ++n_obj, e0, n0, e0 + de, n0 + dn,
              visited ? "fc rgb '#b7e4b7' fs solid 1.0" : "fs empty");
        }
      box.add(a.corner);
      box.add(a.corner.east_m + a.east_size_m, a.corner.north_m + a.north_size_m);
    }
  }
  for (const auto& s : f.legs_sailed) {
    legs.row(s.a.east_m, s.a.north_m);
    legs.row(s.b.east_m, s.b.north_m);
    legs.gap();
    box.add(s.a, f.corridor_m);
    box.add(s.b, f.corridor_m);
    const double len = std::hypot(s.b.east_m - s.a.east_m, s.b.north_m - s.a.north_m);
    if (f.corridor_m <= 0.0 || len <= 0.0) continue;
    // the corridor: the band within corridor_m of the line, across its whole length
    const double ue = (s.b.east_m - s.a.east_m) / len, un = (s.b.north_m - s.a.north_m) / len;
    const double oe = -un * f.corridor_m, on = ue * f.corridor_m;
    objects += fmt::format(
        "set object {} polygon from {:.3f},{:.3f} to {:.3f},{:.3f} to {:.3f},{:.3f} to {:.3f},{:.3f} "
        "to {:.3f},{:.3f} fc rgb '{}' fs transparent solid 0.15 noborder behind\n",
        ++n_obj, s.a.east_m + oe, s.a.north_m + on, s.b.east_m + oe, s.b.north_m + on,
        s.b.east_m - oe, s.b.north_m - on, s.a.east_m - oe, s.a.north_m - on, s.a.east_m + oe,
        s.a.north_m + on, kLeg);
  }
  if (box.empty()) throw core::InputError(png_path + ": a mission figure needs a track or a mission to draw");

  // Square ranges with a margin, so that the plot is square, its scale equal and nothing touches
  // the border.
  const double span = std::max({box.x1 - box.x0, box.y1 - box.y0, 20.0}) * 1.12;
  const double cx = (box.x0 + box.x1) / 2, cy = (box.y0 + box.y1) / 2;
  const double x0 = cx - span / 2, x1 = cx + span / 2, y0 = cy - span / 2, y1 = cy + span / 2;

  // Rounding arrows: three quarters of a circle round each mark, in the turning direction.
  const double r_arc = 0.03 * span;
  if (m)
    for (const Leg& l : m->legs) {
      if (l.kind != Leg::Kind::kMark) continue;
      const double dir = l.side == mission::Side::kPort ? 1.0 : -1.0;  // anticlockwise for port
      constexpr int kN = 24;
      double pe = 0, pn = 0;
      for (int k = 0; k <= kN; ++k) {
        const double a = -core::kPi / 2 + dir * 1.5 * core::kPi * k / kN;  // from south of the mark
        const double e = l.at.east_m + r_arc * std::cos(a), n = l.at.north_m + r_arc * std::sin(a);
        if (k == kN)
          labels += fmt::format("set arrow from {:.3f},{:.3f} to {:.3f},{:.3f} head filled size "
                                "screen 0.016,30 lc rgb '{}' lw 2 front\n",
                                pe, pn, e, n, kMark);
        rounding.row(e, n);
        pe = e;
        pn = n;
      }
      rounding.gap();
    }
  // Laylines: the close-hauled courses on either tack that fetch the mark, drawn from the mark
  // downwind across the plot (gnuplot clips them at its border).
  if (f.close_hauled_rad > 0.0)
    for (const auto& [from, mk] : upwind)
      for (double side : {1.0, -1.0}) {
        const double b = f.wind_from_rad + core::kPi + side * f.close_hauled_rad;
        laylines.row(mk.east_m, mk.north_m);
        laylines.row(mk.east_m + 2 * span * std::sin(b), mk.north_m + 2 * span * std::cos(b));
        laylines.gap();
      }
  if (has_track) {
    const auto& o0 = f.recording->rows.front().obs;
    const auto& o1 = f.recording->rows.back().obs;
    ends.row(o0.east_m, o0.north_m);
    ends.gap();
    ends.gap();
    ends.row(o1.east_m, o1.north_m);
  }

  // The wind arrow, in the corner of the plot with the fewest things drawn in it.
  std::vector<Point> crowd = mark_points;
  if (has_track)
    for (const auto& r : f.recording->rows) crowd.push_back({r.obs.north_m, r.obs.east_m});
  if (m) {
    for (const Leg& l : m->legs) crowd.push_back(leg_point(l));
    if (station) crowd.push_back(m->station.anchor);
    if (area)  // the cells' centres: a scan grid fills its part of the plot
      for (int r = 0; r < m->area.rows; ++r)
        for (int c = 0; c < m->area.columns; ++c)
          crowd.push_back({m->area.corner.north_m + (r + 0.5) * m->area.north_size_m / m->area.rows,
                           m->area.corner.east_m + (c + 0.5) * m->area.east_size_m / m->area.columns});
  }
  const double box_w = 0.25 * span;
  const std::array<std::pair<double, double>, 4> corners{
      {{x0 + box_w / 2, y1 - box_w / 2}, {x1 - box_w / 2, y1 - box_w / 2},
       {x0 + box_w / 2, y0 + box_w / 2}, {x1 - box_w / 2, y0 + box_w / 2}}};
  std::size_t best = 0, best_count = std::numeric_limits<std::size_t>::max();
  for (std::size_t k = 0; k < corners.size(); ++k) {
    // Plain copies, not a structured binding: a lambda may not capture one before clang 16.
    const double ce = corners[k].first, cn = corners[k].second;
    const auto count = static_cast<std::size_t>(std::count_if(crowd.begin(), crowd.end(), [&](const Point& p) {
      return std::abs(p.east_m - ce) < box_w / 2 && std::abs(p.north_m - cn) < box_w / 2;
    }));
    if (count < best_count) best = k, best_count = count;
  }
  const auto [we, wn] = corners[best];
  const double toward = f.wind_from_rad + core::kPi, half = 0.08 * span;
  const double de = half * std::sin(toward), dn = half * std::cos(toward);
  std::string wind = fmt::format(
      "set arrow from {:.3f},{:.3f} to {:.3f},{:.3f} head filled size screen 0.02,25 lw 4 lc rgb '{}' front\n",
      we - de, wn - dn + 0.02 * span, we + de, wn + dn + 0.02 * span, kWind);
  const std::string wind_text =
      has_track ? fmt::format("wind {:.1f} m/s\\nfrom {}", mean_wind, deg(f.wind_from_rad))
                : fmt::format("wind from {}", deg(f.wind_from_rad));
  wind += fmt::format("set label \"{}\" at {:.3f},{:.3f} center front tc rgb '#0b6f7a' boxed\n",
                      wind_text, we, wn - 0.10 * span);

  // The script.
  std::string title = f.title;
  if (m && f.score) title += "\\n" + score_line(*m, *f.score);
  if (!has_track) title += "\\n(no track recorded)";
  std::string s = png_preamble(png_path, 1200, 900);
  for (const Block* b : {&track, &ends, &tacks, &gybes, &marks, &waypoints, &lines, &legs, &anchor,
                         &laylines, &rounding})
    if (!b->empty()) s += b->text();
  std::string quoted_title = "\"";
  for (char c : title) {
    if (c == '"') quoted_title += '\\';
    quoted_title += c;
  }
  quoted_title += '"';
  s += fmt::format(
      "set title {} noenhanced\n"
      "set xlabel 'east (m)'\nset ylabel 'north (m)'\n"
      "set size ratio -1\n"
      "set xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\n"
      "set key outside right top font ',11' spacing 1.2\n"
      "set style textbox opaque noborder\n",
      quoted_title, x0, x1, y0, y1);
  s += objects + labels + wind;

  std::vector<std::string> plot;
  auto add = [&](const std::string& clause) { plot.push_back(clause); };
  if (area) {
    add("keyentry with boxes fc rgb '#b7e4b7' fs solid 1.0 title 'scan cell visited'");
    add("keyentry with boxes fs empty lc rgb '#a0a0a0' title 'scan cell not visited'");
  }
  if (f.corridor_m > 0.0 && !legs.empty())
    add(fmt::format("keyentry with boxes fc rgb '{}' fs transparent solid 0.15 noborder title 'corridor +-{:g} m'",
                    kLeg, f.corridor_m));
  if (!legs.empty()) add(fmt::format("$legs using 1:2 with lines dt 2 lw 1.5 lc rgb '{}' title 'legs followed'", kLeg));
  if (!laylines.empty())
    add(fmt::format("$laylines using 1:2 with lines dt 4 lw 1.2 lc rgb '{}' title 'laylines ({:.0f} deg off the wind)'",
                    kLayline, core::rad2deg(f.close_hauled_rad)));
  if (station) {
    add(fmt::format("keyentry with lines dt 2 lw 2 lc rgb '{}' title 'station radius {:g} m'", kStation,
                    m->station.radius_m));
    add(fmt::format("$anchor using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb '{}' title 'anchor'", kStation));
  }
  if (has_track) add(fmt::format("$track using 1:2 with lines lw 1.6 lc rgb '{}' title 'track'", kTrack));
  if (!lines.empty()) add(fmt::format("$lines using 1:2 with linespoints lw 3 pt 7 ps 0.8 lc rgb '{}' title 'start, gate, finish lines'", kLine));
  if (!waypoints.empty())
    add(fmt::format("$waypoints using 1:2 with points pt 12 ps 2 lw 2 lc rgb '#000000' title 'waypoint (acceptance {:g} m)'",
                    m->acceptance_radius_m));
  if (!marks.empty()) {
    add(fmt::format("$marks using 1:2 with points pt 7 ps 1.8 lc rgb '{}' title 'mark: keep to P(ort)/S(tarboard)'", kMark));
    add(fmt::format("$rounding using 1:2 with lines lw 2 lc rgb '{}' title 'rounding direction'", kMark));
  }
  if (has_track) {
    add(fmt::format("$ends index 0 using 1:2 with points pt 5 ps 1.5 lc rgb '{}' title 'start of the run'", kTrack));
    add(fmt::format("$ends index 1 using 1:2 with points pt 4 ps 1.8 lw 2 lc rgb '{}' title 'end ({:.0f} s)'", kTrack,
                    f.recording->rows.back().obs.t_s));
  }
  if (f.score) {
    const std::string t = fmt::format("tack ({})", n_tacks), g = fmt::format("gybe ({})", n_gybes);
    add(n_tacks ? fmt::format("$tacks using 1:2 with points pt 9 ps 1.8 lc rgb '{}' title '{}'", kTack, t)
                : fmt::format("keyentry with points pt 9 ps 1.8 lc rgb '{}' title 'tack (none)'", kTack));
    add(n_gybes ? fmt::format("$gybes using 1:2 with points pt 13 ps 1.8 lc rgb '{}' title '{}'", kGybe, g)
                : fmt::format("keyentry with points pt 13 ps 1.8 lc rgb '{}' title 'gybe (none)'", kGybe));
  }
  s += "plot ";
  for (std::size_t i = 0; i < plot.size(); ++i) s += (i ? ", \\\n     " : "") + plot[i];
  return s + "\n";
}

void add_mission_figure(FigureBatch& batch, const std::string& png_path, const MissionFigure& f) {
  const bool png = png_path.size() > 4 && png_path.compare(png_path.size() - 4, 4, ".png") == 0;
  const std::string gp = (png ? png_path.substr(0, png_path.size() - 4) : png_path) + ".gp";
  batch.add(gp, mission_figure_script(png_path, f));
}

}  // namespace leeway::report
