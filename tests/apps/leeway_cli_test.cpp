// The leeway command line, run as a separate process: exit codes (0 ok, 2 bad input, 3 run went
// bad), messages on stderr, output files, determinism.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "leeway/io/scenario_loader.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/input_error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using leeway::testing::slurp;
using leeway::testing::quote;

// Short runs: the built-in scenario's metrics start at 100 s, so move them with the duration.
const std::string kShort = "--set run.duration_s=20 --set run.metrics_from_s=10";

using leeway::testing::Contains;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class LeewayCli : public ::testing::Test {
 protected:
  // Runs `leeway ARGS` from inside the temporary folder, stdout and stderr to files there.
  Result leeway(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd " + quote(dir_.string()) + " && " + quote(LEEWAY_BINARY) + " " +
                            args + " >" + quote(out.string()) + " 2>" + quote(err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::string write(const std::string& name, const std::string& text) { return tmp_.write(name, text); }

  leeway::testing::TempDir tmp_;
  const fs::path& dir_ = tmp_.path();
};

// A valid short scenario file, for the error cases to spoil one line of. Lines:
//   1 [run]  2 duration_s  3 [wind]  4 speed_10m_mps  5 from_deg  6 [controller]  7 type  8 heading_deg
std::string scenario_with(const std::string& wind_extra = "", const std::string& speed = "5.0") {
  return "[run]\nduration_s = 5.0\n[wind]\nspeed_10m_mps = " + speed + "\nfrom_deg = 310.0\n" +
         wind_extra + "[controller]\ntype = \"pd_heading\"\nheading_deg = 0.0\n";
}

// ---------------------------------------------------------------------------------------------
// Help, version, listing

TEST_F(LeewayCli, HelpExitsZeroAndMentionsRun) {
  const Result r = leeway("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "run"));
  EXPECT_TRUE(Contains(r.out, "scenarios"));
}

TEST_F(LeewayCli, RunHelpDescribesItsOptions) {
  const Result r = leeway("run --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "--set"));
  EXPECT_TRUE(Contains(r.out, "--out"));
  EXPECT_TRUE(Contains(r.out, leeway::io::kDefaultScenario));  // the default scenario is named
  EXPECT_FALSE(fs::exists(dir_ / "out"));            // help runs nothing
}

TEST_F(LeewayCli, VersionPrintsTheVersion) {
  const Result r = leeway("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, std::string("leeway ") + LEEWAY_EXPECTED_VERSION));
}

// The registries as a user sees them: every registered boat and controller, and a boat's
// parameters with unit and range.
TEST_F(LeewayCli, BoatsAndControllersListTheRegistries) {
  const Result boats = leeway("boats");
  EXPECT_EQ(boats.exit_code, 0) << boats.err;
  EXPECT_TRUE(Contains(boats.out, "wille4dof"));
  EXPECT_TRUE(Contains(boats.out, "melin3dof"));
  EXPECT_TRUE(Contains(boats.out, "wille2017"));
  const Result params = leeway("boats wille4dof");
  EXPECT_EQ(params.exit_code, 0) << params.err;
  EXPECT_TRUE(Contains(params.out, "sigma_sat_deg"));
  EXPECT_TRUE(Contains(params.out, "[0, 90]"));
  EXPECT_TRUE(Contains(params.out, "deg"));
  // The optional [boat.residuary] section is listed too (issue 13), text keys without a range.
  EXPECT_TRUE(Contains(params.out, "residuary.model"));
  EXPECT_TRUE(Contains(params.out, "residuary.V_c"));
  EXPECT_TRUE(Contains(params.out, "residuary.heel_table"));
  EXPECT_FALSE(Contains(params.out, "nan"));
  const Result unknown = leeway("boats raft");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(Contains(unknown.err, "known: wille4dof, melin3dof"));
  const Result controllers = leeway("controllers");
  EXPECT_EQ(controllers.exit_code, 0) << controllers.err;
  for (const char* c : {"open_loop", "pd_heading", "course_control", "position_keeping"})
    EXPECT_TRUE(Contains(controllers.out, c)) << c;
}

TEST_F(LeewayCli, NoSubcommandIsBadInput) {
  const Result r = leeway("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(LeewayCli, UnknownFlagExitsTwo) {
  const Result r = leeway("run --bogus-flag");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--bogus-flag"));
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(LeewayCli, UnknownSubcommandExitsTwo) {
  EXPECT_EQ(leeway("fly").exit_code, 2);
}

TEST_F(LeewayCli, ScenariosListsCloseHauled) {
  const Result r = leeway("scenarios");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> names = lines(r.out);
  EXPECT_NE(std::find(names.begin(), names.end(), "close_hauled_pd"), names.end()) << r.out;
}

// ---------------------------------------------------------------------------------------------
// Runs that succeed

TEST_F(LeewayCli, RunWithoutScenarioRunsTheDefaultAndWritesBothFiles) {
  const fs::path out = dir_ / "results";
  const Result r = leeway("run --out " + quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(Contains(r.out, leeway::io::kDefaultScenario));

  // the full built-in run: 200 s recorded every 0.1 s, plus the header
  const std::vector<std::string> csv = lines(slurp(out / "trajectory.csv"));
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.front().rfind("t_s,north_m,east_m,heading_deg", 0), 0u) << csv.front();
  EXPECT_EQ(csv.size(), 1u + 2001u);
  EXPECT_EQ(csv.back().rfind("200.000,", 0), 0u) << csv.back();

  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("scenario").at("name"), leeway::io::kDefaultScenario);
  EXPECT_EQ(j.at("scenario").at("seed"), 1);
  EXPECT_TRUE(j.at("scenario").at("overrides").empty());
  EXPECT_DOUBLE_EQ(j.at("final").at("t_s").get<double>(), 200.0);
  // statistics cover the recorded rows from metrics.from_s on, every 0.1 s to 200 s
  const double from = j.at("metrics").at("from_s").get<double>();
  EXPECT_EQ(j.at("metrics").at("samples").get<int>(), static_cast<int>(std::lround((200.0 - from) / 0.1)) + 1);
  EXPECT_GT(j.at("metrics").at("mean_speed_over_ground_mps").get<double>(), 0.5);
  EXPECT_GT(j.at("metrics").at("mean_heel_leeward_deg").get<double>(), 0.0);
}

TEST_F(LeewayCli, RunWithoutOutWritesToOutInTheWorkingFolder) {
  const Result r = leeway("run " + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(LeewayCli, RunScenarioFileWithOverrides) {
  const std::string file = write("mine.toml", scenario_with());
  const Result r = leeway("run " + quote(file) + " --set run.duration_s=3 --set controller.kp=2 --out o");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> csv = lines(slurp(dir_ / "o" / "trajectory.csv"));
  EXPECT_EQ(csv.size(), 1u + 31u);
  const auto j = nlohmann::json::parse(slurp(dir_ / "o" / "summary.json"));
  EXPECT_EQ(j.at("scenario").at("name"), "mine");
  EXPECT_EQ(j.at("scenario").at("overrides"),
            nlohmann::json::array({"run.duration_s=3", "controller.kp=2"}));
  EXPECT_EQ(j.at("scenario").at("text"), scenario_with());
}

TEST_F(LeewayCli, ScenarioFileAfterSetOptionIsStillTheScenario) {
  const std::string file = write("mine.toml", scenario_with());
  // the scenario before --set works
  ASSERT_EQ(leeway("run " + quote(file) + " --set run.duration_s=3 --out a").exit_code, 0);
  const Result r = leeway("run --set run.duration_s=3 " + quote(file) + " --out b");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir_ / "a" / "trajectory.csv"), slurp(dir_ / "b" / "trajectory.csv"));
}

TEST_F(LeewayCli, BuiltInNameAndItsFileGiveTheSameTrajectory) {
  const std::string file = std::string(LEEWAY_SOURCE_DIR) + "/scenarios/close_hauled_pd.toml";
  ASSERT_EQ(leeway("run close_hauled_pd " + kShort + " --out a").exit_code, 0);
  ASSERT_EQ(leeway("run " + quote(file) + " " + kShort + " --out b").exit_code, 0);
  EXPECT_EQ(slurp(dir_ / "a" / "trajectory.csv"), slurp(dir_ / "b" / "trajectory.csv"));
}

// ---------------------------------------------------------------------------------------------
// Bad input: exit 2, stderr names the line, nothing written

TEST_F(LeewayCli, UnknownKeyInFileExitsTwoNamingTheLine) {
  const std::string file = write("bad.toml", scenario_with("gustiness = 2\n"));
  const Result r = leeway("run " + quote(file) + " --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, file + ":6:"));
  EXPECT_TRUE(Contains(r.err, "wind.gustiness"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "trajectory.csv"));
}

TEST_F(LeewayCli, WrongTypeInFileExitsTwoNamingTheLine) {
  const std::string file = write("bad.toml", scenario_with("", "\"breezy\""));
  const Result r = leeway("run " + quote(file) + " --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, file + ":4:"));
  EXPECT_TRUE(Contains(r.err, "wind.speed_10m_mps"));
  EXPECT_TRUE(Contains(r.err, "\"breezy\""));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "trajectory.csv"));
}

TEST_F(LeewayCli, OutOfRangeValueInFileExitsTwoNamingLineAndRange) {
  const std::string file = write("bad.toml", scenario_with("", "99.0"));
  const Result r = leeway("run " + quote(file) + " --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, file + ":4:"));
  EXPECT_TRUE(Contains(r.err, "wind.speed_10m_mps = 99"));
  EXPECT_TRUE(Contains(r.err, "[0, 40]"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "trajectory.csv"));
}

TEST_F(LeewayCli, SyntaxErrorExitsTwoNamingTheLine) {
  const std::string file = write("bad.toml", "[wind\nspeed_10m_mps = 5\n");
  const Result r = leeway("run " + quote(file));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, file + ":1:"));
}

TEST_F(LeewayCli, OutOfRangeOverrideExitsTwo) {
  const Result r = leeway("run --set wind.from_deg=400 --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "wind.from_deg = 400"));
  EXPECT_TRUE(Contains(r.err, "[-360, 360]"));
}

TEST_F(LeewayCli, OverrideWithQuoteExitsTwo) {
  const Result r = leeway("run --set " + quote("controller.type=it's") + " --out o");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(LeewayCli, UnknownScenarioNameExitsTwoListingBuiltIns) {
  const Result r = leeway("run no_such_thing --out o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "no_such_thing"));
  EXPECT_TRUE(Contains(r.err, "close_hauled_pd"));
}

// Output that cannot be written is not bad input: exit 4.
TEST_F(LeewayCli, OutputFolderThatIsAFileExitsFour) {
  write("occupied", "not a folder\n");
  const Result r = leeway("run " + kShort + " --out occupied");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_FALSE(r.err.empty());
}

// ---------------------------------------------------------------------------------------------
// A run that goes bad: exit 3, when and why, the rows before kept

TEST_F(LeewayCli, CapsizeExitsThreeKeepingTheRowsRecorded) {
  const Result r = leeway("run close_hauled_pd " + kShort +
                          " --set wind.speed_10m_mps=40 --set controller.sail_deg=0 --out o");
  ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "capsized"));
  const auto at = r.err.find("t = ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const double t_fail = std::stod(r.err.substr(at + 4));
  EXPECT_GT(t_fail, 0.0);
  EXPECT_LT(t_fail, 20.0);

  // both files are written; the summary says when and why, matching stderr
  const auto j = nlohmann::json::parse(slurp(dir_ / "o" / "summary.json"));
  EXPECT_EQ(j.at("status"), "failed");
  EXPECT_NEAR(j.at("failure").at("t_s").get<double>(), t_fail, 0.006);
  EXPECT_TRUE(Contains(j.at("failure").at("why").get<std::string>(), "capsized"));

  // the trajectory holds every row recorded before the failure (every 0.1 s from 0) and then
  // the last sound state, one integration step before the failure
  const std::vector<std::string> csv = lines(slurp(dir_ / "o" / "trajectory.csv"));
  ASSERT_GE(csv.size(), 2u);
  const std::size_t rows = csv.size() - 1;
  EXPECT_EQ(rows, static_cast<std::size_t>(std::floor(t_fail / 0.1 - 1e-9)) + 2);
  EXPECT_TRUE(Contains(r.err, std::to_string(rows) + " rows"));
  EXPECT_EQ(csv[1].rfind("0.000,", 0), 0u);
  const double t_last = std::stod(csv.back());
  EXPECT_NEAR(t_last, t_fail - 0.01, 1e-6);
}

TEST_F(LeewayCli, LowCapsizeLimitAlsoStopsTheRun) {
  // The default run heels about 2-3 deg: a 1.5 deg limit stops it.
  const Result r = leeway("run " + kShort + " --set boat.capsize_roll_deg=1.5 --out o");
  ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_TRUE(Contains(r.err, "capsized"));
  EXPECT_TRUE(Contains(r.err, "1.5 deg"));
  EXPECT_TRUE(fs::exists(dir_ / "o" / "trajectory.csv"));
}

// ---------------------------------------------------------------------------------------------
// Determinism

TEST_F(LeewayCli, SameScenarioAndSeedGiveTheSameBytes) {
  ASSERT_EQ(leeway("run " + kShort + " --out a").exit_code, 0);
  ASSERT_EQ(leeway("run " + kShort + " --out b").exit_code, 0);
  const std::string csv_a = slurp(dir_ / "a" / "trajectory.csv");
  ASSERT_GT(csv_a.size(), 1000u);
  EXPECT_EQ(csv_a, slurp(dir_ / "b" / "trajectory.csv"));
  EXPECT_EQ(slurp(dir_ / "a" / "summary.json"), slurp(dir_ / "b" / "summary.json"));
}

TEST_F(LeewayCli, DifferentSeedGivesADifferentTrajectory) {
  ASSERT_EQ(leeway("run " + kShort + " --out a").exit_code, 0);
  ASSERT_EQ(leeway("run " + kShort + " --set run.seed=2 --out b").exit_code, 0);
  const std::string a = slurp(dir_ / "a" / "trajectory.csv");
  const std::string b = slurp(dir_ / "b" / "trajectory.csv");
  EXPECT_EQ(lines(a).size(), lines(b).size());
  EXPECT_NE(a, b);
  const auto j = nlohmann::json::parse(slurp(dir_ / "b" / "summary.json"));
  EXPECT_EQ(j.at("scenario").at("seed"), 2);
}

}  // namespace
