#include "leeway/study/sweep.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"

namespace leeway {
namespace {

TEST(Sweep, ParsesListsAndInclusiveRanges) {
  const auto list = study::parse_axis("wind.from_deg=300,310,320");
  EXPECT_EQ(list.key, "wind.from_deg");
  EXPECT_EQ(list.values, (std::vector<std::string>{"300", "310", "320"}));
  const auto range = study::parse_axis("run.seed=1:4:1");
  EXPECT_EQ(range.values, (std::vector<std::string>{"1", "2", "3", "4"}));
  // a stop within half a step of the grid is included; the count comes from rounding
  EXPECT_EQ(study::parse_axis("x=0:1:0.25").values.size(), 5u);
}

TEST(Sweep, RejectsMalformedAxesNamingThem) {
  for (const char* bad : {"novalue", "=1,2", "k=", "k=1:0:1", "k=0:1:0", "k=a:1:1", "k=1:2", "k=1,,2"}) {
    try {
      study::parse_axis(bad);
      FAIL() << bad << " accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--vary"), std::string::npos) << e.what();
    }
  }
}

// The grid is the product of the axes, each run gets its own overrides, and the same seed
// gives the same run whatever the order.
TEST(Sweep, RunsTheProductAndTabulatesEachRun) {
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1,2"),
                                              study::parse_axis("wind.speed_10m_mps=4,6")};
  const auto runs = study::run_sweep("course_control", {"run.duration_s=5"}, axes);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].overrides, (std::vector<std::string>{"run.seed=1", "wind.speed_10m_mps=6"}));
  EXPECT_EQ(runs[2].seed, 2u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
  for (const auto& r : runs) EXPECT_FALSE(r.result.failed) << r.result.failure;
  // more wind, more speed
  EXPECT_GT(runs[1].metrics.distance_north_m, runs[0].metrics.distance_north_m);

  const std::string path = ::testing::TempDir() + "/leeway_sweep_test.csv";
  study::write_sweep_csv(path, axes, runs);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("run.seed,wind.speed_10m_mps,status,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_NE(line.find(",ok,"), std::string::npos) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST(Sweep, ABadValueFailsBeforeAnyRun) {
  EXPECT_THROW(study::run_sweep("course_control", {}, {study::parse_axis("wind.speed_10m_mps=5,400")}),
               core::InputError);
}

// The message names the option the bad value came from: a --vary value as --vary, a --set one
// as --set, in the same sweep.
TEST(Sweep, ABadValueIsNamedByTheOptionThatGaveIt) {
  const auto message_of = [](const std::vector<std::string>& set, const char* axis) {
    try {
      study::run_sweep("course_control", set, {study::parse_axis(axis)});
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string varied = message_of({"run.duration_s=10"}, "run.dt_s=0.01,0.03");
  EXPECT_EQ(varied.rfind("--set run.duration_s=10 and --vary run.dt_s=0.03: ", 0), 0u) << varied;
  const std::string unknown = message_of({}, "boat.no_such_key=1,2");
  EXPECT_EQ(unknown.rfind("--vary boat.no_such_key=1: unknown key", 0), 0u) << unknown;
  const std::string set = message_of({"run.duration_s=10", "run.dt_s=0.03"}, "run.seed=1,2");
  EXPECT_EQ(set.rfind("--set run.duration_s=10 and --set run.dt_s=0.03: ", 0), 0u) << set;
}

}  // namespace
}  // namespace leeway

namespace leeway {
namespace {
// A combination only the boat can refuse (a rudder start beyond its limit) marks that run
// bad_input and leaves the others run and tabulated.
TEST(SweepBadCombination, IsMarkedAndTheOthersRun) {
  const std::vector<study::SweepAxis> axes = {study::parse_axis("initial.rudder_deg=0,50")};
  const auto runs = study::run_sweep("course_control", {"run.duration_s=2"}, axes);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_TRUE(runs[0].bad_input.empty());
  EXPECT_GT(runs[0].metrics.samples, 0);
  EXPECT_NE(runs[1].bad_input.find("initial.rudder_deg = 50"), std::string::npos) << runs[1].bad_input;
  const std::string path = ::testing::TempDir() + "/leeway_sweep_bad.csv";
  study::write_sweep_csv(path, axes, runs);
  std::ifstream in(path);
  std::string header, ok, bad;
  std::getline(in, header);
  std::getline(in, ok);
  std::getline(in, bad);
  EXPECT_EQ(bad.rfind("50,bad_input,", 0), 0u) << bad;
}
}  // namespace
}  // namespace leeway

namespace leeway {
namespace {
// Parallel runs give the same results as serial ones, in the same order.
TEST(SweepJobs, ResultsDoNotDependOnTheNumberOfJobs) {
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1:6:1")};
  const auto serial = study::run_sweep("course_control", {"run.duration_s=5"}, axes, 1);
  const auto parallel = study::run_sweep("course_control", {"run.duration_s=5"}, axes, 3);
  ASSERT_EQ(serial.size(), parallel.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].overrides, parallel[i].overrides);
    EXPECT_EQ(serial[i].metrics.distance_north_m, parallel[i].metrics.distance_north_m);
    EXPECT_EQ(serial[i].metrics.mean_heel_leeward_deg, parallel[i].metrics.mean_heel_leeward_deg);
  }
}
}  // namespace
}  // namespace leeway
