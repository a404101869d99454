#pragma once
// The polar diagram of a boat from its full dynamic model (leeway polar): for each true wind
// speed and angle, the 4-DOF boat is sailed in steady wind (paper 1's log profile, no gusts, no
// direction noise) with its heading held by a PD autopilot, and the boom angle is searched for
// the highest steady boat speed. Every trim is a time simulation that stops as soon as the speed
// has settled, and starts from a state already sailing (the previous trim's, or the fastest
// found), so a point costs about 20 min of simulated time (some 29 trims of 40 s on average),
// not long fixed runs. docs/model-notes.md, section 12.

#include <string>
#include <vector>

#include "leeway/sim/progress.hpp"
#include "leeway/sim/scenario.hpp"

namespace leeway::study {

struct PolarSettings {
  std::vector<double> tws_kn{4, 6, 8, 12, 16};  // true wind speeds at 10 m (kn)
  std::vector<double> twa_deg;                  // true wind angles off the bow (deg); empty: 30..180 step 5
  unsigned jobs = 0;                            // worker threads; 0: one per core
  double control_dt_s = 0.05;    // autopilot period (s)
  double kp = 4.0;               // autopilot: rudder per heading error (rad/rad); stiff, so that the
                                 // steady helm costs a heading error of a quarter of the rudder angle
  double kd_s = 8.0;             // and per yaw rate (rad per rad/s)
  double window_s = 4.0;         // settling is judged on means over windows this long (s)
  double settled_mps = 0.002;    // settled when two windows' mean speeds differ by less (m/s)
  double max_evaluation_s = 150; // an evaluation that has not settled by then is taken as it is (s)
  double scan_step_deg = 10;     // the coarse scan of boom angles from 0 (deg)
  double boom_max_deg = 85;      // the search's widest boom: a real one meets the shrouds near there (deg)
  double trim_tolerance_deg = 0.5;  // the golden-section search around the scan's best (deg)
  double held_deg = 5.0;         // a heading mean error beyond this: the autopilot could not hold it
  double fast_start_mps = 4.0;   // the scan from sheeted in starts at this surge, as a sailor who has
                                 // built speed before trimming in; from 2 m/s a close-hauled trim can
                                 // settle on a stalled branch (m/s)
};

// One point of the polar, at the best trim found.
struct PolarPoint {
  double tws_kn = 0, twa_deg = 0;
  bool ok = false;             // a steady state was reached with the heading held
  std::string note;            // why not (capsize, heading not held, not settled, ...)
  double speed_mps = 0;        // surge through the water: the log's boat speed (m/s)
  double vmg_mps = 0;          // speed made good toward (+) or away from (-) the wind (m/s)
  double heel_deg = 0;         // mean |roll| (deg)
  double leeway_deg = 0;       // drift angle atan2(v, u) to leeward (deg)
  double rudder_deg = 0;       // mean rudder, + weather helm (bow to windward) (deg)
  double boom_deg = 0;         // best boom angle off the centreline (deg)
  double aws_mps = 0, awa_deg = 0;  // apparent wind at the sail (m/s, deg off the bow)
  double froude = 0;           // speed / sqrt(g L_WL)
  double simulated_s = 0;      // simulated time spent on the point (s)
  int evaluations = 0;         // trims tried
};

struct Polar {
  std::string scenario, boat_preset;
  std::vector<double> tws_kn, twa_deg;
  std::vector<PolarPoint> points;  // twa-major: points[i_twa * tws.size() + i_tws]
  const PolarPoint& at(std::size_t i_twa, std::size_t i_tws) const { return points[i_twa * tws_kn.size() + i_tws]; }
};

// One point alone (what the pool runs). Throws InputError if the scenario's boat is not wille4dof.
PolarPoint polar_point(const sim::Scenario& sc, double tws_kn, double twa_deg, const PolarSettings& s);

// Throws core::InputError naming the value and its range for a wind speed outside [0.5, 60] kn
// or an angle outside [0, 180] deg (NaN included), and for a boat the polar cannot sail (the
// 3-DOF boat). compute_polar calls it first; a caller that writes files can call it before.
void check_polar_request(const sim::Scenario& sc, const PolarSettings& s);

// Every point on `s.jobs` threads; the result does not depend on the number of threads.
// `progress` hears points done; its stop flag ends the work with sim::Interrupted thrown.
Polar compute_polar(const sim::Scenario& sc, const PolarSettings& s, const sim::Progress* progress = nullptr);

// The best VMG angle upwind (twa < 90) and downwind (twa > 90) for wind column i_tws (-1: none).
struct VmgBest {
  int upwind = -1, downwind = -1;  // index into twa_deg
};
VmgBest best_vmg(const Polar& p, std::size_t i_tws);

// polar.csv: tab-separated, first row "twa/tws" and the wind speeds (kn), then one row per
// angle (deg) with the boat speeds (kn); points not reached are written 0 (the routing programs'
// convention for the no-go zone).
std::string polar_csv(const Polar& p);
// polar.json: settings, and every point with its heel, leeway, rudder, trim and apparent wind.
std::string polar_json(const Polar& p, const PolarSettings& s);
// Writes polar.csv, polar.json and figures/polar.png (+ .gp) under out_dir.
void write_polar(const std::string& out_dir, const Polar& p, const PolarSettings& s);

}  // namespace leeway::study
