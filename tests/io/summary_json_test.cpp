// summary.json: the scenario echoed, status (and failure), final state in degrees, metrics.

#include "leeway/io/summary_json.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "support/temp_dir.hpp"

namespace leeway::io {
namespace {

using leeway::testing::TempDir;

using core::rad2deg;
using nlohmann::ordered_json;

constexpr const char* kScenario =
    "[run]\n"
    "duration_s = 6.0\n"
    "seed = 9\n"
    "metrics_from_s = 2.0\n"
    "[initial]\n"
    "surge_mps = 2.0\n"
    "[wind]\n"
    "speed_10m_mps = 5.0\n"
    "from_deg = 310.0\n"
    "[controller]\n"
    "type = \"pd_heading\"\n"
    "heading_deg = 0.0\n"
    "sail_deg = 20.0\n";

struct SummaryCase {
  sim::Scenario scenario;
  sim::ScenarioResult result;
  sim::RunMetrics metrics;
  ordered_json json;
};

SummaryCase run_case(const std::vector<std::string>& overrides = {"wind.gusts=false"}) {
  SummaryCase r;
  r.scenario = parse_scenario(kScenario, "summary_case.toml", overrides);
  r.result = sim::run_scenario(r.scenario);
  r.metrics = sim::compute_metrics(r.result.recording, r.scenario.metrics_from_s);
  r.json = summary_json(r.scenario, r.result, r.metrics);
  return r;
}

// ---------------------------------------------------------------------------------------------

TEST(SummaryJson, EchoesTheScenario) {
  const SummaryCase r = run_case();
  const ordered_json& s = r.json.at("scenario");
  EXPECT_EQ(s.at("name"), "summary_case");
  EXPECT_EQ(s.at("source"), "summary_case.toml");
  EXPECT_EQ(s.at("boat_preset"), "wille2017");
  EXPECT_EQ(s.at("seed"), 9);
  EXPECT_DOUBLE_EQ(s.at("duration_s").get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(s.at("dt_s").get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(s.at("control_dt_s").get<double>(), 0.1);
  EXPECT_EQ(s.at("text"), kScenario);
  ASSERT_TRUE(s.at("overrides").is_array());
  EXPECT_EQ(s.at("overrides"), ordered_json::array({"wind.gusts=false"}));
  EXPECT_EQ(r.json.at("leeway_version"), LEEWAY_EXPECTED_VERSION);
}

TEST(SummaryJson, OverridesAreEchoedInOrder) {
  const SummaryCase r = run_case({"wind.gusts=false", "run.seed=4", "controller.kp=2"});
  EXPECT_EQ(r.json.at("scenario").at("overrides"),
            ordered_json::array({"wind.gusts=false", "run.seed=4", "controller.kp=2"}));
  EXPECT_EQ(r.json.at("scenario").at("seed"), 4);
  // the text echo is the file as written, without the overrides
  EXPECT_EQ(r.json.at("scenario").at("text"), kScenario);
}

TEST(SummaryJson, StatusOkWithoutFailureEntry) {
  const SummaryCase r = run_case();
  ASSERT_FALSE(r.result.failed);
  EXPECT_EQ(r.json.at("status"), "ok");
  EXPECT_FALSE(r.json.contains("failure"));
}

TEST(SummaryJson, FinalStateInDegrees) {
  const SummaryCase r = run_case();
  const boat::Observation& o = r.result.final_observation;
  const ordered_json& f = r.json.at("final");
  EXPECT_DOUBLE_EQ(f.at("t_s").get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(f.at("north_m").get<double>(), o.north_m);
  EXPECT_DOUBLE_EQ(f.at("east_m").get<double>(), o.east_m);
  EXPECT_DOUBLE_EQ(f.at("heading_deg").get<double>(), rad2deg(o.heading_rad));
  EXPECT_DOUBLE_EQ(f.at("course_deg").get<double>(), rad2deg(o.course_rad));
  EXPECT_DOUBLE_EQ(f.at("roll_deg").get<double>(), rad2deg(o.roll_rad));
  EXPECT_DOUBLE_EQ(f.at("sail_deg").get<double>(), rad2deg(o.sail_rad));
  EXPECT_DOUBLE_EQ(f.at("speed_over_ground_mps").get<double>(), o.speed_over_ground_mps);
  EXPECT_DOUBLE_EQ(f.at("true_wind_from_deg").get<double>(), rad2deg(o.true_wind_from_rad));
  // no gusts, no direction noise: the wind is exactly from 310 deg, whatever the boat does
  EXPECT_NEAR(f.at("true_wind_from_deg").get<double>(), 310.0, 1e-9);
  // the boat has moved north
  EXPECT_GT(f.at("north_m").get<double>(), 5.0);
}

TEST(SummaryJson, ObservationJsonConvertsEveryAngle) {
  boat::Observation o;
  o.t_s = 1.5;
  o.heading_rad = core::kPi;
  o.course_rad = core::kPi / 2;
  o.roll_rad = -core::kPi / 18;
  o.roll_rate_rps = core::kPi / 180;
  o.yaw_rate_rps = -core::kPi / 90;
  o.rudder_rad = core::kPi / 36;
  o.sail_rad = -core::kPi / 6;
  o.apparent_wind_angle_rad = -core::kPi / 4;
  o.true_wind_from_rad = 3 * core::kPi / 2;
  o.speed_over_ground_mps = 1.25;
  o.apparent_wind_speed_mps = 7.0;
  const ordered_json j = observation_json(o);
  EXPECT_DOUBLE_EQ(j.at("t_s").get<double>(), 1.5);
  EXPECT_NEAR(j.at("heading_deg").get<double>(), 180.0, 1e-12);
  EXPECT_NEAR(j.at("course_deg").get<double>(), 90.0, 1e-12);
  EXPECT_NEAR(j.at("roll_deg").get<double>(), -10.0, 1e-12);
  EXPECT_NEAR(j.at("roll_rate_dps").get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j.at("yaw_rate_dps").get<double>(), -2.0, 1e-12);
  EXPECT_NEAR(j.at("rudder_deg").get<double>(), 5.0, 1e-12);
  EXPECT_NEAR(j.at("sail_deg").get<double>(), -30.0, 1e-12);
  EXPECT_NEAR(j.at("apparent_wind_angle_deg").get<double>(), -45.0, 1e-12);
  EXPECT_NEAR(j.at("true_wind_from_deg").get<double>(), 270.0, 1e-12);
  EXPECT_DOUBLE_EQ(j.at("speed_over_ground_mps").get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j.at("apparent_wind_speed_mps").get<double>(), 7.0);
}

TEST(SummaryJson, MetricsAreTheRunsMetrics) {
  const SummaryCase r = run_case();
  const ordered_json& m = r.json.at("metrics");
  EXPECT_DOUBLE_EQ(m.at("from_s").get<double>(), 2.0);
  EXPECT_EQ(m.at("samples"), 41);  // rows at t = 2.0, 2.1, ..., 6.0
  EXPECT_DOUBLE_EQ(m.at("mean_speed_over_ground_mps").get<double>(), r.metrics.mean_speed_over_ground_mps);
  EXPECT_DOUBLE_EQ(m.at("mean_speed_through_water_mps").get<double>(), r.metrics.mean_speed_through_water_mps);
  EXPECT_DOUBLE_EQ(m.at("mean_heel_leeward_deg").get<double>(), r.metrics.mean_heel_leeward_deg);
  EXPECT_DOUBLE_EQ(m.at("max_heel_deg").get<double>(), r.metrics.max_heel_deg);
  EXPECT_DOUBLE_EQ(m.at("mean_drift_leeward_deg").get<double>(), r.metrics.mean_drift_leeward_deg);
  EXPECT_DOUBLE_EQ(m.at("mean_abs_rudder_deg").get<double>(), r.metrics.mean_abs_rudder_deg);
  EXPECT_DOUBLE_EQ(m.at("mean_true_wind_angle_deg").get<double>(), r.metrics.mean_true_wind_angle_deg);
  EXPECT_DOUBLE_EQ(m.at("distance_north_m").get<double>(), r.metrics.distance_north_m);
  EXPECT_DOUBLE_EQ(m.at("path_length_m").get<double>(), r.metrics.path_length_m);

  // independently: the mean speed over ground of the rows from 2 s on
  double sum = 0.0;
  int n = 0;
  for (const auto& row : r.result.recording.rows)
    if (row.obs.t_s >= 2.0 - 1e-9) {
      sum += row.obs.speed_over_ground_mps;
      ++n;
    }
  ASSERT_EQ(n, 41);
  EXPECT_NEAR(m.at("mean_speed_over_ground_mps").get<double>(), sum / n, 1e-12);
  // the boat sails: it moves, and the wind from port heels it to starboard (leeward, positive)
  EXPECT_GT(m.at("mean_speed_over_ground_mps").get<double>(), 0.5);
  EXPECT_GT(m.at("mean_heel_leeward_deg").get<double>(), 0.0);
  EXPECT_GT(m.at("mean_drift_leeward_deg").get<double>(), 0.0);
}

TEST(SummaryJson, MetricsJsonCarriesEveryField) {
  sim::RunMetrics m;
  m.from_s = 1;
  m.samples = 2;
  m.mean_speed_over_ground_mps = 3;
  m.mean_heel_leeward_deg = 4;
  m.mean_drift_leeward_deg = 5;
  m.max_heel_deg = 6;
  const ordered_json j = metrics_json(m);
  EXPECT_EQ(j.at("from_s"), 1.0);
  EXPECT_EQ(j.at("samples"), 2);
  EXPECT_EQ(j.at("mean_speed_over_ground_mps"), 3.0);
  EXPECT_EQ(j.at("mean_heel_leeward_deg"), 4.0);
  EXPECT_EQ(j.at("mean_drift_leeward_deg"), 5.0);
  EXPECT_EQ(j.at("max_heel_deg"), 6.0);
  for (const char* k : {"distance_north_m", "distance_east_m", "path_length_m",
                        "mean_speed_through_water_mps", "mean_abs_rudder_deg",
                        "mean_true_wind_angle_deg"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(SummaryJson, FailedRunSaysWhenAndWhy) {
  const SummaryCase ok = run_case();
  sim::ScenarioResult bad = ok.result;
  bad.failed = true;
  bad.failure_time_s = 3.25;
  bad.failure = "capsized: roll 81.0 deg exceeds the limit of 80.0 deg";
  const ordered_json j = summary_json(ok.scenario, bad, ok.metrics);
  EXPECT_EQ(j.at("status"), "failed");
  ASSERT_TRUE(j.contains("failure"));
  EXPECT_DOUBLE_EQ(j.at("failure").at("t_s").get<double>(), 3.25);
  EXPECT_EQ(j.at("failure").at("why"), bad.failure);
  EXPECT_TRUE(j.contains("final"));
  EXPECT_TRUE(j.contains("metrics"));
}

TEST(SummaryJson, RealCapsizeIsReportedAsFailed) {
  const SummaryCase r = run_case({"wind.speed_10m_mps=40", "controller.sail_deg=0"});
  ASSERT_TRUE(r.result.failed);
  EXPECT_EQ(r.json.at("status"), "failed");
  EXPECT_NE(r.json.at("failure").at("why").get<std::string>().find("capsized"), std::string::npos);
  const double t_fail = r.json.at("failure").at("t_s").get<double>();
  EXPECT_GT(t_fail, 0.0);
  EXPECT_LT(t_fail, 6.0);
  EXPECT_LE(r.json.at("final").at("t_s").get<double>(), t_fail);
}

TEST(SummaryJson, KeysInAStableOrder) {
  const SummaryCase r = run_case();
  std::vector<std::string> keys;
  for (const auto& [k, v] : r.json.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"leeway_version", "scenario", "status", "final", "metrics"}));
}

TEST(SummaryJson, WriteJsonRoundTrips) {
  TempDir dir;
  const std::string path = (dir.path() / "summary.json").string();
  const SummaryCase r = run_case();
  write_json(path, r.json);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_EQ(text, r.json.dump(2) + "\n");
  EXPECT_EQ(ordered_json::parse(text), r.json);
  EXPECT_NE(text.find("\n  \"scenario\": {"), std::string::npos);  // 2-space indentation
}

TEST(SummaryJson, WriteJsonToUnwritablePathThrowsOutputError) {
  TempDir dir;
  const std::string path = (dir.path() / "missing" / "summary.json").string();
  try {
    write_json(path, ordered_json{{"a", 1}});
    FAIL() << "expected core::OutputError";
  } catch (const core::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(SummaryJson, SameScenarioSameBytes) {
  EXPECT_EQ(run_case().json.dump(2), run_case().json.dump(2));
  // with gusts the seed matters
  const std::string a = run_case({"run.seed=1"}).json.dump(2);
  const std::string b = run_case({"run.seed=2"}).json.dump(2);
  EXPECT_NE(run_case({"run.seed=1"}).json.at("final"), run_case({"run.seed=2"}).json.at("final"));
  EXPECT_EQ(a, run_case({"run.seed=1"}).json.dump(2));
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace leeway::io
