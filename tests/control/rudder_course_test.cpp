#include "leeway/control/rudder_course.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/simulate.hpp"

namespace leeway {
namespace {

using control::RudderCourseParams;
using control::rudder_for_course;
using control::steered_angle;
using core::deg2rad;
using core::kPi;
namespace m3 = boat::melin3dof;

boat::Observation heading_course(double heading_deg, double course_deg) {
  boat::Observation o;
  o.heading_rad = core::wrap_2pi(deg2rad(heading_deg));
  o.course_rad = core::wrap_2pi(deg2rad(course_deg));
  return o;
}

// ---------------------------------------------------------------------------------------------
// Which angle is steered: Theta of eq 10

// Theta = phi while cos(theta - phi) >= cos(eps_theta), theta otherwise. Tested 0.1 deg either
// side of eps_theta (the boundary itself is a rounding question, not the law's), across north,
// and for the two ends of eps_theta's range.
TEST(RudderCourse, SteersTheCourseOnlyWhileItAgreesWithTheHeading) {
  const RudderCourseParams p;  // eps_theta = pi/8 = 22.5 deg
  EXPECT_NEAR(p.eps_theta_rad, kPi / 8, 1e-9);
  EXPECT_NEAR(p.rudder_max_rad, kPi / 4, 1e-9);
  struct Case {
    double heading_deg, course_deg;
    bool course;
  };
  const Case cases[] = {{10, 10, true},    {10, 32.4, true},   {10, 32.6, false}, {10, -12.4, true},
                        {10, -12.6, false}, {359, 15, true},    {5, 340, false},   {350, 10, true},
                        {180, 200, true},   {180, 150, false},  {0, 180, false},   {90, 270, false}};
  for (const auto& c : cases) {
    const auto o = heading_course(c.heading_deg, c.course_deg);
    EXPECT_EQ(steered_angle(o, p), c.course ? o.course_rad : o.heading_rad)
        << "heading " << c.heading_deg << ", course " << c.course_deg;
  }
  RudderCourseParams zero = p, right = p;
  zero.eps_theta_rad = 0.0;  // the heading always, unless course and heading agree exactly
  EXPECT_EQ(steered_angle(heading_course(10, 10.1), zero), deg2rad(10));
  EXPECT_EQ(steered_angle(heading_course(10, 10), zero), deg2rad(10));
  right.eps_theta_rad = kPi / 2;  // the course whenever it is within 90 deg of the heading
  EXPECT_EQ(steered_angle(heading_course(10, 99.9), right), deg2rad(99.9));
  EXPECT_EQ(steered_angle(heading_course(10, 100.1), right), deg2rad(10));
}

// Eq 10 steers the course: a boat drifting 15 deg to starboard whose course is on theta_bar gets
// no rudder, though its heading is 15 deg off; past eps_theta (22.5 deg) it steers the heading
// again: 30 deg to port of theta_bar, delta_r,max sin(-30 deg) = -pi/8.
TEST(RudderCourse, ACourseOnTargetNeedsNoRudderWhileTheDriftIsWithinEpsTheta) {
  const RudderCourseParams p;
  EXPECT_EQ(rudder_for_course(heading_course(0, 15), deg2rad(15), p), 0.0);
  EXPECT_NEAR(rudder_for_course(heading_course(0, 30), deg2rad(30), p), -kPi / 8, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// The law: eqs 10-11

// Within 90 deg of theta_bar: delta_r,max sin(Theta - theta_bar) (eq 10); beyond: full rudder
// toward theta_bar (eq 11). Hand values with delta_r,max = pi/4 (heading = course, so Theta is the
// heading): 30 deg off gives pi/8, 45 deg pi/(4 sqrt 2), 90 deg and beyond the limit itself.
TEST(RudderCourse, SinLawWithin90DegreesSaturatedBeyondAtHandValues) {
  const RudderCourseParams p;
  for (double heading_deg : {0.0, 137.0, 291.0}) {
    const auto o = heading_course(heading_deg, heading_deg);
    auto rudder = [&](double e_deg) { return rudder_for_course(o, deg2rad(heading_deg - e_deg), p); };
    EXPECT_NEAR(rudder(0.0), 0.0, 1e-12);
    EXPECT_NEAR(rudder(30.0), kPi / 8, 1e-12);
    EXPECT_NEAR(rudder(-30.0), -kPi / 8, 1e-12);
    EXPECT_NEAR(rudder(45.0), kPi / (4 * std::sqrt(2.0)), 1e-12);
    EXPECT_NEAR(rudder(90.0), kPi / 4, 1e-12);
    EXPECT_EQ(rudder(120.0), kPi / 4);   // eq 11: saturated, although sin(120 deg) < 1
    EXPECT_EQ(rudder(-150.0), -kPi / 4);
    EXPECT_EQ(rudder(179.0), kPi / 4);
  }
}

// The law's shape on a 0.5 deg grid of errors: odd in the error, rising to the limit at 90 deg and
// holding it beyond, with no jump at 90 deg where eq 10 hands over to eq 11.
TEST(RudderCourse, SinLawIsOddMonotoneToTheLimitAndContinuousAt90Degrees) {
  const RudderCourseParams p;
  for (double heading_deg : {0.0, 137.0, 291.0}) {
    const auto o = heading_course(heading_deg, heading_deg);
    auto rudder = [&](double e_deg) { return rudder_for_course(o, deg2rad(heading_deg - e_deg), p); };
    double previous = 0.0;
    for (double e_deg = 0.25; e_deg < 180.0; e_deg += 0.5) {
      const double dr = rudder(e_deg);
      EXPECT_NEAR(rudder(-e_deg), -dr, 1e-12) << heading_deg << " " << e_deg;
      EXPECT_GE(dr, previous) << heading_deg << " " << e_deg;
      EXPECT_LE(dr, p.rudder_max_rad);
      if (e_deg > 90.0) {
        EXPECT_EQ(dr, p.rudder_max_rad) << heading_deg << " " << e_deg;
      }
      previous = dr;
    }
  }
  // 1e-9 covers sin(90 deg +- 1e-7)
  const auto o = heading_course(0, 0);
  EXPECT_NEAR(rudder_for_course(o, deg2rad(-89.99999), p), p.rudder_max_rad, 1e-9);
  EXPECT_NEAR(rudder_for_course(o, deg2rad(-90.00001), p), p.rudder_max_rad, 1e-9);
}

// Positive rudder (which turns the boat to port) when the steered angle is to starboard of
// theta_bar, negative when to port, also across north and for the course as the steered angle.
TEST(RudderCourse, PositiveRudderWhenSteeringToStarboardOfTheTarget) {
  const RudderCourseParams p;
  EXPECT_GT(rudder_for_course(heading_course(20, 20), deg2rad(0), p), 0.0);
  EXPECT_LT(rudder_for_course(heading_course(20, 20), deg2rad(40), p), 0.0);
  EXPECT_GT(rudder_for_course(heading_course(10, 10), deg2rad(350), p), 0.0);   // across north
  EXPECT_LT(rudder_for_course(heading_course(350, 350), deg2rad(10), p), 0.0);
  EXPECT_EQ(rudder_for_course(heading_course(20, 20), deg2rad(-150), p), p.rudder_max_rad);  // 170 deg off
  EXPECT_EQ(rudder_for_course(heading_course(20, 20), deg2rad(190), p), -p.rudder_max_rad);
  EXPECT_GT(rudder_for_course(heading_course(0, 12), deg2rad(5), p), 0.0);  // course 12 > 5
}

// |delta_r| <= delta_r,max for any heading, course, target and limit.
TEST(RudderCourse, NeverExceedsRudderMax) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ang(-10.0, 10.0), lim(0.01, kPi / 2), eps(0.0, kPi / 2);
  for (int i = 0; i < 20000; ++i) {
    RudderCourseParams p;
    p.rudder_max_rad = lim(rng);
    p.eps_theta_rad = eps(rng);
    boat::Observation o;
    o.heading_rad = ang(rng);
    o.course_rad = ang(rng);
    EXPECT_LE(std::abs(rudder_for_course(o, ang(rng), p)), p.rudder_max_rad);
  }
}

// ---------------------------------------------------------------------------------------------
// Closed loop on the 3-DOF boat

// The rudder law alone, with a fixed sheet, on paper 2's boat on a beam reach in 10 m/s: it
// brings the boat from north onto theta_bar = 60 deg and holds it there. A proportional law
// leaves a small steady offset either way (the rudder must balance the sail's yaw moment of eq 6;
// measured 0.23 deg); on top of it, steering the heading (eps_theta = 0) leaves the COURSE off
// by the whole drift angle (about 1.5 deg here), which steering the course (eps_theta = pi/8)
// removes. So: course-steered course error under 0.5 deg (twice the offset), heading-steered
// over 1 deg, and the heading-steered course error plus the common offset is the drift angle to
// 0.05 deg (the two runs settle at slightly different speeds, hence slightly different drifts).
struct Steer {
  double theta_bar;
  RudderCourseParams p;
  boat::Command update(const boat::Observation& o, double) {
    return {rudder_for_course(o, theta_bar, p), deg2rad(50.0)};
  }
};

double settled_course_error(double eps_theta, double* drift_deg, double from_deg = 330.0) {
  const m3::Model m(io::load_boat_preset("viel2018", "melin3dof").get<m3::Params>());
  env::ScriptedWindParams w;
  w.speed_mean = 10.0;
  w.from_mean_rad = deg2rad(from_deg);  // 90 deg off theta_bar: a beam reach on starboard tack
  const env::Environment env(w, {}, 120.0, {2.0}, 1);
  Steer ctl{deg2rad(60.0), {}};
  ctl.p.eps_theta_rad = eps_theta;
  sim::RunSettings s;
  s.duration_s = 120.0;
  s.dt_s = s.control_dt_s = 0.01;
  s.record_dt_s = 0.1;
  const auto r = sim::simulate(m, m3::State{0, 0, 0, 0.5, 0, 0}, ctl, env, s);
  EXPECT_FALSE(r.failed);
  const auto& o = r.final_observation;
  EXPECT_GT(o.surge_mps, 0.5);  // sailing, not stalled
  *drift_deg = core::rad2deg(core::wrap_pi(o.course_rad - o.heading_rad));
  return core::rad2deg(std::abs(core::wrap_pi(o.course_rad - deg2rad(60.0))));
}

TEST(RudderCourse, ClosedLoopPutsTheCourseOnTarget) {
  double drift_course = 0, drift_heading = 0;
  const double by_course = settled_course_error(kPi / 8, &drift_course);
  const double by_heading = settled_course_error(0.0, &drift_heading);
  RecordProperty("course_error_course_steered_deg", std::to_string(by_course));
  RecordProperty("course_error_heading_steered_deg", std::to_string(by_heading));
  RecordProperty("drift_deg", std::to_string(drift_heading));
  EXPECT_LT(by_course, 0.5);
  EXPECT_GT(by_heading, 1.0);
  EXPECT_NEAR(by_heading + by_course, std::abs(drift_heading), 0.05);
}

}  // namespace
}  // namespace leeway
