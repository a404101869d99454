// The [mission] section: each task's geometry, points in degrees through [geo], --set overrides,
// and for every rule an input that breaks it, with a message naming file, line, key, value and
// what is allowed.

#include "leeway/io/mission_loader.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/angles.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "support/input_error.hpp"

namespace leeway::io {
namespace {

using leeway::testing::Contains;
using leeway::testing::input_error;
using mission::Leg;
using mission::Side;
using mission::Task;

// A valid scenario without a mission: 7 lines, so a mission appended starts on line 8.
constexpr const char* kMinimal =
    "[wind]\n"
    "speed_10m_mps = 6.0\n"
    "from_deg = 90.0\n"
    "\n"
    "[controller]\n"
    "type = \"open_loop\"\n"
    "sail_deg = 30.0\n";

mission::Mission parse(const std::string& mission_text, const std::vector<std::string>& overrides = {}) {
  return parse_scenario(kMinimal + mission_text, "test.toml", overrides).mission;
}

// The message of loading kMinimal + `mission_text`, checked to hold every one of `parts`.
void expect_error(const std::string& mission_text, std::initializer_list<std::string> parts,
                  const std::vector<std::string>& overrides = {}) {
  const std::string msg = input_error([&] { parse(mission_text, overrides); });
  for (const auto& p : parts) EXPECT_TRUE(Contains(msg, p));
}

// A route of one waypoint: a base for the error cases (line 8 [mission], 9 task, 10 header,
// 11 kind, 12 at).
constexpr const char* kRoute =
    "[mission]\n"
    "task = \"route\"\n"
    "[[mission.legs]]\n"
    "kind = \"waypoint\"\n"
    "at = { north_m = 100, east_m = 50 }\n";

constexpr const char* kLine = "[[mission.legs]]\nkind = \"line\"\nfrom = { north_m = 0, east_m = -40 }\nto = { north_m = 0, east_m = 40 }\n";
constexpr const char* kMark = "[[mission.legs]]\nkind = \"mark\"\nat = { north_m = 300, east_m = 0 }\nround = \"port\"\n";

// ---------------------------------------------------------------------------------------------
// Each task's geometry.

TEST(MissionLoader, NoMissionSectionIsTaskNone) {
  const mission::Mission m = parse("");
  EXPECT_EQ(m.task, Task::kNone);
  EXPECT_TRUE(m.legs.empty());
}

TEST(MissionLoader, MisspeltSectionNamesMissionAmongTheKnown) {
  const std::string msg = input_error([] { parse_scenario(std::string(kMinimal) + "[misison]\ntask = \"route\"\n", "test.toml"); });
  EXPECT_TRUE(Contains(msg, "test.toml:8:2: unknown key 'misison'"));
  EXPECT_TRUE(Contains(msg, "live, mission, run"));
}

TEST(MissionLoader, BuiltInScenariosWithoutAMissionHaveTaskNone) {
  int without = 0;
  for (const auto& name : builtin_scenarios()) {
    const sim::Scenario sc = load_scenario(name);
    if (sc.text.find("[mission") != std::string::npos) continue;
    EXPECT_EQ(sc.mission.task, Task::kNone) << name;
    ++without;
  }
  EXPECT_GT(without, 0);
}

TEST(MissionLoader, FleetRaceLegsInTurnWithSidesAndLines) {
  const mission::Mission m = parse(
      "[mission]\n"
      "task = \"fleet_race\"\n"
      "acceptance_radius_m = 5\n"
      "no_go_deg = 40\n"
      "time_limit_s = 600\n"
      "[[mission.legs]]\n"
      "kind = \"line\"\n"
      "from = { north_m = -20, east_m = -40 }\n"
      "to = { north_m = -20, east_m = 40 }\n"
      "[[mission.legs]]\n"
      "kind = \"mark\"\n"
      "at = { north_m = 300, east_m = 0 }\n"
      "round = \"port\"\n"
      "[[mission.legs]]\n"
      "kind = \"mark\"\n"
      "at = { north_m = 150, east_m = 200 }\n"
      "round = \"starboard\"\n"
      "[[mission.legs]]\n"
      "kind = \"waypoint\"\n"
      "at.north_m = 50\n"  // a point as dotted keys, not an inline table
      "at.east_m = 10.5\n"
      "[[mission.legs]]\n"
      "kind = \"line\"\n"
      "from = { north_m = 0, east_m = -40 }\n"
      "to = { north_m = 1, east_m = 40 }\n");
  EXPECT_EQ(m.task, Task::kFleetRace);
  EXPECT_DOUBLE_EQ(m.acceptance_radius_m, 5.0);
  EXPECT_DOUBLE_EQ(m.no_go_deg, 40.0);
  EXPECT_DOUBLE_EQ(m.time_limit_s, 600.0);
  ASSERT_EQ(m.legs.size(), 5u);
  EXPECT_EQ(m.legs[0].kind, Leg::Kind::kLine);
  EXPECT_DOUBLE_EQ(m.legs[0].line.a.north_m, -20.0);
  EXPECT_DOUBLE_EQ(m.legs[0].line.a.east_m, -40.0);
  EXPECT_DOUBLE_EQ(m.legs[0].line.b.north_m, -20.0);
  EXPECT_DOUBLE_EQ(m.legs[0].line.b.east_m, 40.0);
  EXPECT_EQ(m.legs[1].kind, Leg::Kind::kMark);
  EXPECT_DOUBLE_EQ(m.legs[1].at.north_m, 300.0);
  EXPECT_EQ(m.legs[1].side, Side::kPort);
  EXPECT_EQ(m.legs[2].kind, Leg::Kind::kMark);
  EXPECT_DOUBLE_EQ(m.legs[2].at.east_m, 200.0);
  EXPECT_EQ(m.legs[2].side, Side::kStarboard);
  EXPECT_EQ(m.legs[3].kind, Leg::Kind::kWaypoint);
  EXPECT_DOUBLE_EQ(m.legs[3].at.north_m, 50.0);
  EXPECT_DOUBLE_EQ(m.legs[3].at.east_m, 10.5);
  EXPECT_EQ(m.legs[4].kind, Leg::Kind::kLine);
  EXPECT_DOUBLE_EQ(m.legs[4].line.b.north_m, 1.0);
}

TEST(MissionLoader, RouteGetsDocumentedDefaults) {
  const mission::Mission m = parse(kRoute);
  EXPECT_EQ(m.task, Task::kRoute);
  EXPECT_DOUBLE_EQ(m.acceptance_radius_m, 10.0);
  EXPECT_DOUBLE_EQ(m.no_go_deg, 30.0);
  EXPECT_DOUBLE_EQ(m.time_limit_s, 0.0);
  ASSERT_EQ(m.legs.size(), 1u);
  EXPECT_EQ(m.legs[0].kind, Leg::Kind::kWaypoint);
  EXPECT_DOUBLE_EQ(m.legs[0].at.north_m, 100.0);
  EXPECT_DOUBLE_EQ(m.legs[0].at.east_m, 50.0);
}

TEST(MissionLoader, LegsAsAnInlineArrayOfTables) {
  const mission::Mission m = parse(
      "[mission]\ntask = \"route\"\n"
      "legs = [ { kind = \"waypoint\", at = { north_m = 1, east_m = 2 } },\n"
      "         { kind = \"mark\", at = { north_m = 3, east_m = 4 }, round = \"starboard\" } ]\n");
  ASSERT_EQ(m.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(m.legs[1].at.east_m, 4.0);
  EXPECT_EQ(m.legs[1].side, Side::kStarboard);
}

TEST(MissionLoader, UpwindBeatOneMark) {
  const mission::Mission m = parse(
      "[mission]\ntask = \"upwind_beat\"\n[[mission.legs]]\nkind = \"mark\"\nat = { north_m = 1000, east_m = 0 }\n"
      "round = \"starboard\"\n");
  EXPECT_EQ(m.task, Task::kUpwindBeat);
  ASSERT_EQ(m.legs.size(), 1u);
  EXPECT_DOUBLE_EQ(m.legs[0].at.north_m, 1000.0);
  EXPECT_EQ(m.legs[0].side, Side::kStarboard);
}

TEST(MissionLoader, StationKeepingWithWrscDefaults) {
  const mission::Mission m = parse("[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { north_m = 5, east_m = -7 }\n");
  EXPECT_EQ(m.task, Task::kStationKeeping);
  EXPECT_TRUE(m.legs.empty());
  EXPECT_DOUBLE_EQ(m.station.anchor.north_m, 5.0);
  EXPECT_DOUBLE_EQ(m.station.anchor.east_m, -7.0);
  EXPECT_DOUBLE_EQ(m.station.radius_m, 15.0);
  EXPECT_DOUBLE_EQ(m.station.window_s, 300.0);
  const mission::Mission given = parse(
      "[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { north_m = 0, east_m = 0 }\n"
      "radius_m = 20\nwindow_s = 120\n");
  EXPECT_DOUBLE_EQ(given.station.radius_m, 20.0);
  EXPECT_DOUBLE_EQ(given.station.window_s, 120.0);
}

TEST(MissionLoader, AreaScanningRectangleAndGrid) {
  const mission::Mission m = parse(
      "[mission]\ntask = \"area_scanning\"\ntime_limit_s = 900\n[mission.area]\n"
      "corner = { north_m = -50, east_m = -60 }\nnorth_size_m = 100\neast_size_m = 120.5\nrows = 4\ncolumns = 6\n");
  EXPECT_EQ(m.task, Task::kAreaScanning);
  EXPECT_DOUBLE_EQ(m.area.corner.north_m, -50.0);
  EXPECT_DOUBLE_EQ(m.area.corner.east_m, -60.0);
  EXPECT_DOUBLE_EQ(m.area.north_size_m, 100.0);
  EXPECT_DOUBLE_EQ(m.area.east_size_m, 120.5);
  EXPECT_EQ(m.area.rows, 4);
  EXPECT_EQ(m.area.columns, 6);
  EXPECT_DOUBLE_EQ(m.time_limit_s, 900.0);
}

// ---------------------------------------------------------------------------------------------
// Points in degrees, through the [geo] origin.

constexpr const char* kGeo = "[geo]\norigin_lat_deg = 54.33\norigin_lon_deg = 10.14\n";

TEST(MissionLoader, LatitudeAndLongitudeOnTheLocalPlane) {
  const mission::Mission m = parse(std::string(kGeo) +
                                   "[mission]\ntask = \"route\"\n"
                                   "[[mission.legs]]\nkind = \"waypoint\"\nat = { lat_deg = 54.331, lon_deg = 10.14 }\n"
                                   "[[mission.legs]]\nkind = \"waypoint\"\nat = { lat_deg = 54.33, lon_deg = 10.141 }\n");
  // WGS84 radii of curvature: meridional M (at the mid latitude) for north, N cos(lat) for east.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double mid = core::deg2rad(54.3305), lat = core::deg2rad(54.33);
  const double M = a * (1 - e2) / std::pow(1 - e2 * std::sin(mid) * std::sin(mid), 1.5);
  const double N = a / std::sqrt(1 - e2 * std::sin(lat) * std::sin(lat));
  // 0.001 deg north is ~111.3 m; the plane and the arc differ by ~1e-8 of that, so 5 mm covers
  // rounding, while a spherical Earth (111.19 m) or a swapped axis would be far outside.
  EXPECT_NEAR(m.legs[0].at.north_m, M * core::deg2rad(0.001), 0.005);
  EXPECT_NEAR(m.legs[0].at.north_m, 111.31, 0.01);
  EXPECT_NEAR(m.legs[0].at.east_m, 0.0, 0.005);
  EXPECT_NEAR(m.legs[1].at.east_m, N * std::cos(lat) * core::deg2rad(0.001), 0.005);
  EXPECT_NEAR(m.legs[1].at.north_m, 0.0, 0.005);
}

TEST(MissionLoader, PointInDegreesWithoutGeoOriginNamesTheKey) {
  expect_error(
      "[mission]\ntask = \"upwind_beat\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { lat_deg = 54.33, lon_deg = 10.14 }\n",
      {"test.toml:12:", "mission.legs[0].at.lat_deg = 54.33", "geo.origin_lat_deg", "does not have"});
  // [geo] without its origin (only the start time) does not place the plane either.
  expect_error(std::string("[geo]\nstart_utc = \"2026-06-21T10:00:00Z\"\n") +
                   "[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { lat_deg = 54.33, lon_deg = 10.14 }\n",
               {"test.toml:13:", "mission.station.anchor.lat_deg = 54.33", "lacks one of them"});
}

TEST(MissionLoader, PointInDegreesFarFromTheOriginIsRefused) {
  expect_error(std::string(kGeo) + "[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\n"
                                   "at = { lat_deg = 64.33, lon_deg = 10.14 }\n",
               {"test.toml:15:", "mission.legs[0].at = (lat_deg 64.33, lon_deg 10.14)", "north", "[-1000000, 1000000] m"});
}

TEST(MissionLoader, BadGeoIsReportedWhenAPointNeedsIt) {
  expect_error(std::string("[geo]\norigin_lat_deg = 89\norigin_lon_deg = 0\n") +
                   "[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { lat_deg = 54, lon_deg = 0 }\n",
               {"test.toml:9:", "geo.origin_lat_deg = 89", "[-85, 85]"});
}

// ---------------------------------------------------------------------------------------------
// --set overrides of scalar keys.

TEST(MissionLoader, OverridesSetScalarKeys) {
  const std::string station =
      "[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { north_m = 0, east_m = 0 }\n";
  const mission::Mission m = parse(station, {"mission.station.radius_m=25", "mission.no_go_deg=45",
                                             "mission.station.anchor.north_m=12"});
  EXPECT_DOUBLE_EQ(m.station.radius_m, 25.0);
  EXPECT_DOUBLE_EQ(m.no_go_deg, 45.0);
  EXPECT_DOUBLE_EQ(m.station.anchor.north_m, 12.0);
  expect_error(station, {"--set mission.station.window_s=0", "mission.station.window_s = 0", "outside the allowed range"},
               {"mission.station.window_s=0"});
  // An override can give a whole mission to a scenario that has none.
  const mission::Mission added = parse("", {"mission.task=station_keeping", "mission.station.anchor.north_m=3",
                                            "mission.station.anchor.east_m=4"});
  EXPECT_EQ(added.task, Task::kStationKeeping);
  EXPECT_DOUBLE_EQ(added.station.anchor.east_m, 4.0);
  // Changing the task leaves the other task's keys, which are refused.
  expect_error(station, {"[mission.station] is not used by task = \"area_scanning\""}, {"mission.task=area_scanning"});
}

// ---------------------------------------------------------------------------------------------
// Errors: each names file, line, key, value and what is allowed.

TEST(MissionLoader, TaskMissingOrUnknown) {
  expect_error("[mission]\nno_go_deg = 30\n", {"test.toml:8:", "mission.task is missing", "\"fleet_race\""});
  expect_error("[mission]\ntask = \"triangle\"\n",
               {"test.toml:9:8", "mission.task = \"triangle\" is not allowed",
                "\"route\", \"fleet_race\", \"upwind_beat\", \"station_keeping\", \"area_scanning\""});
}

TEST(MissionLoader, ScalarsOutOfRange) {
  expect_error("[mission]\ntask = \"route\"\nno_go_deg = 95\n" + std::string(kLine),
               {"test.toml:10:13", "mission.no_go_deg = 95", "[0, 90] deg"});
  expect_error("[mission]\ntask = \"route\"\nacceptance_radius_m = 0\n" + std::string(kLine),
               {"test.toml:10:", "mission.acceptance_radius_m = 0", "[0.001, 1000000] m"});
  expect_error("[mission]\ntask = \"route\"\ntime_limit_s = -1\n" + std::string(kLine),
               {"test.toml:10:", "mission.time_limit_s = -1", "[0, 1000000] s"});
}

TEST(MissionLoader, UnknownKeysRefused) {
  expect_error(std::string(kRoute) + "radius_m = 3\n", {"test.toml:13:", "unknown key 'mission.legs[0].radius_m'", "at, kind"});
  expect_error("[mission]\ntask = \"route\"\nlegz = 1\n" + std::string(kLine), {"test.toml:10:", "unknown key 'mission.legz'"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 1, east_m = 2, up_m = 3 }\n",
               {"test.toml:12:", "unknown key 'mission.legs[0].at.up_m'"});
  // A mark's side on a waypoint is a key of another kind of leg.
  expect_error(std::string(kRoute) + "round = \"port\"\n", {"test.toml:13:", "unknown key 'mission.legs[0].round'"});
}

TEST(MissionLoader, LegKindAndSide) {
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"buoy\"\n",
               {"test.toml:11:8", "mission.legs[0].kind = \"buoy\" is not allowed", "\"waypoint\", \"mark\", \"line\""});
  expect_error(std::string(kRoute) + "[[mission.legs]]\nkind = \"mark\"\nat = { north_m = 3, east_m = 4 }\nround = \"left\"\n",
               {"test.toml:16:", "mission.legs[1].round = \"left\" is not allowed", "\"port\", \"starboard\""});
  expect_error(std::string(kRoute) + "[[mission.legs]]\nkind = \"mark\"\nat = { north_m = 3, east_m = 4 }\n",
               {"test.toml:13:", "mission.legs[1].round is missing", "\"port\", \"starboard\""});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"line\"\nfrom = { north_m = 0, east_m = 0 }\n",
               {"test.toml:10:", "mission.legs[0].to is missing"});
}

TEST(MissionLoader, LegsMustBeAnArrayOfTables) {
  expect_error("[mission]\ntask = \"route\"\nlegs = 3\n", {"test.toml:10:", "mission.legs = 3 must be an array of tables"});
  expect_error("[mission]\ntask = \"route\"\nlegs = [1]\n", {"test.toml:10:", "mission.legs[0] must be a table"});
  expect_error("[mission]\ntask = \"route\"\n", {"test.toml:8:", "mission.legs is missing"});
  expect_error("[mission]\ntask = \"route\"\nlegs = []\n", {"test.toml:10:", "mission.legs is empty", "at least one leg"});
}

TEST(MissionLoader, PointsFiniteWithinAMillionMetres) {
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 2e6, east_m = 0 }\n",
               {"test.toml:12:", "mission.legs[0].at.north_m = 2000000", "[-1000000, 1000000] m"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 0, east_m = nan }\n",
               {"test.toml:12:", "mission.legs[0].at.east_m = nan", "[-1000000, 1000000] m"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 0, east_m = -inf }\n",
               {"test.toml:12:", "mission.legs[0].at.east_m = -inf"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 1, lat_deg = 54 }\n",
               {"test.toml:12:", "mission.legs[0].at gives both north_m/east_m and lat_deg/lon_deg"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = {}\n",
               {"test.toml:12:", "mission.legs[0].at gives no position"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { north_m = 1 }\n",
               {"test.toml:12:", "mission.legs[0].at.east_m is missing"});
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = 5\n",
               {"test.toml:12:", "mission.legs[0].at = 5 must be a table"});
  expect_error(std::string(kGeo) + "[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"waypoint\"\nat = { lat_deg = 91, lon_deg = 0 }\n",
               {"test.toml:15:", "mission.legs[0].at.lat_deg = 91", "[-90, 90] deg"});
}

TEST(MissionLoader, ZeroLengthLineRefused) {
  expect_error("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"line\"\nfrom = { north_m = 5, east_m = 5 }\n"
               "to = { north_m = 5, east_m = 5 }\n",
               {"test.toml:13:", "mission.legs[0].to is 0 m from mission.legs[0].from", "at least 0.001 m apart"});
  // Just over the limit is a line.
  EXPECT_EQ(parse("[mission]\ntask = \"route\"\n[[mission.legs]]\nkind = \"line\"\nfrom = { north_m = 5, east_m = 5 }\n"
                  "to = { north_m = 5, east_m = 5.002 }\n")
                .legs.size(),
            1u);
}

TEST(MissionLoader, FleetRaceStartsAndFinishesOnLinesAroundAMark) {
  // Valid: line, mark, line.
  EXPECT_EQ(parse(std::string("[mission]\ntask = \"fleet_race\"\n") + kLine + kMark + kLine).legs.size(), 3u);
  // Lines 8-9 the header, then 4 lines a leg: leg i's kind is on line 11 + 4 i.
  expect_error(std::string("[mission]\ntask = \"fleet_race\"\n") + kMark + kMark + kLine,
               {"test.toml:11:", "mission.legs[0].kind = \"mark\" is not allowed here", "starts on a line"});
  expect_error(std::string("[mission]\ntask = \"fleet_race\"\n") + kLine + kMark + kMark,
               {"test.toml:19:", "mission.legs[2].kind = \"mark\" is not allowed here", "ends on a line"});
  expect_error(std::string("[mission]\ntask = \"fleet_race\"\n") + kLine + kLine + kLine,
               {"test.toml:10:", "mission.legs has no mark"});
  expect_error(std::string("[mission]\ntask = \"fleet_race\"\n") + kLine + kLine,
               {"test.toml:10:", "mission.legs has 2 legs", "at least 3"});
}

TEST(MissionLoader, UpwindBeatHasExactlyOnePoint) {
  expect_error(std::string("[mission]\ntask = \"upwind_beat\"\n") + kMark + kMark,
               {"test.toml:10:", "mission.legs has 2 legs", "exactly one"});
  expect_error(std::string("[mission]\ntask = \"upwind_beat\"\n") + kLine,
               {"test.toml:11:", "mission.legs[0].kind = \"line\" is not allowed here", "\"waypoint\" or \"mark\""});
}

TEST(MissionLoader, StationAndAreaNeedTheirTablesAndNoLegs) {
  expect_error("[mission]\ntask = \"station_keeping\"\n", {"test.toml:8:", "mission.station is missing", "[mission.station]"});
  expect_error("[mission]\ntask = \"area_scanning\"\n", {"test.toml:8:", "mission.area is missing", "[mission.area]"});
  expect_error("[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { north_m = 0, east_m = 0 }\n" +
                   std::string(kMark),
               {"test.toml:12:", "mission.legs (1 entry) is not used by task = \"station_keeping\"",
                "route, fleet_race and upwind_beat"});
  expect_error("[mission]\ntask = \"area_scanning\"\nacceptance_radius_m = 4\n",
               {"test.toml:10:", "mission.acceptance_radius_m = 4 is not used by task = \"area_scanning\""});
  expect_error("[mission]\ntask = \"station_keeping\"\n[mission.station]\n",
               {"test.toml:10:", "mission.station.anchor is missing"});
}

TEST(MissionLoader, KeysOfAnotherTaskRefused) {
  expect_error(std::string(kRoute) + "[mission.area]\ncorner = { north_m = 0, east_m = 0 }\n",
               {"test.toml:13:", "[mission.area] is not used by task = \"route\"", "belongs to area_scanning"});
  expect_error(std::string(kRoute) + "[mission.station]\nanchor = { north_m = 0, east_m = 0 }\n",
               {"test.toml:13:", "[mission.station] is not used by task = \"route\"", "belongs to station_keeping"});
}

TEST(MissionLoader, StationRuleRanges) {
  const std::string head = "[mission]\ntask = \"station_keeping\"\n[mission.station]\nanchor = { north_m = 0, east_m = 0 }\n";
  expect_error(head + "radius_m = 0\n", {"test.toml:12:", "mission.station.radius_m = 0", "[0.001, 1000000] m"});
  expect_error(head + "window_s = -5\n", {"test.toml:12:", "mission.station.window_s = -5", "[0.001, 1000000] s"});
}

TEST(MissionLoader, AreaSizesAndGridRanges) {
  const std::string head = "[mission]\ntask = \"area_scanning\"\n[mission.area]\ncorner = { north_m = 0, east_m = 0 }\n";
  const std::string sizes = "north_size_m = 100\neast_size_m = 50\n";  // lines 12, 13
  EXPECT_EQ(parse(head + sizes + "rows = 1000\ncolumns = 1\n").area.rows, 1000);
  expect_error(head + sizes + "rows = 0\ncolumns = 4\n", {"test.toml:14:8", "mission.area.rows = 0", "[1, 1000]"});
  expect_error(head + sizes + "rows = 4\ncolumns = 1001\n", {"test.toml:15:", "mission.area.columns = 1001", "[1, 1000]"});
  expect_error(head + sizes + "rows = 2.5\ncolumns = 4\n", {"test.toml:14:", "mission.area.rows = 2.5 must be an integer"});
  expect_error(head + "north_size_m = 0\neast_size_m = 50\nrows = 4\ncolumns = 4\n",
               {"test.toml:12:", "mission.area.north_size_m = 0", "[0.001, 2000000] m"});
  expect_error(head + "north_size_m = 100\neast_size_m = -50\nrows = 4\ncolumns = 4\n",
               {"test.toml:13:", "mission.area.east_size_m = -50"});
  expect_error("[mission]\ntask = \"area_scanning\"\n[mission.area]\ncorner = { north_m = 999950, east_m = 0 }\n" + sizes +
                   "rows = 4\ncolumns = 4\n",
               {"test.toml:12:", "mission.area.north_size_m = 100 puts the far edge 1000050 m from the origin", "at most 50"});
  expect_error(head + sizes + "rows = 4\n", {"test.toml:10:", "mission.area.columns is missing"});
}

}  // namespace
}  // namespace leeway::io
