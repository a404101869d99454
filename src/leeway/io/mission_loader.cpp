#include "leeway/io/mission_loader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "leeway/core/error.hpp"
#include "leeway/geo/geo_settings.hpp"
#include "leeway/geo/local_frame.hpp"
#include "leeway/sim/run_settings.hpp"

namespace leeway::io {

namespace {

using mission::Leg;
using mission::Point;
using mission::Task;

// Points lie within this of the origin (m): a sailing mission spans kilometres, and farther out
// the flat plane is no longer the sea's surface (it drops 78 km below it at 1000 km).
constexpr double kMaxOffsetM = 1e6;
// Line ends closer than this are one point: nothing to cross (m).
constexpr double kMinLineM = 1e-3;
constexpr double kMinSizeM = 1e-3;
constexpr long long kMaxCells = 1000;  // rows, columns

constexpr Task kTasks[] = {Task::kRoute, Task::kFleetRace, Task::kUpwindBeat, Task::kStationKeeping,
                           Task::kAreaScanning};

[[noreturn]] void fail(const std::string& at, const std::string& what) {
  throw core::InputError(fmt::format("{}: {}", at, what));
}

// A key of [mission] as a message shows it: the value of a number, the header of a table.
std::string shown(const TomlReader& r, const std::string& key) {
  const toml::node& n = *r.node(key);
  if (n.is_table()) return fmt::format("[{}]", r.dotted(key));
  if (n.is_array()) {
    const std::size_t size = n.as_array()->size();
    return fmt::format("{} ({} {})", r.dotted(key), size, size == 1 ? "entry" : "entries");
  }
  if (n.is_number()) return fmt::format("{} = {}", r.dotted(key), *n.value<double>());
  if (n.is_string()) return fmt::format("{} = \"{}\"", r.dotted(key), abbreviate(*n.value<std::string>()));
  return r.dotted(key);
}

// The scenario's [geo] origin, read the first time a point in degrees needs it.
class Origin {
 public:
  explicit Origin(TomlReader& scenario) : scenario_(scenario) {}

  // `point` is the table the latitude was read from, for the message when there is no origin.
  const geo::LocalFrame& frame(const TomlReader& point, double lat_deg) {
    if (frame_) return *frame_;
    const toml::node* g = scenario_.node("geo");
    const toml::table* t = g ? g->as_table() : nullptr;
    if (g && !t) scenario_.table("geo");  // reports a [geo] that is not a table
    if (!t || !t->contains("origin_lat_deg") || !t->contains("origin_lon_deg"))
      fail(point.where("lat_deg"),
           fmt::format("{} = {}: a point in degrees needs the scenario's origin, geo.origin_lat_deg and "
                       "geo.origin_lon_deg in [geo], which {}: give them, or the point as north_m and east_m",
                       point.dotted("lat_deg"), lat_deg, t ? "lacks one of them" : "the scenario does not have"));
    TomlReader geo_reader = scenario_.table("geo");
    const geo::GeoSettings s = geo::read_geo_settings(geo_reader);
    frame_.emplace(s.origin_lat_deg, s.origin_lon_deg);
    return *frame_;
  }

 private:
  TomlReader& scenario_;
  std::optional<geo::LocalFrame> frame_;
};

// A point: { north_m, east_m } (m from the origin) or { lat_deg, lon_deg } (WGS84, through [geo]).
Point read_point(TomlReader& parent, const std::string& key, Origin& origin) {
  TomlReader p = parent.table(key, true);
  const bool metres = p.has("north_m") || p.has("east_m");
  const bool degrees = p.has("lat_deg") || p.has("lon_deg");
  if (metres && degrees)
    fail(parent.where(key), fmt::format("{} gives both north_m/east_m and lat_deg/lon_deg: give one pair",
                                        parent.dotted(key)));
  if (!metres && !degrees)
    fail(parent.where(key), fmt::format("{} gives no position: give north_m and east_m (m from the origin), "
                                        "or lat_deg and lon_deg (WGS84, with an origin in [geo])",
                                        parent.dotted(key)));
  Point pt;
  if (metres) {
    pt.north_m = p.number("north_m", -kMaxOffsetM, kMaxOffsetM, "m");
    pt.east_m = p.number("east_m", -kMaxOffsetM, kMaxOffsetM, "m");
  } else {
    const double lat = p.number("lat_deg", -90, 90, "deg");
    const double lon = p.number("lon_deg", -180, 180, "deg");
    const geo::LocalFrame& frame = origin.frame(p, lat);
    const geo::NorthEast ne = frame.to_local(lat, lon);
    if (!(std::abs(ne.north_m) <= kMaxOffsetM && std::abs(ne.east_m) <= kMaxOffsetM))
      fail(p.where("lat_deg"),
           fmt::format("{} = (lat_deg {}, lon_deg {}) lies {:.0f} m north and {:.0f} m east of the [geo] origin "
                       "({}, {}): outside the allowed range [{}, {}] m",
                       parent.dotted(key), lat, lon, ne.north_m, ne.east_m, frame.origin().lat_deg,
                       frame.origin().lon_deg, -kMaxOffsetM, kMaxOffsetM));
    pt = {ne.north_m, ne.east_m};
  }
  p.reject_unknown();
  return pt;
}

Leg read_leg(TomlReader& r, Origin& origin) {
  Leg leg;
  const std::string kind = r.string("kind", {"waypoint", "mark", "line"});
  if (kind == "line") {
    leg.kind = Leg::Kind::kLine;
    leg.line.a = read_point(r, "from", origin);
    leg.line.b = read_point(r, "to", origin);
    const double length = std::hypot(leg.line.b.north_m - leg.line.a.north_m, leg.line.b.east_m - leg.line.a.east_m);
    if (length < kMinLineM)
      fail(r.where("to"), fmt::format("{} is {} m from {}: a line needs two ends at least {} m apart",
                                      r.dotted("to"), length, r.dotted("from"), kMinLineM));
  } else {
    leg.kind = kind == "mark" ? Leg::Kind::kMark : Leg::Kind::kWaypoint;
    leg.at = read_point(r, "at", origin);
    if (leg.kind == Leg::Kind::kMark)
      leg.side = r.string("round", {"port", "starboard"}) == "port" ? mission::Side::kPort : mission::Side::kStarboard;
  }
  r.reject_unknown();
  return leg;
}

const char* kind_name(Leg::Kind k) {
  switch (k) {
    case Leg::Kind::kWaypoint: return "waypoint";
    case Leg::Kind::kMark: return "mark";
    case Leg::Kind::kLine: return "line";
  }
  return "?";
}

// [[mission.legs]], each with its reader (for the messages of the checks by task).
std::vector<Leg> read_legs(TomlReader& r, Origin& origin, std::vector<TomlReader>& readers) {
  r.mark_read({"legs"});
  const toml::node* n = r.node("legs");
  if (!n) fail(r.where("legs"), fmt::format("{} is missing: give the legs in turn as [[{}]] tables", r.dotted("legs"), r.dotted("legs")));
  const toml::array* a = n->as_array();
  if (!a) fail(r.where("legs"), fmt::format("{} must be an array of tables ([[{}]]), not {}", shown(r, "legs"), r.dotted("legs"),
                                            n->is_table() ? "a single table" : "a single value"));
  std::vector<Leg> legs;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string path = fmt::format("{}[{}]", r.dotted("legs"), i);
    const toml::table* t = (*a)[i].as_table();
    if (!t) fail(where((*a)[i].source()), fmt::format("{} must be a table (a leg), not a single value", path));
    readers.emplace_back(*t, path);
    legs.push_back(read_leg(readers.back(), origin));
  }
  return legs;
}

// The route of each task: what its legs must be.
void check_legs(Task task, const std::vector<Leg>& legs, const TomlReader& r, const std::vector<TomlReader>& readers) {
  const std::string at = r.where("legs"), key = r.dotted("legs");
  const std::string task_name = mission::to_string(task);
  if (legs.empty()) fail(at, fmt::format("{} is empty: task = \"{}\" needs at least one leg", key, task_name));
  const auto kind_error = [&](std::size_t i, const std::string& allowed) {
    fail(readers[i].where("kind"), fmt::format("{} = \"{}\" is not allowed here: {}", readers[i].dotted("kind"),
                                               kind_name(legs[i].kind), allowed));
  };
  if (task == Task::kFleetRace) {
    if (legs.size() < 3)
      fail(at, fmt::format("{} has {} legs: a fleet race needs at least 3 (a start line, one or more marks, a "
                           "finish line)", key, legs.size()));
    if (legs.front().kind != Leg::Kind::kLine)
      kind_error(0, "a fleet race starts on a line: give \"line\" (the start line) first");
    if (legs.back().kind != Leg::Kind::kLine)
      kind_error(legs.size() - 1, "a fleet race ends on a line: give \"line\" (the finish line) last");
    if (std::none_of(legs.begin(), legs.end(), [](const Leg& l) { return l.kind == Leg::Kind::kMark; }))
      fail(at, fmt::format("{} has no mark: a fleet race rounds at least one (kind = \"mark\") between its start "
                           "and finish lines", key));
  } else if (task == Task::kUpwindBeat) {
    if (legs.size() != 1)
      fail(at, fmt::format("{} has {} legs: an upwind beat has exactly one, the waypoint or mark to reach", key,
                           legs.size()));
    if (legs.front().kind == Leg::Kind::kLine)
      kind_error(0, "an upwind beat goes to a point: give \"waypoint\" or \"mark\"");
  }
}

mission::StationRule read_station(TomlReader r, Origin& origin) {
  mission::StationRule s;
  s.anchor = read_point(r, "anchor", origin);
  s.radius_m = r.number("radius_m", kMinSizeM, kMaxOffsetM, "m", s.radius_m);
  s.window_s = r.number("window_s", 1e-3, sim::kMaxDurationS, "s", s.window_s);
  r.reject_unknown();
  return s;
}

mission::ScanArea read_area(TomlReader r, Origin& origin) {
  mission::ScanArea a;
  a.corner = read_point(r, "corner", origin);
  const auto size = [&](const char* key, double corner) {
    const double v = r.number(key, kMinSizeM, 2 * kMaxOffsetM, "m");
    if (corner + v > kMaxOffsetM)
      fail(r.where(key), fmt::format("{} = {} puts the far edge {} m from the origin, outside the allowed range "
                                     "[{}, {}] m: give at most {}",
                                     r.dotted(key), v, corner + v, -kMaxOffsetM, kMaxOffsetM, kMaxOffsetM - corner));
    return v;
  };
  a.north_size_m = size("north_size_m", a.corner.north_m);
  a.east_size_m = size("east_size_m", a.corner.east_m);
  a.rows = static_cast<int>(r.integer("rows", 1, kMaxCells));
  a.columns = static_cast<int>(r.integer("columns", 1, kMaxCells));
  r.reject_unknown();
  return a;
}

}  // namespace

mission::Mission read_mission(TomlReader& scenario) {
  mission::Mission m;
  scenario.mark_read({"mission"});  // listed among the known sections when absent
  if (!scenario.has("mission")) return m;
  TomlReader r = scenario.table("mission");
  Origin origin(scenario);

  std::vector<std::string> names;
  for (Task t : kTasks) names.emplace_back(mission::to_string(t));
  const std::string task = r.string("task", names);
  m.task = kTasks[std::find(names.begin(), names.end(), task) - names.begin()];

  // Keys of another task: refused by name, before anything is read from them.
  struct Owned {
    const char* key;
    bool used;
    const char* by;
  };
  const Owned owned[] = {
      {"legs", mission::is_route(m.task), "route, fleet_race and upwind_beat"},
      {"acceptance_radius_m", mission::is_route(m.task), "route, fleet_race and upwind_beat (for waypoints)"},
      {"station", m.task == Task::kStationKeeping, "station_keeping"},
      {"area", m.task == Task::kAreaScanning, "area_scanning"},
  };
  for (const Owned& o : owned)
    if (r.has(o.key) && !o.used)
      fail(r.where(o.key), fmt::format("{} is not used by task = \"{}\": it belongs to {} (remove it, or change {})",
                                       shown(r, o.key), task, o.by, r.dotted("task")));

  m.no_go_deg = r.number("no_go_deg", 0, 90, "deg", m.no_go_deg);
  m.time_limit_s = r.number("time_limit_s", 0, sim::kMaxDurationS, "s", m.time_limit_s);
  m.stop_when_done = r.boolean("stop_when_done", m.stop_when_done);
  if (mission::is_route(m.task)) {
    m.acceptance_radius_m = r.number("acceptance_radius_m", kMinSizeM, kMaxOffsetM, "m", m.acceptance_radius_m);
    std::vector<TomlReader> readers;
    m.legs = read_legs(r, origin, readers);
    check_legs(m.task, m.legs, r, readers);
  } else if (m.task == Task::kStationKeeping) {
    m.station = read_station(r.table("station", true), origin);
  } else {
    m.area = read_area(r.table("area", true), origin);
  }
  r.reject_unknown();
  return m;
}

}  // namespace leeway::io
