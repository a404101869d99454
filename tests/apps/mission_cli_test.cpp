// leeway mission and a mission scenario under leeway run, as separate processes.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

using leeway::testing::slurp;

int leeway(const leeway::testing::TempDir& dir, const std::string& args) {
  return leeway::testing::run_leeway_in(dir.path(), args);
}

TEST(MissionCli, RunPrintsAndSummarisesTheScore) {
  leeway::testing::TempDir dir;
  ASSERT_EQ(leeway(dir, "run area_scanning --set run.duration_s=300 --set mission.time_limit_s=300 --out r"), 0)
      << slurp(dir.path() / "err.txt");
  const std::string out = slurp(dir.path() / "out.txt");
  EXPECT_NE(out.find("mission area_scanning: "), std::string::npos) << out;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "r/summary.json"));
  ASSERT_TRUE(j.contains("mission")) << j.dump();
  EXPECT_EQ(j["mission"]["task"], "area_scanning");
  EXPECT_EQ(j["mission"]["cells"], 16);
  const double share = j["mission"]["cells_share"];
  EXPECT_GT(share, 0.0);
  EXPECT_LE(share, 1.0);
  EXPECT_EQ(j["mission"]["tacks"].get<int>() + j["mission"]["gybes"].get<int>(), j["mission"]["manoeuvres"].size());
}

TEST(MissionCli, ARunWithoutAMissionHasNoScore) {
  leeway::testing::TempDir dir;
  ASSERT_EQ(leeway(dir, "run course_control --set run.duration_s=5 --out r"), 0) << slurp(dir.path() / "err.txt");
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir.path() / "r/summary.json")).contains("mission"));
  EXPECT_EQ(slurp(dir.path() / "out.txt").find("mission"), std::string::npos);
}

TEST(MissionCli, TheBenchmarkWritesOneRowPerRunAndATablePerCase) {
  leeway::testing::TempDir dir;
  ASSERT_EQ(leeway(dir, "mission wrsc_station_keeping --seeds 1 --no-figures --jobs 2 --out m"), 0)
      << slurp(dir.path() / "err.txt");
  const std::string csv = slurp(dir.path() / "m/missions.csv");
  int lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1 + 2 * 4) << csv;  // header, then 2 boats x 4 current directions x 1 seed
  const std::string md = slurp(dir.path() / "m/missions.md");
  EXPECT_NE(md.find("| wrsc_station_keeping | 3dof | 5 | 0.3 m/s toward 180 deg | 1 |"), std::string::npos) << md;
}

TEST(MissionCli, AnUnknownTaskIsRefused) {
  leeway::testing::TempDir dir;
  EXPECT_EQ(leeway(dir, "mission fleet_rase --out m"), 2);
  EXPECT_NE(slurp(dir.path() / "err.txt").find("fleet_rase"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "m/missions.csv"));
}

}  // namespace
