// Data from the user's files: a sail polar and a boat preset given as files next to the scenario
// (relative paths resolve against the file that names them) are loaded and used, and broken or
// missing files are refused with messages that say which file, line and key.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/boat/wille4dof.hpp"
#include "leeway/core/angles.hpp"
#include "leeway/core/embedded_files.hpp"
#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/simulator.hpp"
#include "support/input_error.hpp"
#include "support/temp_dir.hpp"

namespace leeway {
namespace {

using testing::Contains;
using testing::input_error;
using testing::TempDir;

constexpr const char* kBuiltinSail = "data/foils/sail_xiao_jouffroy.csv";
constexpr double kLiftScale = 0.8;

std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> lines;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The built-in sail polar with every cl scaled by kLiftScale, written to 17 digits so that the
// values read back are exactly cl * kLiftScale.
std::vector<std::string> scaled_sail_lines() {
  std::vector<std::string> out;
  bool header_seen = false;
  for (const auto& line : lines_of(core::embedded_file(kBuiltinSail))) {
    if (line.empty() || line.front() == '#' || !header_seen) {
      header_seen = header_seen || (!line.empty() && line.front() != '#');
      out.push_back(line);
      continue;
    }
    std::istringstream cells(line);
    std::string alpha, cl, cd;
    std::getline(cells, alpha, ',');
    std::getline(cells, cl, ',');
    std::getline(cells, cd, ',');
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", std::stod(cl) * kLiftScale);
    out.push_back(alpha + "," + buf + "," + cd);
  }
  return out;
}

// The 1-based line of `lines` that starts with `start`.
int line_starting(const std::vector<std::string>& lines, const std::string& start) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(start, 0) == 0) return static_cast<int>(i) + 1;
  ADD_FAILURE() << "no line starts with " << start;
  return 0;
}

// The built-in course_control scenario with `boat_lines` added after its `preset = ...` line
// (and that line replaced by `preset_line` when given).
std::string course_control_with(const std::string& boat_lines, const std::string& preset_line = "") {
  std::string text(core::embedded_file("scenarios/course_control.toml"));
  const std::string preset = "preset = \"wille2017\"\n";
  const auto at = text.find(preset);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, preset.size(), (preset_line.empty() ? preset : preset_line + "\n") + boat_lines);
  return text;
}

std::string csv(const sim::Recording& rec) {
  std::ostringstream out;
  io::write_trajectory_csv(out, rec);
  return out.str();
}

double mean_speed_over_ground(const sim::Recording& rec, double from_s) {
  double sum = 0.0;
  int n = 0;
  for (const auto& row : rec.rows)
    if (row.obs.t_s >= from_s) {
      sum += row.obs.speed_over_ground_mps;
      ++n;
    }
  return sum / n;
}

// Loads the scenario at `path` and builds its simulator (the boat reads its tables then).
void load_and_build(const std::string& path) {
  const sim::Scenario sc = io::load_scenario(path);
  sim::make_simulator(sc);
}

const std::vector<std::string> kShort = {"run.duration_s=40"};

// ---------------------------------------------------------------------------------------------
// A sail polar of the user's.

TEST(UserData, ASailTableNextToTheScenarioIsLoadedAndUsed) {
  TempDir dir;
  dir.write("my_sail.csv", joined(scaled_sail_lines()));
  const std::string mine = dir.write("mine.toml", course_control_with("sail_table = \"my_sail.csv\"\n"));
  const std::string builtin = dir.write("builtin.toml", course_control_with(""));

  const sim::Scenario sc = io::load_scenario(mine, kShort);
  const auto& p = sc.boat.get<boat::wille4dof::Params>();
  EXPECT_EQ(std::filesystem::path(p.sail_table), dir.path() / "my_sail.csv");  // relative to the scenario
  EXPECT_EQ(p.keel_table, "data/foils/naca0015_sheldahl_klimas.csv");         // the rest from the preset

  // The boat's sail has the file's coefficients: cl scaled, cd as built in. The lattice lookup
  // is the table's piecewise-linear function to rounding, hence 1e-12.
  const boat::wille4dof::Model model(p);
  const sim::Scenario ref_sc = io::load_scenario(builtin, kShort);
  const boat::wille4dof::Model ref(ref_sc.boat.get<boat::wille4dof::Params>());
  for (double alpha_deg : {5.0, 17.5, 30.0, 90.0, -45.0, 150.0}) {
    const auto a = model.sail().table().at(core::deg2rad(alpha_deg), 1e6);
    const auto b = ref.sail().table().at(core::deg2rad(alpha_deg), 1e6);
    EXPECT_NEAR(a.cl, kLiftScale * b.cl, 1e-12) << alpha_deg;
    EXPECT_NEAR(a.cd, b.cd, 1e-12) << alpha_deg;
  }

  // And the run is another one: 20 % less lift close hauled is less drive.
  const sim::ScenarioResult r = sim::run_scenario(sc), r_ref = sim::run_scenario(ref_sc);
  ASSERT_FALSE(r.failed) << r.failure;
  ASSERT_FALSE(r_ref.failed) << r_ref.failure;
  EXPECT_NE(csv(r.recording), csv(r_ref.recording));
  EXPECT_LT(mean_speed_over_ground(r.recording, 10.0), mean_speed_over_ground(r_ref.recording, 10.0));
}

TEST(UserData, ASailTableWithANonNumberNamesTheFileAndLine) {
  TempDir dir;
  auto lines = scaled_sail_lines();
  const int line = line_starting(lines, "30,");
  lines[line - 1] = "30,abc,0.35";
  const std::string csv_path = dir.write("my_sail.csv", joined(lines));
  const std::string path = dir.write("s.toml", course_control_with("sail_table = \"my_sail.csv\"\n"));
  const std::string msg = input_error([&] { load_and_build(path); });
  EXPECT_TRUE(Contains(msg, csv_path + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(msg, "column 2 ('cl')"));
  EXPECT_TRUE(Contains(msg, "'abc' is not a finite number"));

  // NaN parses as a number but is none a polar can hold.
  lines[line - 1] = "30,0.92,nan";
  dir.write("my_sail.csv", joined(lines));
  const std::string nan = input_error([&] { load_and_build(path); });
  EXPECT_TRUE(Contains(nan, csv_path + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(nan, "column 3 ('cd')"));
}

TEST(UserData, ASailTableValueOutOfRangeNamesTheFileAndLine) {
  TempDir dir;
  auto lines = scaled_sail_lines();
  const int line = line_starting(lines, "60,");
  lines[line - 1] = "60,80,0.9";  // cl = 80: a slip of the decimal point
  const std::string csv_path = dir.write("my_sail.csv", joined(lines));
  const std::string path = dir.write("s.toml", course_control_with("sail_table = \"my_sail.csv\"\n"));
  const std::string msg = input_error([&] { load_and_build(path); });
  EXPECT_TRUE(Contains(msg, csv_path + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(msg, "cl = 80"));
}

TEST(UserData, ASailTableRowMissingAValueNamesTheFileAndLine) {
  TempDir dir;
  auto lines = scaled_sail_lines();
  const int line = line_starting(lines, "45,");
  lines[line - 1] = "45,0.92";
  const std::string csv_path = dir.write("my_sail.csv", joined(lines));
  const std::string path = dir.write("s.toml", course_control_with("sail_table = \"my_sail.csv\"\n"));
  const std::string msg = input_error([&] { load_and_build(path); });
  EXPECT_TRUE(Contains(msg, csv_path + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(msg, "expected 3 values, found 2"));
}

TEST(UserData, ASailTableWithoutTheCdColumnNamesTheFileAndTheColumn) {
  TempDir dir;
  std::vector<std::string> lines;
  for (const auto& l : scaled_sail_lines()) lines.push_back(l.empty() || l.front() == '#' ? l : l.substr(0, l.rfind(',')));
  const std::string csv_path = dir.write("my_sail.csv", joined(lines));
  const std::string path = dir.write("s.toml", course_control_with("sail_table = \"my_sail.csv\"\n"));
  const std::string msg = input_error([&] { load_and_build(path); });
  EXPECT_TRUE(Contains(msg, csv_path + ":"));
  EXPECT_TRUE(Contains(msg, "no column 'cd'"));
  EXPECT_TRUE(Contains(msg, "alpha_deg, cl"));  // the columns it does have
}

TEST(UserData, AMissingSailTableNamesTheKeyAndThePathLookedFor) {
  TempDir dir;
  const std::string text = course_control_with("sail_table = \"missing.csv\"\n");
  const std::string path = dir.write("s.toml", text);
  const int line = line_starting(lines_of(text), "sail_table");
  const std::string msg = input_error([&] { io::load_scenario(path); });
  EXPECT_TRUE(Contains(msg, path + ":" + std::to_string(line) + ":"));
  EXPECT_TRUE(Contains(msg, "boat.sail_table = \"missing.csv\""));
  EXPECT_TRUE(Contains(msg, "(looked for " + (dir.path() / "missing.csv").string() + ")"));
}

// ---------------------------------------------------------------------------------------------
// A boat preset of the user's.

std::string wille_preset_with_mass(const std::string& mass) {
  std::string text(core::embedded_file("data/boats/wille2017.toml"));
  const std::string m = "m = 1600.0";
  const auto at = text.find(m);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, m.size(), "m = " + mass);
  return text;
}

TEST(UserData, ABoatPresetGivenAsAPathIsUsed) {
  TempDir dir;
  dir.write("myboat.toml", wille_preset_with_mass("1900.0"));
  const std::string mine = dir.write("mine.toml", course_control_with("", "preset = \"myboat.toml\""));
  const std::string builtin = dir.write("builtin.toml", course_control_with(""));
  const sim::Scenario sc = io::load_scenario(mine, kShort);
  EXPECT_EQ(sc.boat_preset, "myboat.toml");
  const auto& p = sc.boat.get<boat::wille4dof::Params>();
  EXPECT_EQ(p.m, 1900.0);
  EXPECT_EQ(p.I_xx, 6.8e3);  // the rest as in the file
  EXPECT_EQ(p.sail_table, kBuiltinSail);

  const sim::ScenarioResult r = sim::run_scenario(sc), r_ref = sim::run_scenario(io::load_scenario(builtin, kShort));
  ASSERT_FALSE(r.failed) << r.failure;
  EXPECT_NE(csv(r.recording), csv(r_ref.recording));
}

TEST(UserData, AUserPresetsDataFilesResolveAgainstThePresetsFolder) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "boats");
  dir.write("boats/my_sail.csv", joined(scaled_sail_lines()));
  std::string preset = wille_preset_with_mass("1600.0");
  const std::string builtin_sail = "sail_table = \"data/foils/sail_xiao_jouffroy.csv\"";
  preset.replace(preset.find(builtin_sail), builtin_sail.size(), "sail_table = \"my_sail.csv\"");
  dir.write("boats/myboat.toml", preset);
  const std::string path = dir.write("s.toml", course_control_with("", "preset = \"boats/myboat.toml\""));
  const sim::Scenario sc = io::load_scenario(path, kShort);
  EXPECT_EQ(std::filesystem::path(sc.boat.get<boat::wille4dof::Params>().sail_table), dir.path() / "boats" / "my_sail.csv");
  EXPECT_NO_THROW(sim::make_simulator(sc));
}

TEST(UserData, AnOutOfRangeValueInAUserPresetNamesThePresetFileAndLine) {
  TempDir dir;
  const std::string text = wille_preset_with_mass("-5.0");
  const std::string preset = dir.write("myboat.toml", text);
  const std::string path = dir.write("s.toml", course_control_with("", "preset = \"myboat.toml\""));
  const std::string msg = input_error([&] { io::load_scenario(path); });
  EXPECT_TRUE(Contains(msg, preset + ":" + std::to_string(line_starting(lines_of(text), "m = ")) + ":"));
  EXPECT_TRUE(Contains(msg, "boat.m = -5"));
  EXPECT_TRUE(Contains(msg, "[1, 100000000] kg"));
}

TEST(UserData, AMissingPresetFileNamesTheKeyAndThePathLookedFor) {
  TempDir dir;
  const std::string text = course_control_with("", "preset = \"nope.toml\"");
  const std::string path = dir.write("s.toml", text);
  const std::string msg = input_error([&] { io::load_scenario(path); });
  EXPECT_TRUE(Contains(msg, path + ":" + std::to_string(line_starting(lines_of(text), "preset")) + ":"));
  EXPECT_TRUE(Contains(msg, "boat.preset = \"nope.toml\""));
  EXPECT_TRUE(Contains(msg, "(looked for " + (dir.path() / "nope.toml").string() + ")"));
}

}  // namespace
}  // namespace leeway
