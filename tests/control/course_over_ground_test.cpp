// The course-over-ground mode of paper 1's course controller (issue 12, docs/model-notes.md 15):
// the correction step on its own, then the course_over_ground scenario (course_control's boat
// and wind with a current across the course) against paper 1's through-the-water mode.

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/control/course_control.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace leeway {
namespace {

using control::CourseControlParams;
using control::CourseMode;
using control::GroundCorrectionParams;
using control::GroundCorrectionState;
using core::deg2rad;
using core::rad2deg;

// A boat sailing at `sog`; the wind abeam unless given, so that the wind guard stays out of the way.
boat::Observation moving(double heading_deg, double course_deg, double sog = 2.5,
                         double wind_from_deg = 90.0) {
  boat::Observation o;
  o.heading_rad = deg2rad(heading_deg);
  o.course_rad = deg2rad(course_deg);
  o.speed_over_ground_mps = sog;
  o.true_wind_from_rad = deg2rad(wind_from_deg);
  return o;
}

// ---------------------------------------------------------------------------------------------
// The correction step

// The first step takes the measured drift (course minus heading) as it is; later ones low-pass
// it with 1 - exp(-dt/T) and add the integral of the course error.
TEST(GroundCorrection, FiltersTheMeasuredDriftAndIntegratesTheCourseError) {
  GroundCorrectionParams p;
  p.filter_s = 10.0;
  p.integral_per_s = 0.05;
  GroundCorrectionState s;
  const double chi_d = 0.0;
  // heading -8 deg, course over ground +4 deg: drift 12 deg, course error 4 deg
  double b = control::ground_correction(moving(-8.0, 4.0), chi_d, 0.1, p, s);
  const double i1 = 0.05 * deg2rad(4.0) * 0.1;
  EXPECT_NEAR(b, deg2rad(12.0) + i1, 1e-15);
  // a new drift of 14 deg (heading -10, course 4)
  b = control::ground_correction(moving(-10.0, 4.0), chi_d, 0.1, p, s);
  const double keep = std::exp(-0.1 / 10.0);
  const double drift = keep * deg2rad(12.0) + (1 - keep) * deg2rad(14.0);
  EXPECT_NEAR(b, drift + 2 * i1, 1e-15);
}

// Course to starboard of the desired one turns the bow to port (beta_b grows, psi_d = chi_d -
// beta_b falls), and to port the other way: the integral has the sign that closes the loop.
TEST(GroundCorrection, IntegralTurnsTowardTheDesiredCourse) {
  GroundCorrectionParams p;
  p.filter_s = 10.0;
  for (double err_deg : {3.0, -3.0}) {
    // no drift (course = heading = 0), chi_d = -err: the course is err to starboard of chi_d
    GroundCorrectionState s;
    double b = 0.0;
    for (int i = 0; i < 100; ++i) b = control::ground_correction(moving(0.0, 0.0), -deg2rad(err_deg), 0.1, p, s);
    EXPECT_NEAR(b, 100 * p.integral_per_s * deg2rad(err_deg) * 0.1, 1e-12) << err_deg;
  }
}

// Below min_speed_mps the course is not trusted: the state stays as it was.
TEST(GroundCorrection, HoldsBelowTheMinimumSpeed) {
  GroundCorrectionParams p;
  GroundCorrectionState s;
  const double b = control::ground_correction(moving(0.0, 10.0), 0.0, 0.1, p, s);
  const GroundCorrectionState before = s;
  const double held = control::ground_correction(moving(0.0, 80.0, 0.2), 0.0, 0.1, p, s);
  EXPECT_EQ(held, b);
  EXPECT_EQ(s.drift, before.drift);
  EXPECT_EQ(s.integral, before.integral);
  // at rest from the start nothing is measured
  GroundCorrectionState rest;
  EXPECT_EQ(control::ground_correction(moving(0.0, 80.0, 0.0), 0.0, 0.1, p, rest), 0.0);
  EXPECT_FALSE(rest.started);
}

// beta_b stays within +-limit, and the integral does not wind up at the clamp: when the error
// reverses, beta_b leaves the clamp at once.
TEST(GroundCorrection, ClampsWithoutWindUp) {
  GroundCorrectionParams p;
  p.limit_rad = deg2rad(20.0);
  p.integral_per_s = 0.5;
  GroundCorrectionState s;
  double b = 0.0;
  for (int i = 0; i < 2000; ++i) b = control::ground_correction(moving(-5.0, 40.0), 0.0, 0.1, p, s);
  EXPECT_DOUBLE_EQ(b, p.limit_rad);
  EXPECT_LE(s.drift + s.integral, p.limit_rad + 0.5 * deg2rad(40.0) * 0.1);
  b = control::ground_correction(moving(-5.0, -10.0), 0.0, 0.1, p, s);
  EXPECT_LT(b, p.limit_rad);
}

// Wind from 310 deg, course 0 (close hauled on port tack) and a strong set to the east: the bow
// may come up only to 40 deg off the wind, beta_b <= 50 - 40 = 10 deg. Without the guard
// (min_wind_angle 0) the same drift asks for 25 deg.
TEST(GroundCorrection, WindGuardKeepsTheBowOffTheWind) {
  for (double guard_deg : {40.0, 0.0}) {
    GroundCorrectionParams p;
    p.min_wind_angle_rad = deg2rad(guard_deg);
    GroundCorrectionState s;
    double b = 0.0;
    for (int i = 0; i < 3000; ++i)
      b = control::ground_correction(moving(-5.0, 20.0, 2.0, 310.0), 0.0, 0.1, p, s);
    if (guard_deg > 0)
      EXPECT_NEAR(rad2deg(b), 10.0, 1e-9);
    else
      EXPECT_GT(rad2deg(b), 24.9);
  }
}

TEST(GroundCorrection, ModeIsReadFromTheScenario) {
  const auto sc = io::load_scenario("course_over_ground");
  const auto& p = sc.controller.get<CourseControlParams>();
  EXPECT_EQ(p.mode, CourseMode::kOverGround);
  EXPECT_EQ(io::load_scenario("course_control").controller.get<CourseControlParams>().mode,
            CourseMode::kCourse);
  EXPECT_NEAR(sc.current.speed_mps, 0.5, 1e-12);
  EXPECT_NEAR(rad2deg(sc.current.toward_rad), 270.0, 1e-12);
}

// The mode's state lives in Memory: a controller restored from another's memory mid-run gives
// the same commands, bit for bit, as the one it came from; a fresh one does not.
TEST(GroundCorrection, MemoryHoldsTheState) {
  const auto sc = io::load_scenario("course_over_ground", {"run.duration_s=60", "run.record_dt_s=0.01"});
  const auto run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failed) << run.failure;
  const auto& p = sc.controller.get<CourseControlParams>();
  control::CourseControl a(p), b(p), fresh(p);
  const auto& rows = run.recording.rows;
  const std::size_t half = rows.size() / 2;
  for (std::size_t i = 0; i < half; ++i) a.update(rows[i].obs, 0.01);
  b.restore(a.memory());
  std::size_t differ = 0, differ_fresh = 0;
  for (std::size_t i = half; i < rows.size(); ++i) {
    const double ra = a.update(rows[i].obs, 0.01).rudder_rad;
    if (b.update(rows[i].obs, 0.01).rudder_rad != ra) ++differ;
    if (fresh.update(rows[i].obs, 0.01).rudder_rad != ra) ++differ_fresh;
  }
  EXPECT_EQ(differ, 0u);
  EXPECT_GT(differ_fresh, 0u);
}

// ---------------------------------------------------------------------------------------------
// In a cross current (the course_over_ground scenario: 5 m/s gusts from 310 deg, course 0)

struct GroundTrack {
  bool failed = true;
  double error_deg = NAN;        // ground track over the settled window minus chi_d
  double worst_window_deg = NAN;  // the largest |error| of the 20 s windows in it
  double speed_water_mps = NAN;  // mean surge through the water over the window
  double heading_sd_deg = NAN;   // standard deviation of the heading over the window
};

constexpr double kSettledFrom = 100.0, kEnd = 200.0, kWindow = 20.0;

double bearing_deg(const boat::Observation& a, const boat::Observation& b) {
  return rad2deg(std::atan2(b.east_m - a.east_m, b.north_m - a.north_m));
}

// The ground track is the bearing of the displacement over the window: what a chart shows.
const GroundTrack& ground_track(const std::string& mode, double current_mps, double toward_deg,
                                const std::string& extra = "controller.course_deg=0") {
  static std::map<std::string, GroundTrack> cache;
  std::ostringstream key;
  key << mode << ' ' << current_mps << ' ' << toward_deg << ' ' << extra;
  auto it = cache.find(key.str());
  if (it != cache.end()) return it->second;
  std::ostringstream c, t;
  c << current_mps;
  t << toward_deg;
  const auto sc = io::load_scenario("course_over_ground", {"controller.mode=" + mode,
                                                           "current.speed_mps=" + c.str(),
                                                           "current.toward_deg=" + t.str(), extra});
  const auto run = sim::run_scenario(sc);
  GroundTrack g;
  g.failed = run.failed;
  std::vector<const boat::Observation*> marks;  // the rows at 100, 120, ..., 200 s
  double sum_u = 0.0, sum_h = 0.0, sum_h2 = 0.0;
  int n = 0;
  for (const auto& row : run.recording.rows) {
    const double t_s = row.obs.t_s;
    if (t_s < kSettledFrom - 1e-9) continue;
    sum_u += row.obs.surge_water_mps;
    const double h = rad2deg(core::wrap_pi(row.obs.heading_rad));
    sum_h += h;
    sum_h2 += h * h;
    ++n;
    if (std::abs(std::remainder(t_s - kSettledFrom, kWindow)) < 1e-6) marks.push_back(&row.obs);
  }
  if (!g.failed && marks.size() == 6) {
    g.error_deg = bearing_deg(*marks.front(), *marks.back());
    g.worst_window_deg = 0.0;
    for (std::size_t i = 1; i < marks.size(); ++i)
      g.worst_window_deg = std::max(g.worst_window_deg, std::abs(bearing_deg(*marks[i - 1], *marks[i])));
    g.speed_water_mps = sum_u / n;
    g.heading_sd_deg = std::sqrt(std::max(0.0, sum_h2 / n - (sum_h / n) * (sum_h / n)));
  } else {
    g.failed = true;
  }
  return cache.emplace(key.str(), g).first->second;
}

std::string text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

void record(const std::string& name, const GroundTrack& g) {
  ::testing::Test::RecordProperty(name + "_error_deg", text(g.error_deg));
  ::testing::Test::RecordProperty(name + "_worst_window_deg", text(g.worst_window_deg));
}

// 0.5 m/s across the course to windward (west, the scenario) and on the two diagonals that set
// the boat to windward: the ground track over 100-200 s within 0.5 deg of the desired 0 deg, and
// every 20 s stretch of it too (measured: within 0.21 deg; a slow oscillation would show there).
TEST(CourseOverGround, HoldsTheGroundTrackInACrossCurrent) {
  for (double toward : {270.0, 225.0, 315.0}) {
    const auto& g = ground_track("over_ground", 0.5, toward);
    record("over_ground_toward_" + text(toward), g);
    ASSERT_FALSE(g.failed) << toward;
    EXPECT_LT(std::abs(g.error_deg), 0.5) << toward;
    EXPECT_LT(g.worst_window_deg, 0.5) << toward;
  }
}

// Where course 0 is fetchable with the heading it needs (the drift stemmed) clear of the wind
// guard: a close reach (the wind from 290 deg, 70 deg off), the beam (270), a broad reach (240)
// and nearly a run (200, 160 deg off), with 0.5 m/s straight across to either side: ground track
// within 0.5 deg over 100-200 s (measured: within 0.10 deg) and every 20 s stretch within 1 deg
// (measured: 0.51 deg at most, on the close reach set to leeward; 0.13-0.34 deg elsewhere).
// Paper 1's mode in the same runs is set off by 7-15 deg.
TEST(CourseOverGround, HoldsTheGroundTrackOnEveryFetchablePointOfSail) {
  for (double from : {290.0, 270.0, 240.0, 200.0}) {
    for (double toward : {90.0, 270.0}) {
      const std::string wind = "wind.from_deg=" + text(from);
      const auto& g = ground_track("over_ground", 0.5, toward, wind);
      record("over_ground_from_" + text(from) + "_toward_" + text(toward), g);
      ASSERT_FALSE(g.failed) << from << ' ' << toward;
      EXPECT_LT(std::abs(g.error_deg), 0.5) << from << ' ' << toward;
      EXPECT_LT(g.worst_window_deg, 1.0) << from << ' ' << toward;
      const auto& paper = ground_track("course", 0.5, toward, wind);
      ASSERT_FALSE(paper.failed) << from << ' ' << toward;
      EXPECT_GT(std::abs(paper.error_deg), 5.0) << from << ' ' << toward;
    }
  }
}

// No oscillation: the heading over the settled window varies as the gusts make it (measured
// 0.60 deg at k_i = 0.2 /s, 0.17 deg for paper 1's mode). The case that must fail: ten times the
// integral gain, 2 /s, meets the heading loop and swings the heading with an 8 s period (2.8 deg).
TEST(CourseOverGround, DoesNotOscillate) {
  const auto& g = ground_track("over_ground", 0.5, 270.0);
  ASSERT_FALSE(g.failed);
  EXPECT_LT(g.heading_sd_deg, 1.0);
  const auto& fast = ground_track("over_ground", 0.5, 270.0, "controller.ground_integral_per_s=2");
  ASSERT_FALSE(fast.failed);
  EXPECT_GT(fast.heading_sd_deg, 2.0);
}

// Set to leeward (east), course 0 would need the bow 30 deg off the wind: not fetchable. The
// wind guard holds the heading 40 deg off it, so the boat keeps sailing (unguarded it stalls at
// 0.4 m/s and drifts off 70 deg) and is set less than paper 1's mode is (12.5 against 14.5 deg).
TEST(CourseOverGround, SailsAtTheWindGuardWhenTheCourseIsNotFetchable) {
  const auto& g = ground_track("over_ground", 0.5, 90.0);
  const auto& paper = ground_track("course", 0.5, 90.0);
  record("over_ground_toward_90", g);
  ASSERT_FALSE(g.failed);
  EXPECT_GT(g.speed_water_mps, 1.5);
  EXPECT_GT(g.error_deg, 5.0);  // the current wins, as it must
  EXPECT_LT(g.error_deg, paper.error_deg - 1.0);
}

// Without current it does what paper 1's course mode does (Table 2: within 0.5 deg).
TEST(CourseOverGround, HoldsTheCourseWithoutCurrent) {
  const auto& g = ground_track("over_ground", 0.0, 0.0);
  ASSERT_FALSE(g.failed);
  EXPECT_LT(std::abs(g.error_deg), 0.5);
}

// The case that must fail: paper 1's mode holds the course through the water, so the current
// sets it off by about atan(current / speed through the water) (issue 12: 10-14 deg), to the
// side the current goes.
TEST(CourseOverGround, PaperCourseModeIsSetByTheCurrent) {
  for (double toward : {90.0, 270.0}) {
    const auto& g = ground_track("course", 0.5, toward);
    record("course_toward_" + text(toward), g);
    ASSERT_FALSE(g.failed) << toward;
    const double side = toward == 90.0 ? 1.0 : -1.0;
    EXPECT_GT(side * g.error_deg, 8.0) << toward;
    EXPECT_LT(side * g.error_deg, 16.0) << toward;
    // the kinematic estimate, to 1.5 deg (the keel's leeway changes a little with the heading)
    EXPECT_NEAR(side * g.error_deg, rad2deg(std::atan(0.5 / g.speed_water_mps)), 1.5) << toward;
  }
}

}  // namespace
}  // namespace leeway
