#pragma once
// The figure of a mission run: the track over the mission's geometry (marks with their rounding
// side, start, finish and gate lines, waypoints, the station circle, the scan grid with the cells
// visited shaded), the corridor round the legs sailed, the laylines to the upwind marks, the wind
// arrow, and where each tack and gybe happened. East on x, north on y, equal scale.

#include <string>
#include <vector>

#include "leeway/mission/mission.hpp"
#include "leeway/mission/referee.hpp"
#include "leeway/report/gnuplot.hpp"
#include "leeway/sim/recorder.hpp"

namespace leeway::report {

struct MissionFigure {
  std::string title;
  const mission::Mission* mission = nullptr;   // null: the track alone
  const mission::Score* score = nullptr;       // null: no manoeuvres, no cells shaded
  const sim::Recording* recording = nullptr;   // null or empty: the mission alone ("no track")
  double wind_from_rad = 0.0;     // mean true wind direction (from), clockwise from north (rad)
  double corridor_m = 0.0;        // line follower corridor half-width round each leg sailed (0: none)
  double close_hauled_rad = 0.0;  // laylines to each upwind mark at this angle off the wind (0: none)
  std::vector<mission::Segment> legs_sailed;  // the lines the controller followed (may be empty)
};

// The gnuplot script that draws `f` into png_path, its data inline (one file per figure). Throws
// core::InputError when there is nothing to draw (no mission geometry and no track) or the score's
// cells do not match the scan grid.
std::string mission_figure_script(const std::string& png_path, const MissionFigure& f);

// Writes png_path's script (png_path with .gp for .png) and queues it in the batch.
void add_mission_figure(FigureBatch& batch, const std::string& png_path, const MissionFigure& f);

}  // namespace leeway::report
