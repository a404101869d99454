#pragma once
// A mission as a scenario's [mission] section describes it: what the boat has to do (a route of
// legs: waypoints to reach, marks to round on a side, lines to cross; station keeping; area
// scanning) and the geometry it is judged on. Pure data in the north/east plane (m):
// io/mission_loader reads it (latitude and longitude converted there through the scenario's [geo]
// origin), mission/referee scores a run against it, control/mission_follower sails it.

#include <vector>

namespace leeway::mission {

struct Point {
  double north_m = 0.0;
  double east_m = 0.0;
};

// A line between two points: a start, finish or gate line, or a leg to follow from a to b.
struct Segment {
  Point a, b;
};

// Which side of the boat a mark stays on as it is rounded.
enum class Side { kPort, kStarboard };

// One step of a route, done in turn.
struct Leg {
  enum class Kind {
    kWaypoint,  // come within the mission's acceptance radius of `at`
    kMark,      // round `at` keeping it on `side` (the string rule: the track must wind round it)
    kLine,      // cross `line` (start, gate, finish) in the direction the route goes
  };
  Kind kind = Kind::kWaypoint;
  Point at;
  Side side = Side::kPort;
  Segment line;
};

enum class Task {
  kNone,            // no [mission]: nothing is scored
  kRoute,           // the legs in turn; scored by the time to finish them
  kFleetRace,       // a start line, marks, a finish line; the time from start to finish
  kUpwindBeat,      // one waypoint dead upwind; the time, the tacks and the mean VMG
  kStationKeeping,  // WRSC: the mean distance to a point over a window from the first approach
  kAreaScanning,    // the share of a grid's cells visited in the time allowed
};

const char* to_string(Task t);
// The tasks sailed as legs in turn (route, fleet race, upwind beat), scored by the time to finish them.
constexpr bool is_route(Task t) { return t == Task::kRoute || t == Task::kFleetRace || t == Task::kUpwindBeat; }

struct StationRule {
  Point anchor;
  double radius_m = 15.0;   // the window opens the first time the boat is this close,
  double window_s = 300.0;  // and lasts this long
};

// The rectangle of an area-scanning task and its grid.
struct ScanArea {
  Point corner;  // the corner with the least north and east (m)
  double north_size_m = 100.0;
  double east_size_m = 100.0;
  int rows = 4;     // cells along north
  int columns = 4;  // cells along east
};

struct Mission {
  Task task = Task::kNone;
  std::vector<Leg> legs;              // kRoute, kFleetRace, kUpwindBeat
  double acceptance_radius_m = 10.0;  // for waypoints
  StationRule station;                // kStationKeeping
  ScanArea area;                      // kAreaScanning
  // The referee times stretches inside the no-go zone: the true wind within this angle of the
  // bow (deg).
  double no_go_deg = 30.0;
  // The task is scored up to this time (s) and incomplete if unfinished by then; 0: the run's end.
  double time_limit_s = 0.0;
  // The run ends once the task is done (Referee::done()), rather than at its duration.
  bool stop_when_done = true;
};

}  // namespace leeway::mission
