// trajectory.csv: column names with units, one line per recorded row, angles in degrees.

#include "leeway/io/trajectory_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "support/temp_dir.hpp"

namespace leeway::io {
namespace {

using leeway::testing::TempDir;

using core::deg2rad;
using core::rad2deg;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

// The CSV as a header and rows of numbers.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<std::vector<std::string>> cells;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return rows.at(row).at(col(name)); }
};

Csv parse(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  csv.names = split(line, ',');
  while (std::getline(in, line)) {
    std::vector<std::string> cells = split(line, ',');
    std::vector<double> values;
    for (const auto& c : cells) values.push_back(std::stod(c));
    csv.rows.push_back(values);
    csv.cells.push_back(cells);
  }
  return csv;
}

std::string to_csv(const sim::Recording& rec) {
  std::ostringstream os;
  write_trajectory_csv(os, rec);
  return os.str();
}

// Two hand-made rows with known values.
sim::Recording two_rows() {
  sim::Recording rec;
  boat::Observation o;
  o.t_s = 0.0;
  o.north_m = 1.25;
  o.east_m = -2.5;
  o.heading_rad = core::kPi / 2;        // 90 deg
  o.course_rad = 3 * core::kPi / 4;     // 135 deg: drift 45 deg
  o.speed_over_ground_mps = 2.5;
  o.surge_mps = 2.4;
  o.sway_mps = 0.3;
  o.surge_water_mps = 3.0;
  o.sway_water_mps = 4.0;               // speed through water 5
  o.roll_rad = 0.1;
  o.roll_rate_rps = 0.2;
  o.yaw_rate_rps = -0.05;
  o.apparent_wind_speed_mps = 6.0;
  o.apparent_wind_angle_rad = -0.6;
  o.true_wind_speed_mps = 5.0;
  o.true_wind_from_rad = deg2rad(310.0);
  o.rudder_rad = 0.05;
  o.sail_rad = -0.3;
  rec.rows.push_back({o, boat::Command{0.1, -0.35}});

  o.t_s = 0.1;
  o.heading_rad = deg2rad(350.0);
  o.course_rad = deg2rad(10.0);          // drift +20 deg across north
  o.roll_rad = -0.2;
  rec.rows.push_back({o, boat::Command{-0.2, 0.4}});
  return rec;
}

// ---------------------------------------------------------------------------------------------

TEST(TrajectoryCsv, HeaderNamesTheColumnsWithUnits) {
  const std::vector<std::string> names = split(trajectory_header(), ',');
  for (const char* required :
       {"t_s", "north_m", "east_m", "heading_deg", "course_deg", "roll_deg", "speed_mps",
        "rudder_deg", "sail_deg", "apparent_wind_speed_mps", "apparent_wind_angle_deg",
        "true_wind_speed_mps", "true_wind_from_deg"})
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  EXPECT_EQ(names.front(), "t_s");
  // every column carries its unit as a suffix
  for (const auto& n : names) {
    const bool has_unit = n.ends_with("_s") || n.ends_with("_m") || n.ends_with("_deg") ||
                          n.ends_with("_mps") || n.ends_with("_dps");
    EXPECT_TRUE(has_unit) << n;
  }
  // no duplicates, no blanks
  std::map<std::string, int> count;
  for (const auto& n : names) ++count[n];
  for (const auto& [n, c] : count) {
    EXPECT_EQ(c, 1) << n;
    EXPECT_FALSE(n.empty());
  }
}

TEST(TrajectoryCsv, EmptyRecordingIsHeaderOnly) {
  EXPECT_EQ(to_csv({}), trajectory_header() + "\n");
}

TEST(TrajectoryCsv, OneLinePerRowEachWithEveryColumn) {
  const std::string text = to_csv(two_rows());
  EXPECT_EQ(text.substr(0, trajectory_header().size() + 1), trajectory_header() + "\n");
  const Csv csv = parse(text);
  ASSERT_EQ(csv.rows.size(), 2u);
  for (const auto& row : csv.rows) EXPECT_EQ(row.size(), csv.names.size());
  EXPECT_EQ(text.back(), '\n');
}

TEST(TrajectoryCsv, ValuesInSiAndDegrees) {
  const Csv csv = parse(to_csv(two_rows()));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_NEAR(csv.at(0, "t_s"), 0.0, 1e-9);
  EXPECT_NEAR(csv.at(1, "t_s"), 0.1, 1e-9);
  EXPECT_NEAR(csv.at(0, "north_m"), 1.25, 1e-4);
  EXPECT_NEAR(csv.at(0, "east_m"), -2.5, 1e-4);
  EXPECT_NEAR(csv.at(0, "heading_deg"), 90.0, 1e-4);
  EXPECT_NEAR(csv.at(0, "course_deg"), 135.0, 1e-4);
  EXPECT_NEAR(csv.at(0, "drift_deg"), 45.0, 1e-4);
  EXPECT_NEAR(csv.at(0, "speed_mps"), 2.5, 1e-5);
  EXPECT_NEAR(csv.at(0, "surge_mps"), 2.4, 1e-5);
  EXPECT_NEAR(csv.at(0, "sway_mps"), 0.3, 1e-5);
  EXPECT_NEAR(csv.at(0, "speed_water_mps"), 5.0, 1e-5);
  EXPECT_NEAR(csv.at(0, "roll_deg"), rad2deg(0.1), 1e-4);
  EXPECT_NEAR(csv.at(0, "roll_rate_dps"), rad2deg(0.2), 1e-4);
  EXPECT_NEAR(csv.at(0, "yaw_rate_dps"), rad2deg(-0.05), 1e-4);
  EXPECT_NEAR(csv.at(0, "rudder_deg"), rad2deg(0.05), 1e-4);
  EXPECT_NEAR(csv.at(0, "sail_deg"), rad2deg(-0.3), 1e-4);
  EXPECT_NEAR(csv.at(0, "rudder_cmd_deg"), rad2deg(0.1), 1e-4);
  EXPECT_NEAR(csv.at(0, "sail_cmd_deg"), rad2deg(-0.35), 1e-4);
  EXPECT_NEAR(csv.at(0, "apparent_wind_speed_mps"), 6.0, 1e-4);
  EXPECT_NEAR(csv.at(0, "apparent_wind_angle_deg"), rad2deg(-0.6), 1e-4);
  EXPECT_NEAR(csv.at(0, "true_wind_speed_mps"), 5.0, 1e-4);
  EXPECT_NEAR(csv.at(0, "true_wind_from_deg"), 310.0, 1e-4);
  // second row: its own values, the drift wrapped across north
  EXPECT_NEAR(csv.at(1, "heading_deg"), 350.0, 1e-4);
  EXPECT_NEAR(csv.at(1, "course_deg"), 10.0, 1e-4);
  EXPECT_NEAR(csv.at(1, "drift_deg"), 20.0, 1e-4);
  EXPECT_NEAR(csv.at(1, "roll_deg"), rad2deg(-0.2), 1e-4);
  EXPECT_NEAR(csv.at(1, "rudder_cmd_deg"), rad2deg(-0.2), 1e-4);
  EXPECT_NEAR(csv.at(1, "sail_cmd_deg"), rad2deg(0.4), 1e-4);
}

TEST(TrajectoryCsv, FixedDecimalsForStableBytes) {
  const Csv csv = parse(to_csv(two_rows()));
  EXPECT_EQ(csv.cells[0][csv.col("t_s")], "0.000");
  EXPECT_EQ(csv.cells[0][csv.col("heading_deg")], "90.0000");
  EXPECT_EQ(csv.cells[0][csv.col("speed_mps")], "2.50000");
  EXPECT_EQ(csv.cells[0][csv.col("true_wind_from_deg")], "310.0000");
}

TEST(TrajectoryCsv, CompassAnglesJustBelowFullTurnStayBelow360) {
  sim::Recording rec;
  boat::Observation o;
  o.heading_rad = core::wrap_2pi(-1e-9);  // what observe() gives for a heading a hair west of north
  o.course_rad = core::wrap_2pi(-1e-9);
  o.true_wind_from_rad = core::wrap_2pi(-1e-9);
  rec.rows.push_back({o, {}});
  ASSERT_LT(o.heading_rad, 2 * core::kPi);
  const Csv csv = parse(to_csv(rec));
  ASSERT_EQ(csv.rows.size(), 1u);
  EXPECT_LT(csv.at(0, "heading_deg"), 360.0);
  EXPECT_LT(csv.at(0, "course_deg"), 360.0);
  EXPECT_LT(csv.at(0, "true_wind_from_deg"), 360.0);
}

TEST(TrajectoryCsv, WritesFileWithTheSameBytes) {
  TempDir dir;
  const std::string path = (dir.path() / "trajectory.csv").string();
  const sim::Recording rec = two_rows();
  write_trajectory_csv(path, rec);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), to_csv(rec));
}

TEST(TrajectoryCsv, UnwritablePathThrowsOutputErrorNamingIt) {
  TempDir dir;
  const std::string path = (dir.path() / "no_such_folder" / "trajectory.csv").string();
  try {
    write_trajectory_csv(path, two_rows());
    FAIL() << "expected core::OutputError";
  } catch (const core::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A real run: one line per recorded row, in the recording's order and values.
TEST(TrajectoryCsv, RunRecordingIsWrittenRowForRow) {
  const sim::Scenario sc = load_scenario(
      "close_hauled_pd", {"run.duration_s=3", "run.metrics_from_s=0", "run.record_dt_s=0.2"});
  const sim::ScenarioResult result = sim::run_scenario(sc);
  ASSERT_FALSE(result.failed) << result.failure;
  ASSERT_EQ(result.recording.rows.size(), 16u);  // t = 0, 0.2, ..., 3.0
  const Csv csv = parse(to_csv(result.recording));
  ASSERT_EQ(csv.rows.size(), result.recording.rows.size());
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const auto& r = result.recording.rows[i];
    EXPECT_NEAR(csv.at(i, "t_s"), 0.2 * static_cast<double>(i), 1e-9);
    EXPECT_NEAR(csv.at(i, "north_m"), r.obs.north_m, 1e-4);
    EXPECT_NEAR(csv.at(i, "heading_deg"), rad2deg(r.obs.heading_rad), 1e-4);
    EXPECT_NEAR(csv.at(i, "roll_deg"), rad2deg(r.obs.roll_rad), 1e-4);
    EXPECT_NEAR(csv.at(i, "sail_cmd_deg"), rad2deg(r.command.sail_rad), 1e-4);
    for (const char* compass : {"heading_deg", "course_deg", "true_wind_from_deg"}) {
      EXPECT_GE(csv.at(i, compass), 0.0) << compass << " row " << i;
      EXPECT_LT(csv.at(i, compass), 360.0) << compass << " row " << i;
    }
  }
  // the built-in wind comes from about 310 deg, written as such (not as radians, not "toward")
  EXPECT_NEAR(csv.at(0, "true_wind_from_deg"), 310.0, 5.0);
  // the PD controller holds the boom at its set angle to leeward (to starboard: negative)
  const double boom_deg = rad2deg(sc.controller.get<control::PdHeadingParams>().sail_rad);
  EXPECT_NEAR(csv.at(csv.rows.size() - 1, "sail_cmd_deg"), -boom_deg, 1e-3);
}

// [run] record_forces adds one column per part and degree of freedom, named with its unit, whose
// values are the simulator's force breakdown at that row (to the 3 decimals written); without it
// the header is the plain one.
TEST(TrajectoryCsv, RecordForcesAddsEveryPartPerDegreeOfFreedomWithUnits) {
  const auto sc = load_scenario("course_control", {"run.duration_s=1", "run.record_forces=true"});
  const auto r = sim::run_scenario(sc);
  std::ostringstream out;
  write_trajectory_csv(out, r.recording);
  std::istringstream in(out.str());
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  const std::string forces = header.substr(trajectory_header().size());
  EXPECT_EQ(header.rfind(trajectory_header(), 0), 0u);
  // 7 parts (sail, keel, rudder, hull damping, restoring, two Coriolis) x 4 DOF on paper 1's boat
  EXPECT_EQ(std::count(forces.begin(), forces.end(), ','), 28);
  EXPECT_NE(forces.find(",sail_surge_N,"), std::string::npos);
  EXPECT_NE(forces.find(",keel_roll_N_m,"), std::string::npos);
  EXPECT_NE(forces.find(",restoring_roll_N_m,"), std::string::npos);

  // The breakdown at the start, computed from the boat's own functions with the first command.
  namespace w4 = boat::wille4dof;
  const w4::Model m(sc.boat.get<w4::Params>());
  const env::Environment env(sc.wind, sc.current, sc.run.duration_s, w4::wind_heights(m), sc.seed);
  const w4::State x0 = w4::initial_state(m, sc.initial, env.current_n());
  const boat::ForceBreakdown f0 =
      w4::force_breakdown(m, x0, r.recording.rows[0].command, env.sample(0.0, w4::wind_height(m, x0)));
  std::vector<double> cells;
  std::stringstream row(first);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
  const std::size_t plain = static_cast<std::size_t>(std::count(header.begin(), header.begin() +
                                                                 static_cast<long>(trajectory_header().size()), ',')) + 1;
  ASSERT_EQ(cells.size(), plain + 28);
  // Written with 3 decimals: within half of the last one.
  for (std::size_t i = 0; i < 28; ++i) EXPECT_NEAR(cells[plain + i], f0.values[i / 4][i % 4], 5.01e-4) << i;

  const auto plain_run = sim::run_scenario(load_scenario("course_control", {"run.duration_s=1"}));
  std::ostringstream plain_out;
  write_trajectory_csv(plain_out, plain_run.recording);
  EXPECT_EQ(plain_out.str().substr(0, plain_out.str().find('\n')), trajectory_header());
}

TEST(TrajectoryCsv, RowsLongerThanOneBlockAndValuesFmtMustWriteAreTheBytesOfFmt) {
  // A row of 21 columns and 8 x 4 forces (longer than the writer's 512-byte block), with values
  // that leave the fast path (NaN, infinity, huge, a decimal tie) between fast ones: each cell is
  // fmt's "{:.Nf}" of the value, in order.
  sim::Recording rec = two_rows();
  rec.rows.resize(1);
  rec.rows[0].obs.north_m = std::nan("");
  rec.rows[0].obs.east_m = 1e300;
  rec.rows[0].obs.surge_mps = 0.000005;  // a tie at 5 decimals
  rec.rows[0].obs.sway_mps = -123456.789012;
  boat::ForceBreakdown f;
  f.n_dof = 4;
  for (std::size_t d = 0; d < 4; ++d) f.dofs[d] = {"d", "N"};
  const char* names[] = {"a", "b", "c", "d", "e", "f", "g", "h"};
  for (std::size_t i = 0; i < 8; ++i)
    f.add(names[i], {-1e6 * static_cast<double>(i + 1) - 0.123456, std::ldexp(1.0, 40) * static_cast<double>(i),
                     i % 2 ? std::numeric_limits<double>::infinity() : 2.0625, -0.0});
  rec.forces.push_back(f);
  const std::string text = to_csv(rec);
  const std::string row = text.substr(text.find('\n') + 1);
  ASSERT_EQ(std::count(row.begin(), row.end(), '\n'), 1);
  const std::vector<std::string> cells = split(row.substr(0, row.size() - 1), ',');
  ASSERT_EQ(cells.size(), 21u + 32u);
  EXPECT_EQ(cells[1], fmt::format("{:.4f}", std::nan("")));
  EXPECT_EQ(cells[2], fmt::format("{:.4f}", 1e300));
  EXPECT_EQ(cells[7], fmt::format("{:.5f}", 0.000005));
  EXPECT_EQ(cells[8], fmt::format("{:.5f}", -123456.789012));
  for (std::size_t i = 0; i < 32; ++i)
    EXPECT_EQ(cells[21 + i], fmt::format("{:.3f}", f.values[i / 4][i % 4] + 0.0)) << i;
}

}  // namespace
}  // namespace leeway::io
