// `leeway reproduce` and `leeway sweep` on several cores: every output the same bytes for any
// --jobs, --no-figures, one gnuplot process, --shard K/N and `sweep merge`.

#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using leeway::testing::quote;
using leeway::testing::slurp;

struct Result {
  int exit_code = -1;
  std::string out, err;
};

// Every regular file under `root`, by its path relative to it, with its bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
  return files;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class ParallelStudies : public ::testing::Test {
 protected:
  Result leeway(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd " + quote(dir_.string()) + " && " + quote(LEEWAY_BINARY) + " " + args + " >" +
                            quote(out.string()) + " 2>" + quote(err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
  leeway::testing::TempDir tmp_;
  const fs::path& dir_ = tmp_.path();
};

// Each reproduction with 1 and 2 jobs: the same files, byte for byte (the runs are shortened,
// which the reproductions allow through --set, to keep the test to a few seconds).
TEST_F(ParallelStudies, ReproductionsWriteTheSameBytesForAnyNumberOfJobs) {
  for (const std::string what : {"course-control", "points-of-sail", "position-keeping"}) {
    SCOPED_TRACE(what);
    const std::string args = "reproduce " + what + " --no-figures --set run.duration_s=10 --set run.metrics_from_s=0";
    const Result one = leeway(args + " --jobs 1 --out j1");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const Result two = leeway(args + " --jobs 2 --out j2");
    ASSERT_EQ(two.exit_code, 0) << two.err;
    const auto a = tree(dir_ / "j1"), b = tree(dir_ / "j2");
    EXPECT_GE(a.size(), 2u);
    EXPECT_EQ(a, b);
    EXPECT_FALSE(fs::exists(dir_ / "j1" / "figures")) << "--no-figures drew figures";
    fs::remove_all(dir_ / "j1");
    fs::remove_all(dir_ / "j2");
  }
}

TEST_F(ParallelStudies, FiguresAreDrawnUnlessTurnedOff) {
  const Result r = leeway("reproduce course-control --set run.duration_s=20 --set run.metrics_from_s=0 --out f");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"fig3_wind.png", "fig4_position.png", "fig5_course.png"})
    EXPECT_GT(fs::file_size(dir_ / "f" / "figures" / png), 1000u) << png;
  for (const auto& e : fs::directory_iterator(dir_ / "f" / "figures"))
    EXPECT_NE(e.path().extension(), ".log") << "gnuplot's log left behind: " << e.path();
  EXPECT_TRUE(contains(r.out, "figures/"));
  const Result off = leeway("reproduce course-control --no-figures --set run.duration_s=20 --set run.metrics_from_s=0 --out n");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_FALSE(contains(off.out, "figures/")) << off.out;
}

TEST_F(ParallelStudies, SweepCsvIsTheSameForAnyNumberOfJobs) {
  const std::string args = "sweep course_control --set run.duration_s=3 --set run.metrics_from_s=0 "
                           "--vary run.seed=1:5:1 --vary wind.from_deg=300,320";
  ASSERT_EQ(leeway(args + " --jobs 1 --out a").exit_code, 0);
  ASSERT_EQ(leeway(args + " --jobs 2 --out b").exit_code, 0);
  ASSERT_EQ(leeway(args + " --jobs 3 --out c").exit_code, 0);
  const std::string a = slurp(dir_ / "a" / "sweep.csv");
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 11);
  EXPECT_EQ(slurp(dir_ / "b" / "sweep.csv"), a);
  EXPECT_EQ(slurp(dir_ / "c" / "sweep.csv"), a);
  EXPECT_FALSE(fs::exists(dir_ / "a" / "shard.json")) << "an unsharded sweep wrote a shard manifest";
}

// Shards 0..2 of 3, merged in any order, are the unsharded sweep.csv byte for byte.
TEST_F(ParallelStudies, ShardsMergeIntoTheUnshardedSweepCsv) {
  const std::string args = "sweep course_control --set run.duration_s=3 --set run.metrics_from_s=0 "
                           "--vary run.seed=1:4:1 --vary wind.from_deg=300,320";
  ASSERT_EQ(leeway(args + " --out whole").exit_code, 0);
  for (const std::string k : {"0", "1", "2"}) {
    const Result r = leeway(args + " --shard " + k + "/3 --out s" + k);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "shard " + k + " of 3")) << r.out;
    EXPECT_TRUE(fs::exists(dir_ / std::string("s").append(k) / "shard.json"));
  }
  const Result m = leeway("sweep merge merged s2 s0 s1");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_TRUE(contains(m.out, "8 rows")) << m.out;
  EXPECT_EQ(slurp(dir_ / "merged" / "sweep.csv"), slurp(dir_ / "whole" / "sweep.csv"));

  const Result missing = leeway("sweep merge bad s0 s2");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_TRUE(contains(missing.err, "shards 1 of 3 missing")) << missing.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "sweep.csv"));
  // A shard of another grid (another --set) is refused.
  ASSERT_EQ(leeway("sweep course_control --set run.duration_s=2 --set run.metrics_from_s=0 --vary run.seed=1:4:1 "
                   "--vary wind.from_deg=300,320 --shard 1/3 --out other").exit_code, 0);
  const Result other = leeway("sweep merge bad s0 other s2");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_TRUE(contains(other.err, "not the same sweep")) << other.err;
  const Result not_a_shard = leeway("sweep merge bad s0 s1 whole");
  EXPECT_EQ(not_a_shard.exit_code, 2);
  EXPECT_TRUE(contains(not_a_shard.err, "shard.json")) << not_a_shard.err;
}

TEST_F(ParallelStudies, BadShardsAndMissingArgumentsAreBadInput) {
  for (const char* shard : {"3/3", "1/0", "x"}) {
    const Result r = leeway(std::string("sweep course_control --vary run.seed=1,2 --shard ") + shard + " --out o");
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_TRUE(contains(r.err, "--shard")) << r.err;
  }
  const Result no_vary = leeway("sweep course_control --out o");
  EXPECT_EQ(no_vary.exit_code, 2);
  EXPECT_TRUE(contains(no_vary.err, "--vary")) << no_vary.err;
}

}  // namespace
