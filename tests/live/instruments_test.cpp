// The instruments: delays of whole control periods, noise with the asked spread and the same
// draws for the same seed; and the [geo] / [live] sections as the loader reads them.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/live/instruments.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace leeway::live;
using leeway::core::deg2rad;
using leeway::core::rad2deg;

leeway::boat::Observation at(double t) {
  leeway::boat::Observation o;
  o.t_s = t;
  o.north_m = 10.0 * t;
  o.heading_rad = deg2rad(t);  // one degree a second
  o.roll_rad = deg2rad(0.1 * t);
  return o;
}

TEST(Instruments, DelaysAreWholeControlPeriods) {
  LiveSettings s;
  s.compass.delay_s = 0.5;
  leeway::geo::GeoSettings g;
  g.start_epoch_s = 1000.0;
  Instruments in(s, g, 7, 0.1);
  const Readings* r = nullptr;
  for (int k = 0; k <= 30; ++k) r = &in.update(at(0.1 * k));
  EXPECT_NEAR(rad2deg(r->heading_rad), 2.5, 1e-9);  // 3.0 s less 0.5 s
  EXPECT_NEAR(rad2deg(r->heel_rad), 0.3, 1e-9);     // no delay
  EXPECT_NEAR(r->utc_epoch_s, 1003.0, 1e-9);
  // The first steps, before the delay has passed, read the first state.
  Instruments fresh(s, g, 7, 0.1);
  EXPECT_NEAR(rad2deg(fresh.update(at(0.0)).heading_rad), 0.0, 1e-12);
  EXPECT_NEAR(rad2deg(fresh.update(at(0.1)).heading_rad), 0.0, 1e-12);
}

TEST(Instruments, GpsDelayStampsTheFixWithItsOwnTime) {
  LiveSettings s;
  s.gps.delay_s = 1.0;
  Instruments in(s, {}, 7, 0.1);
  const Readings* r = nullptr;
  for (int k = 0; k <= 50; ++k) r = &in.update(at(0.1 * k));
  EXPECT_NEAR(r->utc_epoch_s, 4.0, 1e-9);
  EXPECT_NEAR(in.frame().to_local(r->lat_deg, r->lon_deg).north_m, 40.0, 1e-6);
}

TEST(Instruments, NoiseHasItsSpreadAndFollowsTheSeed) {
  LiveSettings s;
  s.compass.noise = deg2rad(2.0);
  Instruments a(s, {}, 11, 0.1), b(s, {}, 11, 0.1), c(s, {}, 12, 0.1);
  const int n = 4000;
  double sum = 0.0, sq = 0.0;
  bool differs = false;
  for (int k = 0; k < n; ++k) {
    const auto o = at(0.0);
    const double ha = a.update(o).heading_rad, hb = b.update(o).heading_rad, hc = c.update(o).heading_rad;
    EXPECT_EQ(ha, hb);
    differs = differs || ha != hc;
    sum += rad2deg(ha);
    sq += rad2deg(ha) * rad2deg(ha);
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 2.0 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 2.0, 0.1);                         // ~9 standard errors of the spread
}

const char* kScenario = R"(
[run]
duration_s = 10.0
control_dt_s = 0.1
[wind]
speed_10m_mps = 5.0
from_deg = 310.0
gusts = false
[controller]
type = "open_loop"
[geo]
origin_lat_deg = -41.29
origin_lon_deg = 174.78
start_utc = "2026-12-31T23:59:30Z"
[live]
speed = 0
tcp_port = 0
watchdog_action = "safe"
[live.rates]
gga_hz = 10
dpt_hz = 0
[live.instruments]
gps_noise_m = 1.5
gps_delay_s = 0.3
)";

TEST(LiveSettings, ReadThroughTheLoader) {
  leeway::testing::TempDir dir;
  const std::string path = dir.write("s.toml", kScenario);
  leeway::geo::GeoSettings g;
  LiveSettings s;
  const std::vector<leeway::io::SectionReader> sections = {
      {"geo", [&](leeway::core::ParamReader& r, const leeway::sim::Scenario&) { g = leeway::geo::read_geo_settings(r); }},
      {"live", [&](leeway::core::ParamReader& r, const leeway::sim::Scenario& sc) {
         s = read_live_settings(r, sc.run.control_dt_s);
       }}};
  leeway::io::load_scenario(path, {}, sections);
  EXPECT_DOUBLE_EQ(g.origin_lat_deg, -41.29);
  EXPECT_DOUBLE_EQ(g.start_epoch_s, 1798761570.0);  // date -u -d 2026-12-31T23:59:30Z +%s
  EXPECT_EQ(s.speed, 0.0);
  EXPECT_EQ(s.tcp_port, 0);
  EXPECT_EQ(s.watchdog_action, WatchdogAction::kSafe);
  EXPECT_EQ(s.rate_hz[static_cast<std::size_t>(Sentence::kGga)], 10.0);
  EXPECT_EQ(s.rate_hz[static_cast<std::size_t>(Sentence::kDpt)], 0.0);
  EXPECT_EQ(s.rate_hz[static_cast<std::size_t>(Sentence::kHdt)], 5.0);  // the default
  EXPECT_DOUBLE_EQ(s.gps.noise, 1.5);
  EXPECT_DOUBLE_EQ(s.gps.delay_s, 0.3);
  // The plain loader takes the same file, [geo] and [live] unread.
  EXPECT_NO_THROW(leeway::io::load_scenario(path));
  // Errors name the file, line, key, value and range.
  try {
    leeway::io::load_scenario(path, {"live.rates.gga_hz=11"}, sections);
    FAIL();
  } catch (const leeway::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("live.rates.gga_hz = 11 is outside"), std::string::npos) << e.what();
  }
  try {
    leeway::io::load_scenario(path, {"geo.origin_lat_deg=89"}, sections);
    FAIL();
  } catch (const leeway::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[-85, 85]"), std::string::npos) << e.what();
  }
}

}  // namespace
