#include "leeway/study/course_control_repro.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"

namespace leeway {
namespace {

using core::deg2rad;

sim::Recording straight(double north, double east) {
  sim::Recording rec;
  for (int i = 0; i <= 10; ++i) {
    sim::Record r;
    r.obs.t_s = i;
    r.obs.north_m = 0.1 * i * north;
    r.obs.east_m = 0.1 * i * east;
    r.obs.speed_over_ground_mps = 2.0;
    rec.rows.push_back(r);
  }
  return rec;
}

// Table 2's error is |atan(east / north)| for a northward course; the signed figure is positive
// to leeward, which is east with the wind from port (310 deg) and west with it from starboard.
TEST(CourseRunFigures, ErrorAndLeewardSignFollowThePaperAndTheWind) {
  const auto port = study::course_run_figures("h", straight(583.1, 32.9), 0.0, deg2rad(310.0));
  EXPECT_NEAR(port.drift_error_deg, 3.23, 0.005);  // the paper's heading-controller row
  EXPECT_NEAR(port.signed_drift_deg, 3.23, 0.005);
  const auto stbd = study::course_run_figures("h", straight(583.1, 32.9), 0.0, deg2rad(50.0));
  EXPECT_NEAR(stbd.signed_drift_deg, -3.23, 0.005);  // drifting to windward
  EXPECT_NEAR(port.mean_speed_mps, 2.0, 1e-12);
}

// For another desired course the track is split along and across it (cross positive to starboard).
TEST(CourseRunFigures, AlongAndCrossTrackForAnyCourse) {
  const double chi = deg2rad(90.0);
  const auto f = study::course_run_figures("c", straight(-10.0, 200.0), chi, deg2rad(10.0));
  EXPECT_NEAR(f.along_m, 200.0, 1e-9);
  EXPECT_NEAR(f.cross_m, 10.0, 1e-9);  // 10 m south of an eastward track is to starboard
  EXPECT_NEAR(f.drift_error_deg, core::rad2deg(std::atan2(10.0, 200.0)), 1e-9);
  // wind from 10 deg is on the port side of an eastward course: starboard is leeward
  EXPECT_GT(f.signed_drift_deg, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Paper 1, Table 2 as Leeway computes it today: a regression, not a comparison with the paper
// (docs/reproductions.md says why Leeway sails slower and drifts less under the course
// controller; tests/control/course_control_test.cpp holds the runs to the bounds).
//
// The run is deterministic and insensitive to rounding (a 1-ulp change of the start moves these
// figures by 1e-13) and to the step (dt = 0.005 s moves them by under 2e-5 m and 1e-6 deg), so
// the bands are set against physics changes, at a few per cent and a few hundredths of a degree:
// - north_m and mean_speed_mps within 1 % (5 m, 0.025 m/s): 3.5 % less sail area takes 9 m and
//   0.044 m/s off the heading controller's run, 2 % more wind at 10 m adds 10 m;
// - drift_error_deg and signed_drift_deg within 0.02 deg: 2 % more keel area takes 0.04 deg off
//   the heading controller's 3.30 deg, the keel's centre of effort 4 cm further forward 0.023 deg;
// - east_m within 2 % (0.6 m) for the heading controller and 0.15 m for the course controllers,
//   the 0.02 deg band as a cross-track distance over 470 m (for the heading controller east
//   follows from north and the error; 2 % is what its 1 % and 0.02 deg bands allow together).
// Smaller changes pass these bands: the boat 6 % heavier, the hull's linear sway damping doubled
// (2 N at this drift; it moves the course controller's -0.35 m by 0.14 m). The golden summaries
// (tests/golden) catch those.
// Measured by `leeway reproduce course-control` (out/summary.json) on the commit that set them.

struct Table2Regression {
  const char* run;
  double north_m, east_m, east_band_m, drift_error_deg, signed_drift_deg, mean_speed_mps;
};
constexpr Table2Regression kToday[] = {
    {"heading", 503.124742431452, 28.984467955066428, 0.02 * 28.984467955066428,
     3.2971031615562456, 3.2971031615562456, 2.519890297600804},
    {"course", 471.45455800258287, -0.3452369345876412, 0.15, 0.0419565691167092,
     -0.0419565691167092, 2.357458198058122},
    {"course_drag", 472.4744157509744, 0.459505689876025, 0.15, 0.0557230773004907,
     0.0557230773004907, 2.362551156380848},
};
constexpr double kNorthBand = 0.01, kSpeedBand = 0.01, kAngleBandDeg = 0.02;

const std::vector<study::CourseControlRun>& table2_runs() {
  static const std::vector<study::CourseControlRun> runs = study::run_course_control();
  return runs;
}

TEST(Table2Regression, EachFigureWithinItsBandOfTodaysValue) {
  const auto& runs = table2_runs();
  ASSERT_EQ(runs.size(), 3u);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& f = runs[i].figures;
    const auto& t = kToday[i];
    SCOPED_TRACE(t.run);
    ASSERT_EQ(f.name, t.run);
    ASSERT_FALSE(f.failed) << f.failure;
    RecordProperty(std::string(t.run) + "_north_m", std::to_string(f.north_m));
    RecordProperty(std::string(t.run) + "_east_m", std::to_string(f.east_m));
    RecordProperty(std::string(t.run) + "_error_deg", std::to_string(f.drift_error_deg));
    EXPECT_NEAR(f.north_m, t.north_m, kNorthBand * t.north_m);
    EXPECT_NEAR(f.east_m, t.east_m, t.east_band_m);
    EXPECT_NEAR(f.drift_error_deg, t.drift_error_deg, kAngleBandDeg);
    EXPECT_NEAR(f.signed_drift_deg, t.signed_drift_deg, kAngleBandDeg);
    EXPECT_NEAR(f.mean_speed_mps, t.mean_speed_mps, kSpeedBand * t.mean_speed_mps);
  }
}

// The reduction of the error by the course controller, as report.md states it (98.7 %; the
// paper's 93 %): the 0.02 deg bands above allow 0.6 points of it.
TEST(Table2Regression, ErrorReductionWithinItsBandOfTodays98_7Percent) {
  const auto& runs = table2_runs();
  ASSERT_EQ(runs.size(), 3u);
  const double h = runs[0].figures.drift_error_deg, c = runs[1].figures.drift_error_deg;
  EXPECT_NEAR(100.0 * (1.0 - c / h), 98.73, 0.7);
}

}  // namespace
}  // namespace leeway
