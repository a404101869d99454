// Tests for leeway/env/wind.hpp: the NORSOK wind of paper 1 and the scripted wind of paper 2.

#include "leeway/env/wind.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/env/wind_profile.hpp"

namespace {

using leeway::core::deg2rad;
using leeway::core::kPi;
using leeway::core::Vec2;
using leeway::core::wrap_pi;
using leeway::env::mean_wind_speed;
using leeway::env::NorsokWindParams;
using leeway::env::ScriptedWindParams;
using leeway::env::Wind;

// Wind speeds are O(10) m/s: 1e-12 is rounding of cos, sin and log only.
constexpr double kTol = 1e-12;

// Direction the vector points toward, clockwise from north.
double toward(const Vec2& v) { return std::atan2(v.y(), v.x()); }

NorsokWindParams steady(double U, double from_deg) {
  NorsokWindParams p;
  p.U_m10 = U;
  p.from_rad = deg2rad(from_deg);
  p.gusts = false;
  p.direction_noise = 0.0;
  return p;
}

TEST(Wind, SteadyNorsokFrom310BlowsToward130) {
  // Paper 1's run: beta_wm = 130 deg toward, i.e. wind from 310 deg.
  const Wind w(steady(5.0, 310.0), 100.0, {5.2}, 1);
  for (double h : {1.0, 5.2, 10.0, 20.0}) {
    const double U = mean_wind_speed(5.0, h);
    for (double t : {0.0, 13.7, 99.0}) {
      const Vec2 v = w.at(t, h);
      EXPECT_NEAR(v.x(), U * std::cos(deg2rad(130.0)), kTol);  // north component < 0
      EXPECT_NEAR(v.y(), U * std::sin(deg2rad(130.0)), kTol);  // east component > 0
      EXPECT_NEAR(v.norm(), U, kTol);
    }
    EXPECT_NEAR(w.mean_speed(h), U, kTol);
    EXPECT_EQ(w.gust(10.0, h), 0.0);
  }
  // At 10 m the length is U_m10 itself.
  EXPECT_NEAR(w.at(0.0, 10.0).norm(), 5.0, kTol);
}

TEST(Wind, FromNorthBlowsSouth) {
  const Wind w(steady(8.0, 0.0), 10.0, {10.0}, 1);
  const Vec2 v = w.at(1.0, 10.0);
  EXPECT_NEAR(v.x(), -8.0, kTol);
  EXPECT_NEAR(v.y(), 0.0, kTol);
  // From west (270 deg) blows toward east.
  const Vec2 e = Wind(steady(8.0, 270.0), 10.0, {10.0}, 1).at(1.0, 10.0);
  EXPECT_NEAR(e.x(), 0.0, kTol);
  EXPECT_NEAR(e.y(), 8.0, kTol);
}

TEST(Wind, GustsAddToSpeedAlongTheMeanDirection) {
  // Eq 41: U = U_m + U_g, direction unchanged without direction noise.
  NorsokWindParams p = steady(5.0, 310.0);
  p.gusts = true;
  const Wind w(p, 200.0, {2.0, 5.2}, 17);
  double max_gust = 0.0;
  for (double t = 0.0; t < 200.0; t += 0.9) {
    for (double h : {2.0, 3.0, 5.2}) {
      const Vec2 v = w.at(t, h);
      const double speed = w.mean_speed(h) + w.gust(t, h);
      EXPECT_NEAR(v.x(), speed * std::cos(deg2rad(130.0)), kTol);
      EXPECT_NEAR(v.y(), speed * std::sin(deg2rad(130.0)), kTol);
      max_gust = std::max(max_gust, std::abs(w.gust(t, h)));
    }
  }
  EXPECT_GT(max_gust, 0.3);  // gusts are really there (sigma ~ 0.4 m/s at these heights)
  // Same seed, same wind; other seed, other gusts.
  const Wind w2(p, 200.0, {2.0, 5.2}, 17), w3(p, 200.0, {2.0, 5.2}, 18);
  EXPECT_EQ(w.at(57.3, 5.2), w2.at(57.3, 5.2));
  EXPECT_NE(w.gust(57.3, 5.2), w3.gust(57.3, 5.2));
}

TEST(Wind, DirectionNoiseStaysWithinLimitAndLeavesSpeed) {
  NorsokWindParams p = steady(6.0, 310.0);
  p.direction_noise = 0.5;  // strong: saturates quickly
  const Wind w(p, 300.0, {5.2}, 4);
  double max_dev = 0.0;
  for (double t = 0.0; t < 300.0; t += 0.31) {
    const Vec2 v = w.at(t, 5.2);
    EXPECT_NEAR(v.norm(), mean_wind_speed(6.0, 5.2), kTol);
    const double dev = wrap_pi(toward(v) - deg2rad(130.0));
    EXPECT_LE(std::abs(dev), p.direction_limit_rad + 1e-12);
    max_dev = std::max(max_dev, std::abs(dev));
  }
  EXPECT_NEAR(p.direction_limit_rad, deg2rad(5.0), 1e-10);
  EXPECT_GT(max_dev, 0.9 * p.direction_limit_rad);  // the direction does wander
}

TEST(Wind, GustAndDirectionStreamsAreIndependent) {
  // Turning on the direction noise must not change the gusts drawn from the same seed.
  NorsokWindParams a = steady(5.0, 310.0);
  a.gusts = true;
  NorsokWindParams b = a;
  b.direction_noise = 0.05;
  const Wind wa(a, 100.0, {5.2}, 99), wb(b, 100.0, {5.2}, 99);
  for (double t = 0.0; t < 100.0; t += 3.3) EXPECT_EQ(wa.gust(t, 5.2), wb.gust(t, 5.2));
}

TEST(Wind, WanderingDirectionIsTheSameWhateverWasAskedBefore) {
  // at() keeps the last direction's cosine and sine: two winds that wander differently, asked
  // alternately at the same times (as RK4's stages do), must each give what they give alone.
  NorsokWindParams p = steady(6.0, 310.0);
  p.direction_noise = 0.2;
  const Wind a(p, 50.0, {5.2}, 1), b(p, 50.0, {5.2}, 2);
  std::vector<Vec2> alone_a, alone_b;
  for (double t = 0.0; t < 50.0; t += 0.25) alone_a.push_back(a.at(t, 5.2));
  for (double t = 0.0; t < 50.0; t += 0.25) alone_b.push_back(b.at(t, 5.2));
  std::size_t i = 0;
  bool differ = false;
  for (double t = 0.0; t < 50.0; t += 0.25, ++i) {
    const Vec2 va = a.at(t, 5.2), vb = b.at(t, 5.2), va2 = a.at(t, 5.2);
    EXPECT_EQ(va.x(), alone_a[i].x());
    EXPECT_EQ(va.y(), alone_a[i].y());
    EXPECT_EQ(vb.x(), alone_b[i].x());
    EXPECT_EQ(vb.y(), alone_b[i].y());
    EXPECT_EQ(va2.x(), alone_a[i].x());
    differ = differ || va.x() != vb.x();
  }
  EXPECT_TRUE(differ);  // the two seeds do wander apart
}

TEST(Wind, GustsNeedHeights) {
  NorsokWindParams p = steady(5.0, 0.0);
  p.gusts = true;
  EXPECT_THROW(Wind(p, 10.0, {}, 1), leeway::core::InputError);
}

TEST(Wind, ScriptedReproducesSinusoids) {
  // Paper 2, section 5.1: a_tw = 5 sin(2 pi t) + 10, and a direction swinging likewise.
  ScriptedWindParams s;
  s.speed_mean = 10.0;
  s.speed_amplitude = 5.0;
  s.speed_frequency_hz = 1.0;
  s.from_mean_rad = deg2rad(30.0);
  s.from_amplitude_rad = deg2rad(20.0);
  s.from_frequency_hz = 0.1;
  const Wind w(s, 100.0, {}, 1);
  for (double t = 0.0; t < 20.0; t += 0.0537) {
    const double speed = 10.0 + 5.0 * std::sin(2.0 * kPi * t);
    const double from = deg2rad(30.0) + deg2rad(20.0) * std::sin(2.0 * kPi * 0.1 * t);
    for (double h : {0.5, 3.0, 30.0}) {  // uniform in height
      const Vec2 v = w.at(t, h);
      EXPECT_NEAR(v.x(), speed * std::cos(from + kPi), kTol) << t;
      EXPECT_NEAR(v.y(), speed * std::sin(from + kPi), kTol) << t;
    }
  }
  // Quarter period: the gust peak 15 m/s, blowing toward 30 + 180 deg (+ the swing at 0.25 s).
  EXPECT_NEAR(w.at(0.25, 2.0).norm(), 15.0, kTol);
  EXPECT_NEAR(w.at(0.75, 2.0).norm(), 5.0, kTol);
  // At t = 2.5 s the direction swing is at its peak: from 50 deg, toward 230 deg = -130 deg.
  EXPECT_NEAR(toward(w.at(2.5, 2.0)), deg2rad(-130.0), 1e-12);
  EXPECT_EQ(w.mean_speed(2.0), 10.0);
  EXPECT_EQ(w.gust(1.0, 2.0), 0.0);
}

TEST(Wind, ScriptedConstant) {
  ScriptedWindParams s;
  s.speed_mean = 7.0;
  s.from_mean_rad = deg2rad(90.0);  // from east, blowing west
  const Wind w(s, 10.0, {}, 3);
  for (double t = 0.0; t < 10.0; t += 0.5) {
    EXPECT_NEAR(w.at(t, 1.0).x(), 0.0, kTol);
    EXPECT_NEAR(w.at(t, 1.0).y(), -7.0, kTol);
  }
}

TEST(Wind, MeanProfileNearTheSurface) {
  // Wind::at evaluates eq 40 itself: it must agree with mean_wind_speed() at every height,
  // including at and below z0 (zero wind) and at or below the sea surface (h <= 0).
  const Wind w(steady(5.0, 310.0), 10.0, {5.2}, 1);
  for (double h : {-1.0, 0.0, 1e-4, leeway::env::roughness_length(), 0.0039185, 0.004, 0.01, 0.5,
                   2.0, 5.2, 10.0, 50.0}) {
    EXPECT_NEAR(w.at(0.0, h).norm(), mean_wind_speed(5.0, h), kTol) << h;
    EXPECT_NEAR(w.mean_speed(h), mean_wind_speed(5.0, h), kTol) << h;
  }
  EXPECT_EQ(w.at(0.0, 0.0).norm(), 0.0);
  EXPECT_EQ(w.at(0.0, -1.0).norm(), 0.0);
}

}  // namespace
