#pragma once
// The referee: scores a run against its mission from what the sensors report, row by row (every
// control instant in run_scenario, whatever the record period), as a judge on the shore would (it knows nothing of the controller). Races by the legs done in turn
// (the string rule for marks, the crossing direction for lines), station keeping by the WRSC 2019
// rule, area scanning by the cells visited, and for every task the tacks, gybes and the longest
// stretch inside the no-go zone.

#include <cstddef>
#include <string>
#include <vector>

#include "leeway/boat/observation.hpp"
#include "leeway/mission/leg_judge.hpp"
#include "leeway/mission/mission.hpp"

namespace leeway::mission {

// A change of the side the true wind comes from: through the bow (a tack) or the stern (a gybe).
struct Manoeuvre {
  enum class Kind { kTack, kGybe };
  Kind kind = Kind::kTack;
  double t_s = 0.0;
  Point at;
};

struct Score {
  Task task = Task::kNone;
  bool completed = false;
  std::string status;            // why not completed, or "completed"
  int legs_done = 0;             // route tasks
  std::vector<double> leg_times_s;  // when each leg was done (s)
  double start_s = -1.0;         // when the clock started: the start line, the window (s); -1: not
  double elapsed_s = 0.0;        // route tasks: from the start (or t = 0) to the last leg (s)
  double mean_distance_m = 0.0;  // station keeping: over the window (m); NaN when it never opened
  double outside_share = 0.0;    // station keeping: the share of the window farther than the radius
                                 // (NaN when it never opened)
  double cells_share = 0.0;      // area scanning: cells visited / cells (completed: all of them)
  std::vector<bool> cells_visited;  // row-major, row 0 the southmost
  double mean_vmg_mps = 0.0;     // upwind beat: toward the mark, over the elapsed time (m/s)
  int tacks = 0;
  int gybes = 0;
  std::vector<Manoeuvre> manoeuvres;
  double longest_no_go_s = 0.0;  // the longest stretch with the true wind within no_go_deg of the bow
};

// The score in one line, as `leeway run` prints it: the task's figure first, then the manoeuvres.
std::string describe(const Score& s);

class Referee {
 public:
  explicit Referee(const Mission& mission);
  // The next row in time order.
  void add(const boat::Observation& obs);
  // The score of the rows so far; the run may go on.
  Score score() const;
  // The task is over: every leg done, the station window run to its end, every cell visited.
  // Manoeuvres and no-go stretches are counted up to here.
  bool done() const { return done_; }

 private:
  // A first leg that is a line with legs after it is a start line: the clock starts on crossing
  // it. A route of one line leg is timed from the run's start, as a route of marks is (it would
  // otherwise start and finish on the same crossing, 0 s however long it took).
  bool starts_on_a_line() const { return m_.legs.size() > 1 && m_.legs[0].kind == Leg::Kind::kLine; }
  void add_leg_progress(const boat::Observation& obs, Point p);
  void add_station(const boat::Observation& obs, Point p);
  void add_area(Point p);
  void add_manoeuvres(const boat::Observation& obs, Point p);

  Mission m_;
  Score s_;
  bool first_ = true;
  bool done_ = false;
  double t_prev_ = 0.0;
  Point p_prev_;
  LegJudge legs_;         // the route's legs done
  int wind_side_ = 0;     // +1 true wind from starboard, -1 from port, 0 not yet known
  double no_go_since_ = -1.0;
  double station_sum_ = 0.0;
  int station_rows_ = 0, station_outside_ = 0;
  double station_end_ = 0.0;  // the last row time inside the window
  double d0_ = 0.0;           // the distance to the beat's mark at the start (m)
};

}  // namespace leeway::mission
