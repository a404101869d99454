// leeway polar as a separate process: its files, their format, and its refusals.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using leeway::testing::quote;
using leeway::testing::slurp;

int leeway(const leeway::testing::TempDir& dir, const std::string& args) {
  return leeway::testing::run_leeway_in(dir.path(), args);
}

TEST(PolarCli, WritesTheRoutingTableTheJsonAndTheFigure) {
  leeway::testing::TempDir dir;
  ASSERT_EQ(leeway(dir, "polar --tws 6 12 --twa 45 150 --out p --jobs 2"), 0) << slurp(dir.path() / "err.txt");
  const std::string csv = slurp(dir.path() / "p/polar.csv");
  ASSERT_EQ(csv.rfind("twa/tws\t6\t12\n45\t", 0), 0u) << csv;
  EXPECT_NE(csv.find("\n150\t"), std::string::npos) << csv;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "p/polar.json"));
  ASSERT_EQ(j["points"].size(), 4u);
  for (const auto& p : j["points"]) {
    EXPECT_TRUE(p["ok"].get<bool>()) << p.dump();
    EXPECT_GT(p["speed_kn"].get<double>(), 1.0) << p.dump();
    EXPECT_LT(p["speed_kn"].get<double>(), p["tws_kn"].get<double>()) << p.dump();  // no boat of this kind outruns the wind
  }
  EXPECT_EQ(j["boat_preset"], "wille2017_dsyhs");
  EXPECT_GT(fs::file_size(dir.path() / "p/figures/polar.png"), 10000u);
}

TEST(PolarCli, RefusesABoatWithoutHeelAndAnAngleOutOfRange) {
  leeway::testing::TempDir dir;
  EXPECT_EQ(leeway(dir, "polar position_keeping --tws 6 --twa 90 --out p"), 2);
  EXPECT_NE(slurp(dir.path() / "err.txt").find("wille4dof"), std::string::npos) << slurp(dir.path() / "err.txt");
  EXPECT_EQ(leeway(dir, "polar --twa 200 --out p"), 2);
}

}  // namespace
