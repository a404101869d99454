// Scenario loading: values and defaults, error messages (source, line, key, value, range),
// --set overrides, boat parameter overrides, files and built-in scenarios.

#include "leeway/io/scenario_loader.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/course_control.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/control/position_keeping.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "support/input_error.hpp"
#include "support/temp_dir.hpp"

namespace leeway::io {
namespace {

using leeway::testing::Contains;
using leeway::testing::input_error;
using leeway::testing::TempDir;

using core::deg2rad;

// A valid scenario with only the two required tables. Line numbers matter to the tests below:
//   1 [wind]   2 speed_10m_mps   3 from_deg   4 (blank)   5 [controller]   6 type   7 sail_deg
constexpr const char* kMinimal =
    "[wind]\n"
    "speed_10m_mps = 6.0\n"
    "from_deg = 90.0\n"
    "\n"
    "[controller]\n"
    "type = \"open_loop\"\n"
    "sail_deg = 30.0\n";

std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return input_error([&] { parse_scenario(text, "test.toml", overrides); });
}

const env::NorsokWindParams& norsok(const sim::Scenario& sc) {
  return std::get<env::NorsokWindParams>(sc.wind);
}
const boat::wille4dof::Params& wille(const sim::Scenario& sc) {
  return sc.boat.get<boat::wille4dof::Params>();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---------------------------------------------------------------------------------------------
// A valid scenario: values, unit conversion, defaults.

TEST(ScenarioLoader, MinimalScenarioLoadsGivenValuesInRadians) {
  const sim::Scenario sc = parse_scenario(kMinimal, "dir/inline.toml");
  EXPECT_EQ(sc.source, "dir/inline.toml");
  EXPECT_EQ(sc.name, "inline");
  EXPECT_EQ(sc.text, kMinimal);
  EXPECT_TRUE(sc.overrides.empty());

  ASSERT_TRUE(std::holds_alternative<env::NorsokWindParams>(sc.wind));
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 6.0);
  EXPECT_DOUBLE_EQ(norsok(sc).from_rad, core::kPi / 2);

  ASSERT_TRUE(sc.controller.holds<control::OpenLoopParams>());
  const auto& ctl = sc.controller.get<control::OpenLoopParams>();
  EXPECT_DOUBLE_EQ(ctl.sail_rad, deg2rad(30.0));
  EXPECT_DOUBLE_EQ(ctl.rudder_rad, 0.0);  // default
}

TEST(ScenarioLoader, MinimalScenarioGetsDocumentedDefaults) {
  const sim::Scenario sc = parse_scenario(kMinimal, "inline.toml");
  // [run]
  EXPECT_DOUBLE_EQ(sc.run.duration_s, 200.0);
  EXPECT_DOUBLE_EQ(sc.run.dt_s, 0.01);
  EXPECT_DOUBLE_EQ(sc.run.control_dt_s, 0.1);
  EXPECT_DOUBLE_EQ(sc.run.record_dt_s, 0.1);
  EXPECT_EQ(sc.seed, 1u);
  EXPECT_DOUBLE_EQ(sc.metrics_from_s, 0.0);
  // [wind] optional keys
  EXPECT_TRUE(norsok(sc).gusts);
  EXPECT_EQ(norsok(sc).gust_frequencies, 1000);
  EXPECT_DOUBLE_EQ(norsok(sc).gust_f_max_hz, 0.4);
  EXPECT_DOUBLE_EQ(norsok(sc).direction_noise, 0.0);
  EXPECT_DOUBLE_EQ(norsok(sc).direction_limit_rad, deg2rad(5.0));
  // [boat]: the wille2017 preset, degrees converted
  EXPECT_EQ(sc.boat_preset, "wille2017");
  EXPECT_DOUBLE_EQ(wille(sc).m, 1600.0);
  EXPECT_DOUBLE_EQ(wille(sc).I_xx, 6.8e3);
  EXPECT_DOUBLE_EQ(wille(sc).sigma_sat, deg2rad(35.0));
  EXPECT_DOUBLE_EQ(wille(sc).lambda_sat, deg2rad(110.0));
  EXPECT_DOUBLE_EQ(wille(sc).capsize_roll, deg2rad(80.0));
  EXPECT_EQ(wille(sc).sail_table, "data/foils/sail_xiao_jouffroy.csv");
  // [initial] and [current]: at rest at the origin, no current
  EXPECT_DOUBLE_EQ(sc.initial.north_m, 0.0);
  EXPECT_DOUBLE_EQ(sc.initial.heading_rad, 0.0);
  EXPECT_DOUBLE_EQ(sc.initial.surge_mps, 0.0);
  EXPECT_DOUBLE_EQ(sc.current.speed_mps, 0.0);
}

TEST(ScenarioLoader, AllTablesReadWithDegreesConverted) {
  const std::string text =
      "[run]\nduration_s = 30\ndt_s = 0.02\ncontrol_dt_s = 0.2\nrecord_dt_s = 0.5\nseed = 42\n"
      "metrics_from_s = 10\n"
      "[initial]\nnorth_m = 5\neast_m = -3\nheading_deg = 180\nroll_deg = 10\nsurge_mps = 2\n"
      "yaw_rate_dps = 3\nsail_deg = -20\n"
      "[current]\nspeed_mps = 0.5\ntoward_deg = 270\n"
      "[wind]\nspeed_10m_mps = 7\nfrom_deg = -45\ngusts = false\ngust_frequencies = 50\n"
      "direction_noise_deg_per_sqrt_s = 1\ndirection_limit_deg = 10\n"
      "[controller]\ntype = \"pd_heading\"\nheading_deg = 45\nkp = 2\nkd_s = 4\nsail_deg = 25\n";
  const sim::Scenario sc = parse_scenario(text, "all.toml");
  EXPECT_DOUBLE_EQ(sc.run.duration_s, 30.0);
  EXPECT_DOUBLE_EQ(sc.run.dt_s, 0.02);
  EXPECT_DOUBLE_EQ(sc.run.control_dt_s, 0.2);
  EXPECT_DOUBLE_EQ(sc.run.record_dt_s, 0.5);
  EXPECT_EQ(sc.seed, 42u);
  EXPECT_DOUBLE_EQ(sc.metrics_from_s, 10.0);
  EXPECT_DOUBLE_EQ(sc.initial.north_m, 5.0);
  EXPECT_DOUBLE_EQ(sc.initial.east_m, -3.0);
  EXPECT_DOUBLE_EQ(sc.initial.heading_rad, core::kPi);
  EXPECT_DOUBLE_EQ(sc.initial.roll_rad, deg2rad(10.0));
  EXPECT_DOUBLE_EQ(sc.initial.surge_mps, 2.0);
  EXPECT_DOUBLE_EQ(sc.initial.yaw_rate_rps, deg2rad(3.0));
  EXPECT_DOUBLE_EQ(sc.initial.sail_rad, deg2rad(-20.0));
  EXPECT_DOUBLE_EQ(sc.current.speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(sc.current.toward_rad, deg2rad(270.0));
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 7.0);
  EXPECT_DOUBLE_EQ(norsok(sc).from_rad, deg2rad(-45.0));
  EXPECT_FALSE(norsok(sc).gusts);
  EXPECT_EQ(norsok(sc).gust_frequencies, 50);
  EXPECT_DOUBLE_EQ(norsok(sc).direction_noise, deg2rad(1.0));
  EXPECT_DOUBLE_EQ(norsok(sc).direction_limit_rad, deg2rad(10.0));
  ASSERT_TRUE(sc.controller.holds<control::PdHeadingParams>());
  const auto& pd = sc.controller.get<control::PdHeadingParams>();
  EXPECT_DOUBLE_EQ(pd.heading_rad, core::kPi / 4);
  EXPECT_DOUBLE_EQ(pd.kp, 2.0);
  EXPECT_DOUBLE_EQ(pd.kd_s, 4.0);
  EXPECT_DOUBLE_EQ(pd.sail_rad, deg2rad(25.0));
}

TEST(ScenarioLoader, ScriptedWindModel) {
  const std::string text =
      "[wind]\nmodel = \"scripted\"\nspeed_mps = 8\nspeed_amplitude_mps = 2\nfrom_deg = 30\n"
      "from_amplitude_deg = 15\nfrom_frequency_hz = 0.05\n"
      "[controller]\ntype = \"open_loop\"\n";
  const sim::Scenario sc = parse_scenario(text, "s.toml");
  ASSERT_TRUE(std::holds_alternative<env::ScriptedWindParams>(sc.wind));
  const auto& w = std::get<env::ScriptedWindParams>(sc.wind);
  EXPECT_DOUBLE_EQ(w.speed_mean, 8.0);
  EXPECT_DOUBLE_EQ(w.speed_amplitude, 2.0);
  EXPECT_DOUBLE_EQ(w.speed_frequency_hz, 1.0);  // default
  EXPECT_DOUBLE_EQ(w.from_mean_rad, deg2rad(30.0));
  EXPECT_DOUBLE_EQ(w.from_amplitude_rad, deg2rad(15.0));
  EXPECT_DOUBLE_EQ(w.from_frequency_hz, 0.05);
}

TEST(ScenarioLoader, ScriptedWindAmplitudeAboveMeanIsRejected) {
  const std::string msg = parse_error(
      "[wind]\nmodel = \"scripted\"\nspeed_mps = 3\nspeed_amplitude_mps = 4\nfrom_deg = 30\n"
      "[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:4:"));
  EXPECT_TRUE(Contains(msg, "wind.speed_amplitude_mps"));
}

// A scripted sine faster than half the step rate cannot be integrated (at 100 Hz and dt 0.01 s
// every sample falls on a zero of the sine): refused with the file, line, key, value and range;
// at the bound, or with no amplitude, accepted.
TEST(ScenarioLoader, ScriptedWindFasterThanTheStepIsRejected) {
  const auto scenario = [](const char* dt, const char* key, const char* amplitude_key, const char* f) {
    return std::string("[run]\ndt_s = ") + dt + "\ncontrol_dt_s = 0.1\n[wind]\nmodel = \"scripted\"\nspeed_mps = 8\n" +
           "from_deg = 30\n" + amplitude_key + " = 2\n" + key + " = " + f + "\n[controller]\ntype = \"open_loop\"\n";
  };
  const std::string msg = parse_error(scenario("0.01", "speed_frequency_hz", "speed_amplitude_mps", "100"));
  EXPECT_TRUE(Contains(msg, "test.toml:9:")) << msg;
  EXPECT_TRUE(Contains(msg, "wind.speed_frequency_hz = 100 Hz")) << msg;
  EXPECT_TRUE(Contains(msg, "run.dt_s = 0.01 s")) << msg;
  EXPECT_TRUE(Contains(msg, "allowed 0 to 50 Hz")) << msg;
  EXPECT_TRUE(Contains(parse_error(scenario("0.05", "from_frequency_hz", "from_amplitude_deg", "10.5")),
                       "wind.from_frequency_hz = 10.5 Hz"));
  EXPECT_NO_THROW(parse_scenario(scenario("0.01", "speed_frequency_hz", "speed_amplitude_mps", "50"), "s.toml"));
  EXPECT_NO_THROW(parse_scenario(scenario("0.01", "speed_frequency_hz", "from_amplitude_deg", "100"), "s.toml"));
}

// Position keeping's sail actuator: a sheet on paper 2's boat, a boom on paper 1's, unless the
// scenario says otherwise; a value outside the two, or a sheet on paper 1's boat (which has
// none), is named with its file, line and the allowed values.
const char* kKeeping3dof =
    "[boat]\nmodel = \"melin3dof\"\npreset = \"viel2018\"\n"
    "[wind]\nmodel = \"scripted\"\nspeed_mps = 10\nfrom_deg = 270\n"
    "[controller]\ntype = \"position_keeping\"\n";
const char* kKeeping4dof =
    "[wind]\nspeed_10m_mps = 5\nfrom_deg = 270\n"
    "[controller]\ntype = \"position_keeping\"\nturning_radius_m = 6.45\nd_T_m = 13\nd_M_m = 26\n";

TEST(ScenarioLoader, PositionKeepingSailActuatorDefaultsFromTheBoat) {
  const auto actuator = [](const sim::Scenario& sc) {
    return sc.controller.get<control::PositionKeepingParams>().sail_actuator;
  };
  EXPECT_EQ(actuator(parse_scenario(kKeeping3dof, "test.toml")), control::SailActuator::kSheet);
  EXPECT_EQ(actuator(parse_scenario(kKeeping4dof, "test.toml")), control::SailActuator::kBoom);
  EXPECT_EQ(actuator(parse_scenario(kKeeping3dof, "test.toml", {"controller.sail_actuator=boom"})),
            control::SailActuator::kBoom);
  const std::string bad =
      parse_error(std::string(kKeeping3dof) + "sail_actuator = \"winch\"\n");
  EXPECT_TRUE(Contains(bad, "test.toml:10:"));
  EXPECT_TRUE(Contains(bad, "controller.sail_actuator"));
  EXPECT_TRUE(Contains(bad, "winch"));
  EXPECT_TRUE(Contains(bad, "\"sheet\", \"boom\""));
  const std::string no_sheet =
      parse_error(std::string(kKeeping4dof) + "sail_actuator = \"sheet\"\n");
  EXPECT_TRUE(Contains(no_sheet, "test.toml:9:"));
  EXPECT_TRUE(Contains(no_sheet, "wille4dof"));
  EXPECT_TRUE(Contains(no_sheet, "boom"));
}

// 1000 midpoint gust lines over (0, 0.4] Hz change sign after 2500 s: a longer run gets more
// lines by default (ceil(duration x f_max)), and too few given explicitly is an error that says
// how many are needed.
TEST(ScenarioLoader, GustLinesCoverTheRun) {
  EXPECT_EQ(norsok(parse_scenario(kMinimal, "test.toml")).gust_frequencies, 1000);
  EXPECT_EQ(norsok(parse_scenario(kMinimal, "test.toml", {"run.duration_s=3600"})).gust_frequencies, 1440);
  EXPECT_EQ(norsok(parse_scenario(kMinimal, "test.toml", {"run.duration_s=3600", "wind.gust_f_max_hz=0.2"}))
                .gust_frequencies,
            1000);
  const std::string msg = parse_error(
      "[run]\nduration_s = 3600\n[wind]\nspeed_10m_mps = 6\nfrom_deg = 90\ngust_frequencies = 1200\n"
      "[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:6:"));
  EXPECT_TRUE(Contains(msg, "wind.gust_frequencies = 1200"));
  EXPECT_TRUE(Contains(msg, "3000 s"));
  EXPECT_TRUE(Contains(msg, "at least 1440"));
  // Without gusts the number of lines does not matter.
  EXPECT_NO_THROW(parse_scenario(kMinimal, "test.toml",
                                 {"run.duration_s=3600", "wind.gusts=false", "wind.gust_frequencies=10"}));
}

// ---------------------------------------------------------------------------------------------
// Unknown keys.

TEST(ScenarioLoader, UnknownTopLevelKeyNamesSourceLineAndKey) {
  const std::string msg = parse_error(std::string("colour = \"red\"\n") + kMinimal);
  EXPECT_TRUE(Contains(msg, "test.toml:1:"));
  EXPECT_TRUE(Contains(msg, "unknown key 'colour'"));
  // and says which keys are known there
  EXPECT_TRUE(Contains(msg, "wind"));
  EXPECT_TRUE(Contains(msg, "controller"));
}

TEST(ScenarioLoader, UnknownTopLevelTableIsRejected) {
  const std::string msg = parse_error(std::string(kMinimal) + "\n[sensors]\nnoise = 1\n");
  EXPECT_TRUE(Contains(msg, "test.toml:9:"));
  EXPECT_TRUE(Contains(msg, "'sensors'"));
}

TEST(ScenarioLoader, UnknownKeyInWindNamesSourceLineAndDottedKey) {
  const std::string msg =
      parse_error("[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\ngustiness = 3\n"
                  "[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:4:"));
  EXPECT_TRUE(Contains(msg, "wind.gustiness"));
  EXPECT_TRUE(Contains(msg, "from_deg"));  // lists the known keys
}

TEST(ScenarioLoader, KeyOfTheOtherWindModelIsUnknown) {
  // speed_mps belongs to the scripted model, not to norsok
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\nspeed_mps = 3\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:4:"));
  EXPECT_TRUE(Contains(msg, "wind.speed_mps"));
}

TEST(ScenarioLoader, UnknownKeyInControllerNamesLineAndKey) {
  // kp belongs to pd_heading, not open_loop
  const std::string msg = parse_error(std::string(kMinimal) + "kp = 1.0\n");
  EXPECT_TRUE(Contains(msg, "test.toml:8:"));
  EXPECT_TRUE(Contains(msg, "controller.kp"));
}

TEST(ScenarioLoader, UnknownKeyInBoatNamesSourceLineAndDottedKey) {
  const std::string text = std::string(kMinimal) + "\n[boat]\npreset = \"wille2017\"\nmass = 1700\n";
  const std::string msg = parse_error(text);
  EXPECT_TRUE(Contains(msg, "unknown key"));
  EXPECT_TRUE(Contains(msg, "boat.mass"));
  EXPECT_TRUE(Contains(msg, "test.toml:11:"));
}

// ---------------------------------------------------------------------------------------------
// Wrong types and ranges.

TEST(ScenarioLoader, StringWhereNumberExpectedNamesLineKeyAndValue) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = \"fast\"\nfrom_deg = 90.0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:2:"));
  EXPECT_TRUE(Contains(msg, "wind.speed_10m_mps"));
  EXPECT_TRUE(Contains(msg, "\"fast\""));
  EXPECT_TRUE(Contains(msg, "must be a number"));
}

TEST(ScenarioLoader, OtherWrongTypesAreNamed) {
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6\nfrom_deg = 90\ngusts = \"yes\"\n"
                          "[controller]\ntype = \"open_loop\"\n"), "test.toml:4:"));
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6\nfrom_deg = 90\ngust_frequencies = 2.5\n"
                          "[controller]\ntype = \"open_loop\"\n"), "wind.gust_frequencies = 2.5 must be an integer"));
  EXPECT_TRUE(Contains(parse_error("wind = 3\n[controller]\ntype = \"open_loop\"\n"), "wind = 3 must be a table"));
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6\nfrom_deg = 90\n[controller]\ntype = 1\n"), "test.toml:5:"));
}

TEST(ScenarioLoader, OutOfRangeValueNamesLineKeyValueAndRange) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = 55.0\nfrom_deg = 90.0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:2:"));
  EXPECT_TRUE(Contains(msg, "wind.speed_10m_mps"));
  EXPECT_TRUE(Contains(msg, "55"));
  EXPECT_TRUE(Contains(msg, "[0, 40]"));
}

TEST(ScenarioLoader, OutOfRangeAngleAndIntegerNameTheirRanges) {
  const std::string angle = parse_error(
      "[wind]\nspeed_10m_mps = 5\nfrom_deg = 400\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(angle, "test.toml:3:"));
  EXPECT_TRUE(Contains(angle, "wind.from_deg = 400"));
  EXPECT_TRUE(Contains(angle, "[-360, 360] deg"));

  const std::string integer = parse_error(
      "[run]\nseed = -4\n[wind]\nspeed_10m_mps = 5\nfrom_deg = 0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(integer, "test.toml:2:"));
  EXPECT_TRUE(Contains(integer, "run.seed = -4"));
  EXPECT_TRUE(Contains(integer, "[0, "));
}

TEST(ScenarioLoader, NotAllowedStringListsChoices) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = 5\nfrom_deg = 0\n[controller]\ntype = \"bang_bang\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:5:"));
  EXPECT_TRUE(Contains(msg, "controller.type"));
  EXPECT_TRUE(Contains(msg, "bang_bang"));
  EXPECT_TRUE(Contains(msg, "open_loop"));
  EXPECT_TRUE(Contains(msg, "pd_heading"));
}

TEST(ScenarioLoader, MetricsStartBeyondDurationIsRejected) {
  const std::string msg = parse_error(std::string("[run]\nduration_s = 20\nmetrics_from_s = 50\n") + kMinimal);
  EXPECT_TRUE(Contains(msg, "test.toml:3:"));
  EXPECT_TRUE(Contains(msg, "run.metrics_from_s = 50"));
  EXPECT_TRUE(Contains(msg, "[0, 20]"));
}

TEST(ScenarioLoader, NonFiniteNumberIsRejected) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = nan\nfrom_deg = 0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:2:"));
  EXPECT_TRUE(Contains(msg, "wind.speed_10m_mps"));
}

// ---------------------------------------------------------------------------------------------
// Missing pieces.

TEST(ScenarioLoader, MissingWindTableIsReported) {
  const std::string msg = parse_error("[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml"));
  EXPECT_TRUE(Contains(msg, "wind is missing"));
  EXPECT_TRUE(Contains(msg, "[wind]"));
}

TEST(ScenarioLoader, MissingControllerTableIsReported) {
  const std::string msg = parse_error("[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\n");
  EXPECT_TRUE(Contains(msg, "test.toml"));
  EXPECT_TRUE(Contains(msg, "controller is missing"));
  EXPECT_TRUE(Contains(msg, "[controller]"));
}

TEST(ScenarioLoader, MissingRequiredKeysAreReported) {
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6.0\n[controller]\ntype = \"open_loop\"\n"), "wind.from_deg is missing"));
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 1\n[controller]\nsail_deg = 3\n"), "controller.type is missing"));
  EXPECT_TRUE(Contains(parse_error("[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 1\n[controller]\ntype = \"pd_heading\"\n"), "controller.heading_deg is missing"));
}

TEST(ScenarioLoader, UnknownBoatPresetListsKnownOnes) {
  const std::string msg = parse_error(std::string(kMinimal) + "[boat]\npreset = \"titanic\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:9:"));
  EXPECT_TRUE(Contains(msg, "titanic"));
  EXPECT_TRUE(Contains(msg, "known: "));
  EXPECT_TRUE(Contains(msg, "wille2017"));
}

TEST(ScenarioLoader, UnknownBoatModelIsRejected) {
  const std::string msg = parse_error(std::string(kMinimal) + "[boat]\nmodel = \"catamaran\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:9:"));
  EXPECT_TRUE(Contains(msg, "boat.model"));
  EXPECT_TRUE(Contains(msg, "wille4dof"));
}

// ---------------------------------------------------------------------------------------------
// Bytes and syntax.

TEST(ScenarioLoader, NonAsciiByteIsRejectedNamingLineAndColumn) {
  // "from_deg = 90.0 # caf" is 21 characters: the first byte of the e-acute is column 22.
  const std::string text =
      "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0 # caf\xC3\xA9\n[controller]\ntype = \"open_loop\"\n";
  const std::string msg = parse_error(text);
  EXPECT_TRUE(Contains(msg, "test.toml:3:22:"));
  EXPECT_TRUE(Contains(msg, "0xC3"));
  EXPECT_TRUE(Contains(msg, "ASCII"));
}

TEST(ScenarioLoader, ControlByteIsRejectedButTabIsFine) {
  const std::string bad =
      "[wind]\nspeed_10m_mps = 6.0\x01\nfrom_deg = 90.0\n[controller]\ntype = \"open_loop\"\n";
  EXPECT_TRUE(Contains(parse_error(bad), "test.toml:2:20:"));
  const std::string tab =
      "[wind]\nspeed_10m_mps =\t6.0\nfrom_deg = 90.0\r\n[controller]\ntype = \"open_loop\"\n";
  EXPECT_DOUBLE_EQ(norsok(parse_scenario(tab, "tab.toml")).U_m10, 6.0);
}

TEST(ScenarioLoader, SyntaxErrorNamesLine) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = = 90.0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:3:"));
}

TEST(ScenarioLoader, DuplicateKeyIsASyntaxError) {
  const std::string msg = parse_error(
      "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\nfrom_deg = 80.0\n[controller]\ntype = \"open_loop\"\n");
  EXPECT_TRUE(Contains(msg, "test.toml:4:"));
}

// ---------------------------------------------------------------------------------------------
// --set overrides.

TEST(ScenarioLoader, OverrideChangesValueAndIsRecorded) {
  const std::vector<std::string> overrides = {"wind.speed_10m_mps=8.5", "wind.from_deg=180"};
  const sim::Scenario sc = parse_scenario(kMinimal, "test.toml", overrides);
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 8.5);
  EXPECT_DOUBLE_EQ(norsok(sc).from_rad, core::kPi);
  EXPECT_EQ(sc.overrides, overrides);
  EXPECT_EQ(sc.text, kMinimal);  // the echo is the file as written
}

TEST(ScenarioLoader, LaterOverrideWins) {
  const sim::Scenario sc =
      parse_scenario(kMinimal, "test.toml", {"wind.speed_10m_mps=8", "wind.speed_10m_mps=9"});
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 9.0);
}

TEST(ScenarioLoader, OverrideCreatesMissingTables) {
  const sim::Scenario sc = parse_scenario(
      kMinimal, "test.toml",
      {"run.duration_s=20", "run.seed=7", "initial.heading_deg=45", "current.speed_mps=0.25"});
  EXPECT_DOUBLE_EQ(sc.run.duration_s, 20.0);
  EXPECT_EQ(sc.seed, 7u);
  EXPECT_DOUBLE_EQ(sc.initial.heading_rad, core::kPi / 4);
  EXPECT_DOUBLE_EQ(sc.current.speed_mps, 0.25);
}

TEST(ScenarioLoader, OverrideAcceptsBareWordsAsStrings) {
  // Invalid as written (pd_heading needs heading_deg) ...
  const std::string text =
      "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\n[controller]\ntype = \"pd_heading\"\nsail_deg = 25.0\n";
  EXPECT_TRUE(Contains(parse_error(text), "controller.heading_deg is missing"));
  // ... valid once the bare word open_loop replaces the type.
  const sim::Scenario sc = parse_scenario(text, "test.toml", {"controller.type=open_loop"});
  ASSERT_TRUE(sc.controller.holds<control::OpenLoopParams>());
  EXPECT_DOUBLE_EQ(sc.controller.get<control::OpenLoopParams>().sail_rad, deg2rad(25.0));

  // Quoted TOML strings and TOML booleans work too.
  const sim::Scenario sc2 =
      parse_scenario(kMinimal, "test.toml", {"controller.type=\"pd_heading\"", "controller.heading_deg=10",
                                             "wind.gusts=false"});
  ASSERT_TRUE(sc2.controller.holds<control::PdHeadingParams>());
  EXPECT_DOUBLE_EQ(sc2.controller.get<control::PdHeadingParams>().heading_rad, deg2rad(10.0));
  EXPECT_FALSE(norsok(sc2).gusts);
}

TEST(ScenarioLoader, BareWordWhereNumberExpectedIsAWrongType) {
  const std::string msg = parse_error(kMinimal, {"wind.speed_10m_mps=fast"});
  EXPECT_TRUE(Contains(msg, "wind.speed_10m_mps"));
  EXPECT_TRUE(Contains(msg, "\"fast\""));
  EXPECT_TRUE(Contains(msg, "must be a number"));
}

TEST(ScenarioLoader, OutOfRangeOverrideNamesTheSetText) {
  const std::string msg = parse_error(kMinimal, {"wind.from_deg=400"});
  EXPECT_TRUE(Contains(msg, "wind.from_deg = 400"));
  EXPECT_TRUE(Contains(msg, "[-360, 360]"));
  EXPECT_TRUE(Contains(msg, "--set wind.from_deg=400"));
}

// A table an override creates carries the override's text: a key missing from it is named with
// the --set that made it, not "<input>:0:0".
TEST(ScenarioLoader, AKeyMissingFromATableAnOverrideMadeNamesTheOverride) {
  const std::string msg = parse_error(kMinimal, {"mission.task=station_keeping"});
  EXPECT_EQ(msg.rfind("--set mission.task=station_keeping: mission.station is missing", 0), 0u) << msg;
  EXPECT_FALSE(Contains(msg, "<input>")) << msg;
}

// Another model's preset reads as a key missing: the message says whose preset it is and what to
// set, while a mistake of the caller's own keys keeps its own message.
TEST(ScenarioLoader, APresetOfAnotherBoatModelIsNamedAsSuch) {
  const std::string msg = parse_error(kMinimal, {"boat.preset=viel2018"});
  EXPECT_TRUE(Contains(msg, "boat.preset = \"viel2018\" is a preset of boat.model = \"melin3dof\", not of \"wille4dof\"")) << msg;
  const std::string other = parse_error(kMinimal, {"boat.preset=wille2017", "boat.model=melin3dof"});
  EXPECT_TRUE(Contains(other, "is a preset of boat.model = \"wille4dof\", not of \"melin3dof\"")) << other;
  const std::string own = parse_error(kMinimal, {"boat.m=-1"});
  EXPECT_FALSE(Contains(own, "is a preset of")) << own;
  EXPECT_TRUE(Contains(own, "boat.m = -1")) << own;
}

// A check between two run keys names where each was given: the duration from an override and
// the step from the file both (it named the step's line only, so an override that caused it was
// not named).
TEST(ScenarioLoader, ARunCheckBetweenTwoKeysNamesWhereEachWasGiven) {
  const std::string msg = parse_error("[run]\ndt_s = 0.01\n" + std::string(kMinimal), {"run.duration_s=0.005"});
  EXPECT_EQ(msg.rfind("--set run.duration_s=0.005 and test.toml:2:8: run.duration_s = 0.005 s must be a whole multiple", 0),
            0u)
      << msg;
  const std::string dt = parse_error("[run]\nduration_s = 10\n" + std::string(kMinimal), {"run.dt_s=0.03"});
  EXPECT_EQ(dt.rfind("test.toml:2:14 and --set run.dt_s=0.03: run.duration_s = 10 s must be", 0), 0u) << dt;
  // one key alone, one place
  const std::string alone = parse_error(kMinimal, {"run.dt_s=2"});
  EXPECT_EQ(alone.rfind("--set run.dt_s=2: ", 0), 0u) << alone;
}

TEST(ScenarioLoader, UnknownKeyFromOverrideIsRejected) {
  const std::string msg = parse_error(kMinimal, {"wind.gustiness=3"});
  EXPECT_TRUE(Contains(msg, "unknown key 'wind.gustiness'"));
  EXPECT_TRUE(Contains(msg, "--set wind.gustiness=3"));
}

TEST(ScenarioLoader, MalformedOverridesAreRejected) {
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"wind.from_deg"}), "--set wind.from_deg: expected key=value"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"=3"}), "expected key=value"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"wind..from_deg=3"}), "empty part in key"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"wind.from_deg.x=3"}), "'wind.from_deg' is not a table"));
}

TEST(ScenarioLoader, NonAsciiBareWordOverrideIsRejected) {
  const std::string msg = parse_error(kMinimal, {"controller.type=op\xC3\xA9n"});
  EXPECT_TRUE(Contains(msg, "--set controller.type="));
  EXPECT_TRUE(Contains(msg, "0xC3"));
}

TEST(ScenarioLoader, BareWordOverrideWithQuoteThrowsInputError) {
  const std::string msg = parse_error(kMinimal, {"controller.type=it's"});
  EXPECT_TRUE(Contains(msg, "--set controller.type=it's"));
}

// ---------------------------------------------------------------------------------------------
// Run settings.

TEST(ScenarioLoader, ControlPeriodNotAMultipleOfDtIsRejected) {
  const std::string msg =
      parse_error(std::string("[run]\ndt_s = 0.01\ncontrol_dt_s = 0.015\n") + kMinimal);
  EXPECT_TRUE(Contains(msg, "test.toml:"));
  EXPECT_TRUE(Contains(msg, "run.control_dt_s = 0.015"));
  EXPECT_TRUE(Contains(msg, "whole multiple"));
  EXPECT_TRUE(Contains(msg, "run.dt_s = 0.01"));
}

TEST(ScenarioLoader, RecordPeriodNotAMultipleOfDtIsRejected) {
  EXPECT_TRUE(Contains(parse_error(std::string("[run]\ndt_s = 0.02\nrecord_dt_s = 0.05\n") + kMinimal), "run.record_dt_s = 0.05"));
  // a period shorter than dt is no whole multiple either
  EXPECT_TRUE(Contains(parse_error(std::string("[run]\ndt_s = 0.1\ncontrol_dt_s = 0.05\n") + kMinimal), "run.control_dt_s"));
}

TEST(ScenarioLoader, ControlPeriodMultipleOfDtIsAccepted) {
  const sim::Scenario sc =
      parse_scenario(std::string("[run]\ndt_s = 0.005\ncontrol_dt_s = 0.035\n") + kMinimal, "t.toml");
  EXPECT_DOUBLE_EQ(sc.run.control_dt_s, 0.035);
}

TEST(ScenarioLoader, ControlPeriodOverrideIsCheckedToo) {
  const std::string msg = parse_error(kMinimal, {"run.control_dt_s=0.015"});
  EXPECT_TRUE(Contains(msg, "run.control_dt_s = 0.015"));
  EXPECT_TRUE(Contains(msg, "whole multiple"));
}

// ---------------------------------------------------------------------------------------------
// Boat parameters in [boat].

TEST(ScenarioLoader, BoatParameterInScenarioOverridesPreset) {
  const sim::Scenario sc = parse_scenario(
      std::string(kMinimal) + "[boat]\npreset = \"wille2017\"\nm = 1700\nsigma_sat_deg = 30\n", "t.toml");
  EXPECT_DOUBLE_EQ(wille(sc).m, 1700.0);
  EXPECT_DOUBLE_EQ(wille(sc).sigma_sat, deg2rad(30.0));
  EXPECT_DOUBLE_EQ(wille(sc).I_xx, 6.8e3);  // the rest of the preset is kept
}

TEST(ScenarioLoader, BoatParameterOverrideFromSet) {
  const sim::Scenario sc = parse_scenario(kMinimal, "t.toml", {"boat.m=1750", "boat.capsize_roll_deg=45"});
  EXPECT_DOUBLE_EQ(wille(sc).m, 1750.0);
  EXPECT_DOUBLE_EQ(wille(sc).capsize_roll, deg2rad(45.0));
}

TEST(ScenarioLoader, BoatDataFileMustBeBuiltIn) {
  const std::string msg = parse_error(std::string(kMinimal) + "[boat]\nsail_table = \"/tmp/sail.csv\"\n");
  EXPECT_TRUE(Contains(msg, "boat.sail_table"));
  EXPECT_TRUE(Contains(msg, "/tmp/sail.csv"));
}

TEST(ScenarioLoader, OutOfRangeBoatParameterIsRejectedNamingTheFileLine) {
  const std::string text = std::string(kMinimal) + "[boat]\npreset = \"wille2017\"\nm = -1\n";
  const std::string msg = parse_error(text);
  EXPECT_TRUE(Contains(msg, "boat.m = -1"));
  EXPECT_TRUE(Contains(msg, "[1, 100000000] kg"));
  EXPECT_TRUE(Contains(msg, "test.toml:10:"));
}

TEST(ScenarioLoader, WrongTypeBoatParameterIsRejected) {
  const std::string msg = parse_error(std::string(kMinimal) + "[boat]\nm = \"heavy\"\n");
  EXPECT_TRUE(Contains(msg, "boat.m"));
  EXPECT_TRUE(Contains(msg, "\"heavy\""));
  EXPECT_TRUE(Contains(msg, "must be a number"));
}

// ---------------------------------------------------------------------------------------------
// Files and built-in scenarios.

TEST(ScenarioLoader, LoadScenarioFromFile) {
  TempDir dir;
  const std::string path = dir.write("my_run.toml", kMinimal);
  const sim::Scenario sc = load_scenario(path, {"run.seed=3"});
  EXPECT_EQ(sc.source, path);
  EXPECT_EQ(sc.name, "my_run");
  EXPECT_EQ(sc.text, kMinimal);
  EXPECT_EQ(sc.seed, 3u);
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 6.0);
}

TEST(ScenarioLoader, ErrorsInFileNameThePath) {
  TempDir dir;
  const std::string path =
      dir.write("bad.toml", "[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\ncolour = 1\n[controller]\ntype = \"open_loop\"\n");
  const std::string msg = input_error([&] { load_scenario(path); });
  EXPECT_TRUE(Contains(msg, path + ":4:"));
  EXPECT_TRUE(Contains(msg, "wind.colour"));
}

TEST(ScenarioLoader, BuiltInScenarioByName) {
  const sim::Scenario sc = load_scenario("close_hauled_pd");
  EXPECT_EQ(sc.name, "close_hauled_pd");
  EXPECT_TRUE(Contains(sc.source, "close_hauled_pd"));
  EXPECT_DOUBLE_EQ(sc.run.duration_s, 200.0);
  EXPECT_DOUBLE_EQ(sc.metrics_from_s, 100.0);
  EXPECT_EQ(sc.seed, 1u);
  EXPECT_DOUBLE_EQ(sc.initial.surge_mps, 2.5);
  EXPECT_DOUBLE_EQ(norsok(sc).U_m10, 5.0);
  EXPECT_DOUBLE_EQ(norsok(sc).from_rad, deg2rad(310.0));
  EXPECT_DOUBLE_EQ(norsok(sc).direction_noise, deg2rad(0.5));
  ASSERT_TRUE(sc.controller.holds<control::PdHeadingParams>());
  const auto& pd = sc.controller.get<control::PdHeadingParams>();
  EXPECT_DOUBLE_EQ(pd.kp, 1.0);
  EXPECT_DOUBLE_EQ(pd.kd_s, 3.0);
  EXPECT_DOUBLE_EQ(pd.sail_rad, deg2rad(3.0));
}

TEST(ScenarioLoader, BuiltInMatchesTheFileInScenarios) {
  const std::string path = std::string(LEEWAY_SOURCE_DIR) + "/scenarios/close_hauled_pd.toml";
  const sim::Scenario from_file = load_scenario(path);
  const sim::Scenario built_in = load_scenario("close_hauled_pd");
  EXPECT_EQ(built_in.text, read_file(path));
  EXPECT_EQ(from_file.text, built_in.text);
  EXPECT_EQ(from_file.name, built_in.name);
}

TEST(ScenarioLoader, BuiltInWithOverride) {
  const sim::Scenario sc =
      load_scenario("close_hauled_pd", {"run.duration_s=20", "run.metrics_from_s=10"});
  EXPECT_DOUBLE_EQ(sc.run.duration_s, 20.0);
  EXPECT_DOUBLE_EQ(sc.metrics_from_s, 10.0);
  // Built-in errors name the built-in source and line (metrics_from_s = 100 is on line 12).
  const std::string msg = input_error([] { load_scenario("close_hauled_pd", {"run.duration_s=20"}); });
  EXPECT_TRUE(Contains(msg, "close_hauled_pd:12:"));
  EXPECT_TRUE(Contains(msg, "run.metrics_from_s = 100"));
  EXPECT_TRUE(Contains(msg, "[0, 20]"));
}

TEST(ScenarioLoader, UnknownNameListsBuiltIns) {
  const std::string msg = input_error([] { load_scenario("no_such_scenario"); });
  EXPECT_TRUE(Contains(msg, "no_such_scenario"));
  EXPECT_TRUE(Contains(msg, "close_hauled_pd"));
  // a path with '/' is never taken as a built-in name
  EXPECT_TRUE(Contains(input_error([] { load_scenario("nowhere/close_hauled_pd"); }), "no such file"));
}

TEST(ScenarioLoader, BuiltinScenariosListsCloseHauled) {
  const std::vector<std::string> names = builtin_scenarios();
  EXPECT_NE(std::find(names.begin(), names.end(), "close_hauled_pd"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), kDefaultScenario), names.end());
  for (const auto& n : names) {
    EXPECT_EQ(n.find('/'), std::string::npos) << n;
    EXPECT_FALSE(n.ends_with(".toml")) << n;
  }
}

TEST(ScenarioLoader, EveryBuiltInLoads) {
  for (const auto& n : builtin_scenarios()) EXPECT_NO_THROW(load_scenario(n)) << n;
}

}  // namespace
}  // namespace leeway::io
