// The helm from outside: which command lines are taken and which refused, what command each
// step gets, and the watchdog.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/live/helm.hpp"
#include "leeway/live/nmea.hpp"

namespace {

using namespace leeway::live;
using leeway::core::deg2rad;
using leeway::core::rad2deg;

bool refused(const std::string& log) { return log.find("refused") != std::string::npos; }

LiveSettings settings() {
  LiveSettings s;
  s.watchdog_s = 5.0;
  return s;
}

leeway::boat::Observation obs_wind_from_starboard() {
  leeway::boat::Observation o;
  o.apparent_wind_angle_rad = deg2rad(60.0);
  return o;
}

TEST(Helm, ScenarioControllerUntilTheFirstCommand) {
  Helm h(settings());
  std::string log;
  EXPECT_FALSE(h.command(obs_wind_from_starboard(), 100.0, 0.1, log));  // no watchdog before any command
  EXPECT_TRUE(log.empty());
  EXPECT_EQ(h.mode(), Helm::Mode::kScenario);
}

TEST(Helm, JsonRudderAndSail) {
  Helm h(settings());
  const leeway::boat::Command in_force{deg2rad(2.0), deg2rad(25.0)};
  const std::string log = h.take("udp x", R"({"rudder_deg": -5.5, "sail_deg": 30})", 1.0, in_force);
  EXPECT_FALSE(refused(log)) << log;
  std::string w;
  auto c = h.command(obs_wind_from_starboard(), 1.0, 0.1, w);
  ASSERT_TRUE(c);
  EXPECT_NEAR(rad2deg(c->rudder_rad), -5.5, 1e-12);
  EXPECT_NEAR(rad2deg(c->sail_rad), 30.0, 1e-12);
  // One actuator alone keeps the other.
  EXPECT_FALSE(refused(h.take("udp x", R"({"rudder_deg": 3})", 2.0, *c)));
  c = h.command(obs_wind_from_starboard(), 2.0, 0.1, w);
  EXPECT_NEAR(rad2deg(c->rudder_rad), 3.0, 1e-12);
  EXPECT_NEAR(rad2deg(c->sail_rad), 30.0, 1e-12);
  // The first manual command starts from the command in force.
  Helm g(settings());
  g.take("tcp y", R"({"sail_deg": 10})", 0.0, in_force);
  c = g.command(obs_wind_from_starboard(), 0.0, 0.1, w);
  EXPECT_NEAR(rad2deg(c->rudder_rad), 2.0, 1e-12);
  EXPECT_EQ(h.accepted(), 2);
}

TEST(Helm, RefusesMalformedOutOfRangeAndNonFinite) {
  Helm h(settings());
  const leeway::boat::Command zero{};
  for (const char* bad : {R"({"rudder_deg": 36})", R"({"rudder_deg": -90})", R"({"sail_deg": 91})",
                          R"({"rudder_deg": NaN})", R"({"rudder_deg": 1e999})", R"({"rudder_deg": "5"})",
                          R"({"rudder": 5})", R"({})", R"([1, 2])", R"({"rudder_deg": 5)", "hello", "",
                          R"({"heading_deg": 361})", R"({"heading_deg": 10, "rudder_deg": 1})",
                          "$GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,011,M*3D"}) {
    const std::string log = h.take("udp x", bad, 0.0, zero);
    EXPECT_TRUE(refused(log)) << bad << " -> " << log;
  }
  EXPECT_EQ(h.accepted(), 0);
  EXPECT_EQ(h.refused(), 15);
  EXPECT_EQ(h.mode(), Helm::Mode::kScenario);  // nothing refused changed the helm
}

TEST(Helm, HeadingHoldFromJsonAndApb) {
  Helm h(settings());
  std::string w;
  EXPECT_FALSE(refused(h.take("udp", R"({"heading_deg": 90})", 0.0, {})));
  EXPECT_EQ(h.mode(), Helm::Mode::kHeading);
  EXPECT_NEAR(rad2deg(h.heading_setpoint_rad()), 90.0, 1e-12);
  // Heading 0 with the setpoint 90 to starboard: the PD turns to starboard, rudder negative.
  auto o = obs_wind_from_starboard();
  auto c = h.command(o, 0.0, 0.1, w);
  ASSERT_TRUE(c);
  EXPECT_LT(c->rudder_rad, 0.0);
  EXPECT_GE(c->rudder_rad, -settings().max_rudder_rad);  // clamped to the allowed range
  EXPECT_GT(c->sail_rad, 0.0);  // boom to port, leeward of a starboard wind
  EXPECT_FALSE(refused(h.take("tcp", frame("GPAPB,A,A,0.10,R,N,V,V,011,M,DEST,011,M,270,T"), 1.0, {})));
  EXPECT_NEAR(rad2deg(h.heading_setpoint_rad()), 270.0, 1e-9);
}

TEST(Helm, RmbAndXteSteerBackToTheLine) {
  LiveSettings s = settings();
  s.lookahead_m = 100.0;
  Helm h(s);
  // XTE alone has nothing to correct.
  EXPECT_TRUE(refused(h.take("tcp", frame("GPXTE,A,A,0.05,R,N"), 0.0, {})));
  // 0.05 nm = 92.6 m off, steer left: the bearing 052.5 minus atan(92.6 / 100) = 42.8 deg.
  const std::string rmb = frame("GPRMB,A,0.05,L,003,004,4917.24,N,12309.57,W,001.3,052.5,000.5,V");
  EXPECT_FALSE(refused(h.take("tcp", rmb, 0.0, {})));
  EXPECT_NEAR(rad2deg(h.heading_setpoint_rad()), 52.5 - rad2deg(std::atan(0.05 * 1852.0 / 100.0)), 1e-9);
  // XTE then corrects the last bearing: 0.01 nm to the right.
  EXPECT_FALSE(refused(h.take("tcp", frame("GPXTE,A,A,0.01,R,N"), 1.0, {})));
  EXPECT_NEAR(rad2deg(h.heading_setpoint_rad()), 52.5 + rad2deg(std::atan(18.52 / 100.0)), 1e-9);
  // Far off the line the correction stops at 45 deg.
  EXPECT_FALSE(refused(h.take("tcp", frame("GPXTE,A,A,5.0,R,N"), 2.0, {})));
  EXPECT_NEAR(rad2deg(h.heading_setpoint_rad()), 97.5, 1e-9);
}

TEST(Helm, WatchdogHoldsTheLastCommand) {
  Helm h(settings());
  h.take("udp", R"({"rudder_deg": 4, "sail_deg": 20})", 10.0, {});
  std::string log;
  EXPECT_TRUE(h.command(obs_wind_from_starboard(), 15.0, 0.1, log));
  EXPECT_TRUE(log.empty());  // 5 s is not more than 5 s
  const auto c = h.command(obs_wind_from_starboard(), 15.1, 0.1, log);
  EXPECT_NE(log.find("watchdog"), std::string::npos) << log;
  EXPECT_NEAR(rad2deg(c->rudder_rad), 4.0, 1e-12);  // held
  log.clear();
  h.command(obs_wind_from_starboard(), 30.0, 0.1, log);
  EXPECT_TRUE(log.empty());  // said once, not every step
  EXPECT_EQ(h.watchdog_trips(), 1);
  const std::string again = h.take("udp", R"({"rudder_deg": 1})", 31.0, *c);
  EXPECT_NE(again.find("watchdog cleared"), std::string::npos) << again;
  EXPECT_FALSE(h.watchdog_tripped());
}

TEST(Helm, WatchdogSafeState) {
  LiveSettings s = settings();
  s.watchdog_action = WatchdogAction::kSafe;
  Helm h(s);
  h.take("udp", R"({"rudder_deg": -20, "sail_deg": 5})", 0.0, {});
  std::string log;
  auto o = obs_wind_from_starboard();
  auto c = h.command(o, 6.0, 0.1, log);
  EXPECT_NE(log.find("safe state"), std::string::npos) << log;
  EXPECT_EQ(c->rudder_rad, 0.0);
  EXPECT_NEAR(rad2deg(c->sail_rad), 80.0, 1e-12);  // let out to leeward: port, the wind being from starboard
  o.apparent_wind_angle_rad = deg2rad(-60.0);
  c = h.command(o, 6.1, 0.1, log);
  EXPECT_NEAR(rad2deg(c->sail_rad), -80.0, 1e-12);
}

}  // namespace
