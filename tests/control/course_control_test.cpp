#include "leeway/control/course_control.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../boat/test_boat.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/frames.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"

namespace leeway {
namespace {

namespace w4 = boat::wille4dof;
using control::CourseControl;
using control::CourseControlParams;
using control::CourseMode;
using core::deg2rad;
using core::rad2deg;

std::string as_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

CourseControlParams params(CourseMode mode, double course_deg = 0.0) {
  CourseControlParams p;
  p.model = testing::paper1_boat().params();
  p.mode = mode;
  p.course_rad = deg2rad(course_deg);
  return p;
}

// What the sensors report close hauled on port tack, heading a little west of north.
boat::Observation close_hauled(double heading_deg = -2.0, double sway = 0.15) {
  w4::State s = testing::rest_state();
  s.psi = deg2rad(heading_deg);
  s.phi = deg2rad(6.0);
  s.u = 2.6;
  s.v = sway;
  s.r = 0.004;
  s.sigma = deg2rad(2.0);
  s.lambda = deg2rad(-3.0);
  env::EnvSample e;
  e.wind_n = core::polar_toward(4.6, deg2rad(130.0));  // from 310 deg
  return w4::observe(testing::paper1_boat(), 0.0, s, {s.sigma, s.lambda}, e);
}

// ---------------------------------------------------------------------------------------------
// The stack's wiring: eq 52 and the sail setpoint

// The command is eq 51 of eq 48 for e1 = psi + beta_b - chi_d (eq 52), the boom the trim law's,
// and the boom rate the controller expects the one its own setpoint gives through the lag.
TEST(CourseControl, CommandIsEq51OfEq48WithTheTrimLawsBoom) {
  const auto& m = testing::paper1_boat();
  const auto& P = m.params();
  const control::HeadingFl fl(P, {});
  const control::SailTrim trim(m.sail(), P.lambda_sat, {});
  for (auto mode : {CourseMode::kHeading, CourseMode::kCourse, CourseMode::kCourseWithDrag})
    for (double chi_deg : {0.0, 15.0, -170.0}) {
      auto p = params(mode, chi_deg);
      p.correction_filter_s = 0.0;  // raw beta_b, to compare with drift_correction itself
      CourseControl ctl(p);
      const auto obs = close_hauled();
      const boat::Command cmd = ctl.update(obs, 0.01);
      const auto view = control::model_view(obs);
      const double boom = trim.boom_angle(obs);
      const double lambda_dot = (boom - obs.sail_rad) / P.T_lambda;
      control::CourseCorrectionParams cc;
      cc.force = mode == CourseMode::kCourseWithDrag ? control::UnwantedForce::kWithDrag
                                                     : control::UnwantedForce::kPaper;
      const double beta_b =
          mode == CourseMode::kHeading ? 0.0 : control::drift_correction(fl, view, lambda_dot, cc);
      EXPECT_EQ(ctl.last_correction(), beta_b);
      const double e1 = core::wrap_pi(obs.heading_rad + beta_b - deg2rad(chi_deg));
      EXPECT_EQ(cmd.rudder_rad, fl.rudder_for_moment(view, fl.desired_moment(view, e1, lambda_dot)));
      EXPECT_EQ(cmd.sail_rad, boom);
    }
}

TEST(CourseControl, HeadingModeNeverCorrects) {
  CourseControl ctl(params(CourseMode::kHeading));
  for (double sway : {0.0, 0.3, -0.3}) {
    ctl.update(close_hauled(-2.0, sway), 0.01);
    EXPECT_EQ(ctl.last_correction(), 0.0);
  }
}

// The mode picks eq 57 or eq 56 whatever correction.force says, and the two differ when the boat
// drifts (the drag variant points up less, section 4's explanation of the paper's residual).
TEST(CourseControl, ModeSelectsTheUnwantedForce) {
  auto p = params(CourseMode::kCourse);
  p.correction_filter_s = 0.0;
  p.correction.force = control::UnwantedForce::kWithDrag;  // overridden by the mode
  CourseControl paper(p);
  p.mode = CourseMode::kCourseWithDrag;
  p.correction.force = control::UnwantedForce::kPaper;
  CourseControl drag(p);
  const auto obs = close_hauled();
  paper.update(obs, 0.01);
  drag.update(obs, 0.01);
  EXPECT_GT(paper.last_correction(), 0.0);  // wind from port: bow to port
  EXPECT_GT(drag.last_correction(), 0.0);
  EXPECT_LT(drag.last_correction(), paper.last_correction());
}

// beta_b is low-pass filtered (first order, time constant correction_filter_s): the first update
// takes the raw value, later ones move toward the new raw value by 1 - exp(-dt/T).
TEST(CourseControl, CorrectionIsLowPassFiltered) {
  const auto& m = testing::paper1_boat();
  const auto& P = m.params();
  const control::HeadingFl fl(P, {});
  const control::SailTrim trim(m.sail(), P.lambda_sat, {});
  auto raw = [&](const boat::Observation& o) {
    const double lambda_dot = (trim.boom_angle(o) - o.sail_rad) / P.T_lambda;
    return control::drift_correction(fl, control::model_view(o), lambda_dot, {});
  };
  auto p = params(CourseMode::kCourse);
  p.correction_filter_s = 5.0;
  CourseControl ctl(p);
  const auto a = close_hauled(-2.0, 0.15), b = close_hauled(-4.0, 0.05);
  ASSERT_GT(std::abs(raw(a) - raw(b)), 1e-3);  // the two observations ask for different beta_b
  ctl.update(a, 0.01);
  EXPECT_EQ(ctl.last_correction(), raw(a));
  const double keep = std::exp(-0.01 / 5.0);
  ctl.update(b, 0.01);
  EXPECT_NEAR(ctl.last_correction(), keep * raw(a) + (1 - keep) * raw(b), 1e-15);
  // held on b for five time constants, it converges to raw(b): e^-5 of the gap remains
  double expected = ctl.last_correction();
  for (int i = 0; i < 2500; ++i) {
    ctl.update(b, 0.01);
    expected = keep * expected + (1 - keep) * raw(b);
  }
  EXPECT_NEAR(ctl.last_correction(), expected, 1e-12);
  EXPECT_NEAR(ctl.last_correction(), raw(b), 0.01 * std::abs(raw(a) - raw(b)));
}

// The filter's factor is kept from one update to the next while dt is unchanged (issue 10): a
// controller fed a changing dt must give, bit for bit, what a fresh controller (which takes the
// exp anew) gives from the same memory. The dt change moves beta_b, so a factor kept past it
// would show (the case that must fail).
TEST(CourseControl, KeptFilterFactorFollowsEveryChangeOfDt) {
  const auto p = params(CourseMode::kCourse);
  CourseControl ctl(p);
  const auto a = close_hauled(-2.0, 0.15), b = close_hauled(-4.0, 0.05);
  ctl.update(a, 0.01);
  for (double dt : {0.01, 0.01, 0.02, 0.02, 0.01, 0.005, 0.01}) {
    const CourseControl::Memory before = ctl.memory();
    CourseControl fresh(p), other_dt(p);
    fresh.restore(before);
    other_dt.restore(before);
    const boat::Command c = ctl.update(b, dt), f = fresh.update(b, dt);
    EXPECT_EQ(ctl.last_correction(), fresh.last_correction()) << "dt " << dt;
    EXPECT_EQ(c.rudder_rad, f.rudder_rad) << "dt " << dt;
    other_dt.update(b, dt == 0.01 ? 0.02 : 0.01);
    EXPECT_NE(other_dt.last_correction(), ctl.last_correction()) << "dt " << dt;
  }
}

// ---------------------------------------------------------------------------------------------
// Determinism

TEST(CourseControl, SameInputsGiveTheSameCommand) {
  // A recorded run (every control step recorded) replayed into fresh controllers: each gives,
  // bit for bit, the command the controller in the run gave; so the controller depends on
  // nothing but the observations and dt.
  const auto sc = io::load_scenario(
      "course_control", {"controller.mode=course", "run.control_dt_s=0.01", "run.record_dt_s=0.01",
                         "run.duration_s=30.0"});
  const auto run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failed) << run.failure;
  ASSERT_EQ(run.recording.rows.size(), 3001u);  // t = 0, 0.01, ..., 30 s
  CourseControl a(sc.controller.get<CourseControlParams>());
  CourseControl b(sc.controller.get<CourseControlParams>());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < run.recording.rows.size(); ++i) {
    const auto& row = run.recording.rows[i];
    const boat::Command ca = a.update(row.obs, 0.01), cb = b.update(row.obs, 0.01);
    EXPECT_EQ(ca.rudder_rad, cb.rudder_rad);
    EXPECT_EQ(ca.sail_rad, cb.sail_rad);
    EXPECT_EQ(a.last_correction(), b.last_correction());
    if (ca.rudder_rad != row.command.rudder_rad || ca.sail_rad != row.command.sail_rad) ++differ;
  }
  EXPECT_EQ(differ, 0u);
  // and the same scenario runs to the same bytes
  const auto again = sim::run_scenario(sc);
  ASSERT_EQ(again.recording.rows.size(), run.recording.rows.size());
  for (std::size_t i = 0; i < run.recording.rows.size(); ++i) {
    const auto &x = run.recording.rows[i], &y = again.recording.rows[i];
    ASSERT_EQ(x.obs.north_m, y.obs.north_m) << i;
    ASSERT_EQ(x.obs.east_m, y.obs.east_m) << i;
    ASSERT_EQ(x.obs.heading_rad, y.obs.heading_rad) << i;
    ASSERT_EQ(x.command.rudder_rad, y.command.rudder_rad) << i;
    ASSERT_EQ(x.command.sail_rad, y.command.sail_rad) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Paper 1, Table 2: the course_control scenario (5 m/s from 310 deg with NORSOK gusts and
// direction noise, course 0, 200 s) under the three modes. Paper: heading controller 583.1 m
// north, 32.9 m east, 3.23 deg; course controller 543.7 m north, -2.15 m east, 0.22 deg.

struct Table2Row {
  sim::ScenarioResult result;
  double north_m, east_m, drift_deg;  // drift = atan2(east, north): leeward (east) positive
  double mean_heading_deg;            // over the settled second half
  double mean_leeway_deg;             // course minus heading over the second half
};

const Table2Row& table2(const std::string& mode) {
  static std::map<std::string, Table2Row> cache;
  auto it = cache.find(mode);
  if (it != cache.end()) return it->second;
  const auto sc =
      io::load_scenario("course_control", {"controller.mode=" + mode, "run.control_dt_s=0.01"});
  Table2Row r;
  r.result = sim::run_scenario(sc);
  const auto& o = r.result.final_observation;
  r.north_m = o.north_m;
  r.east_m = o.east_m;
  r.drift_deg = rad2deg(std::atan2(o.east_m, o.north_m));
  double sum_h = 0.0, sum_l = 0.0;
  int n = 0;
  for (const auto& row : r.result.recording.rows)
    if (row.obs.t_s >= 100.0) {
      sum_h += rad2deg(core::wrap_pi(row.obs.heading_rad));
      sum_l += rad2deg(boat::drift_angle(row.obs));
      ++n;
    }
  r.mean_heading_deg = n ? sum_h / n : NAN;
  r.mean_leeway_deg = n ? sum_l / n : NAN;
  return cache.emplace(mode, std::move(r)).first->second;
}

void expect_completed(const Table2Row& r) {
  ASSERT_FALSE(r.result.failed) << r.result.failure;
  EXPECT_DOUBLE_EQ(r.result.final_observation.t_s, 200.0);
  // the paper sailed 544-583 m in 200 s; Leeway's boat is ~10 % slower (docs/model-notes.md 7):
  // 400-700 m brackets both with room for the sail table and start
  EXPECT_GT(r.north_m, 400.0);
  EXPECT_LT(r.north_m, 700.0);
}

void record(const char* prefix, const Table2Row& r) {
  const std::string p(prefix);
  ::testing::Test::RecordProperty(p + "_north_m", as_text(r.north_m));
  ::testing::Test::RecordProperty(p + "_east_m", as_text(r.east_m));
  ::testing::Test::RecordProperty(p + "_drift_deg", as_text(r.drift_deg));
  ::testing::Test::RecordProperty(p + "_mean_heading_deg", as_text(r.mean_heading_deg));
  ::testing::Test::RecordProperty(p + "_mean_leeway_deg", as_text(r.mean_leeway_deg));
}

// Measured: 503.1 m north, 29.0 m east, 3.30 deg (paper 3.23 deg).
TEST(CourseControlTable2, HeadingControllerDriftsToLeewardAsInThePaper) {
  const auto& h = table2("heading");
  record("heading", h);
  expect_completed(h);
  // Paper 3.23 deg. The drift is the boat's leeway, set by the keel's lift slope and the sail's
  // side force; with substituted keel and sail tables (docs/model-notes.md 4) we ask for the
  // right physics (to leeward, a few degrees), 1.5-6 deg.
  EXPECT_GT(h.drift_deg, 1.5);
  EXPECT_LT(h.drift_deg, 6.0);
  // the heading controller holds the heading: the drift is leeway, not steering
  EXPECT_LT(std::abs(h.mean_heading_deg), 0.5);
  EXPECT_NEAR(h.mean_leeway_deg, h.drift_deg, 1.0);
}

// Measured: 471.5 m north, -0.35 m east, -0.042 deg (paper 0.22 deg), 98.7 % less than the
// heading controller (paper 93 %); mean heading -3.7 deg.
TEST(CourseControlTable2, CourseControllerCancelsTheDrift) {
  const auto& h = table2("heading");
  const auto& c = table2("course");
  record("course", c);
  expect_completed(c);
  EXPECT_LE(std::abs(c.drift_deg), 0.5);                          // paper 0.22 deg
  EXPECT_LE(std::abs(c.drift_deg), 0.15 * std::abs(h.drift_deg));  // >= 85 % less (paper 93 %)
  ::testing::Test::RecordProperty("course_reduction_percent",
                                  as_text(100.0 * (1.0 - std::abs(c.drift_deg) / std::abs(h.drift_deg))));
  // It does so by pointing the bow to windward (port, negative) by about the leeway the heading
  // controller showed: 1 deg covers the speed difference between the two runs.
  EXPECT_LT(c.mean_heading_deg, 0.0);
  EXPECT_NEAR(-c.mean_heading_deg, h.mean_leeway_deg, 1.0);
}

// Measured: 472.5 m north, 0.46 m east, 0.056 deg.
TEST(CourseControlTable2, DragVariantHoldsTheCourseClosest) {
  const auto& d = table2("course_drag");
  record("course_drag", d);
  expect_completed(d);
  EXPECT_LE(std::abs(d.drift_deg), 0.1);
}

}  // namespace
}  // namespace leeway
