// Streamed sweeps: grid order whatever the number of jobs, byte-identical sweep.csv, shards that
// merge into the unsharded file, and the stop flag.

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"
#include "leeway/study/sweep.hpp"
#include "leeway/study/sweep_shards.hpp"
#include "support/temp_dir.hpp"

namespace leeway {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SweepGrid, IndexOrderIsTheLastAxisFastest) {
  const std::vector<study::SweepAxis> axes = {study::parse_axis("a=1,2"), study::parse_axis("b=x,y,z")};
  EXPECT_EQ(study::sweep_combinations(axes), 6u);
  EXPECT_EQ(study::sweep_overrides(axes, 0), (std::vector<std::string>{"a=1", "b=x"}));
  EXPECT_EQ(study::sweep_overrides(axes, 2), (std::vector<std::string>{"a=1", "b=z"}));
  EXPECT_EQ(study::sweep_overrides(axes, 4), (std::vector<std::string>{"a=2", "b=y"}));
}

// Runs of very different lengths (short ones come back first) still reach the sink in grid
// order, and sweep.csv is the same bytes for 1, 2 and 3 jobs.
TEST(SweepStream, GridOrderAndTheSameBytesForAnyNumberOfJobs) {
  testing::TempDir dir;
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.duration_s=6,1,1,4,1,1,1,3"),
                                              study::parse_axis("run.seed=1,2")};
  std::string first;
  for (unsigned jobs : {1u, 2u, 3u}) {
    study::SweepOptions options;
    options.jobs = jobs;
    std::vector<std::size_t> order;
    study::stream_sweep("course_control", {"run.metrics_from_s=0"}, axes, options,
                        [&](study::SweepRun&& r) { order.push_back(r.index); });
    ASSERT_EQ(order.size(), 16u);
    for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i) << jobs << " jobs";
    const fs::path csv = dir.path() / ("sweep" + std::to_string(jobs) + ".csv");
    const auto out = study::sweep_to_csv(csv.string(), "course_control", {"run.metrics_from_s=0"}, axes, options);
    EXPECT_EQ(out.finished, 16u);
    EXPECT_FALSE(out.interrupted);
    if (jobs == 1) first = read(csv);
    else EXPECT_EQ(read(csv), first) << jobs << " jobs";
  }
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 17);
}

TEST(SweepStream, ABadValueFailsBeforeAnyRunAndWritesNothing) {
  testing::TempDir dir;
  const auto csv = dir.path() / "sweep.csv";
  int runs = 0;
  study::SweepOptions options;
  options.jobs = 2;
  EXPECT_THROW(study::stream_sweep("course_control", {"run.duration_s=1"},
                                   {study::parse_axis("run.seed=1:50:1"), study::parse_axis("wind.speed_10m_mps=5,400")},
                                   options, [&](study::SweepRun&&) { ++runs; }),
               core::InputError);
  EXPECT_EQ(runs, 0);
  EXPECT_THROW(study::sweep_to_csv(csv.string(), "course_control", {}, {study::parse_axis("wind.speed_10m_mps=400")}, options),
               core::InputError);
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a temporary left behind";
}

// The stop flag, set from the sink after three runs: no new run starts, the runs under way stop,
// and what was handed over is in grid order with no repeat.
TEST(SweepStream, TheStopFlagKeepsTheFinishedRunsInOrder) {
  std::atomic<bool> stop{false};
  sim::Progress progress;
  progress.stop = &stop;
  study::SweepOptions options;
  options.jobs = 2;
  options.progress = &progress;
  std::vector<std::size_t> order;
  const auto out = study::stream_sweep("course_control", {"run.duration_s=5"}, {study::parse_axis("run.seed=1:40:1")},
                                       options, [&](study::SweepRun&& r) {
                                         order.push_back(r.index);
                                         if (order.size() == 3) stop = true;
                                       });
  EXPECT_TRUE(out.interrupted);
  EXPECT_EQ(out.finished, order.size());
  EXPECT_GE(order.size(), 3u);
  EXPECT_LE(order.size(), 3u + 2 * options.jobs);  // at most the reorder window more
  for (std::size_t i = 1; i < order.size(); ++i) EXPECT_GT(order[i], order[i - 1]);
}

TEST(SweepShards, ParsesKOfNAndRefusesTheRest) {
  EXPECT_EQ(study::parse_shard("0/1"), (std::pair<std::size_t, std::size_t>{0, 1}));
  EXPECT_EQ(study::parse_shard("3/4"), (std::pair<std::size_t, std::size_t>{3, 4}));
  for (const char* bad : {"4/4", "1/0", "-1/4", "1", "a/b", "1/2/3", "/2", "1/", " 1/2"})
    EXPECT_THROW(study::parse_shard(bad), core::InputError) << bad;
}

// Three shards of 7 combinations (3, 2 and 2 runs) merged in any
// order give the unsharded sweep.csv byte for byte.
TEST(SweepShards, MergedShardsAreTheUnshardedFileByteForByte) {
  testing::TempDir dir;
  const std::vector<std::string> base = {"run.duration_s=2", "run.metrics_from_s=0"};
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1:7:1")};
  study::SweepOptions options;
  options.jobs = 2;
  const auto whole = dir.path() / "whole.csv";
  study::sweep_to_csv(whole.string(), "course_control", base, axes, options);
  std::vector<std::string> shard_dirs;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto d = dir.path() / ("shard" + std::to_string(k));
    fs::create_directories(d);
    options.shard = k;
    options.shards = 3;
    const auto out = study::sweep_to_csv((d / "sweep.csv").string(), "course_control", base, axes, options);
    EXPECT_EQ(out.selected, k == 0 ? 3u : 2u);
    study::ShardManifest m;
    m.shard = k;
    m.shards = 3;
    m.combinations = out.combinations;
    m.runs = out.selected;
    m.finished = out.finished;
    m.complete = !out.interrupted;
    m.grid = study::grid_fingerprint("text", "source", base, axes);
    study::write_shard_manifest(d.string(), m);
    shard_dirs.insert(shard_dirs.begin(), d.string());  // given in reverse order
  }
  const auto merged = dir.path() / "merged.csv";
  EXPECT_EQ(study::merge_sweep_shards(merged.string(), shard_dirs), 7u);
  EXPECT_EQ(read(merged), read(whole));

  // A missing shard, a repeated one, an interrupted one and one of another grid are refused.
  EXPECT_THROW(study::merge_sweep_shards(merged.string(), {shard_dirs[0], shard_dirs[1]}), core::InputError);
  EXPECT_THROW(study::merge_sweep_shards(merged.string(), {shard_dirs[0], shard_dirs[1], shard_dirs[1]}),
               core::InputError);
  auto m = study::read_shard_manifest(shard_dirs[0]);
  m.complete = false;
  study::write_shard_manifest(shard_dirs[0], m);
  try {
    study::merge_sweep_shards(merged.string(), shard_dirs);
    FAIL() << "an interrupted shard merged";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupted"), std::string::npos) << e.what();
  }
  m.complete = true;
  m.grid = study::grid_fingerprint("other text", "source", base, axes);
  study::write_shard_manifest(shard_dirs[0], m);
  EXPECT_THROW(study::merge_sweep_shards(merged.string(), shard_dirs), core::InputError);
  EXPECT_EQ(read(merged), read(whole)) << "a refused merge replaced the file";
}

TEST(SweepShards, TheFingerprintSeesEveryPart) {
  const std::vector<study::SweepAxis> axes = {study::parse_axis("run.seed=1,2")};
  const auto f = study::grid_fingerprint("t", "s", {"a=1"}, axes);
  EXPECT_EQ(f.size(), 16u);
  EXPECT_EQ(f, study::grid_fingerprint("t", "s", {"a=1"}, axes));
  EXPECT_NE(f, study::grid_fingerprint("t2", "s", {"a=1"}, axes));
  EXPECT_NE(f, study::grid_fingerprint("t", "s2", {"a=1"}, axes));
  EXPECT_NE(f, study::grid_fingerprint("t", "s", {"a=2"}, axes));
  EXPECT_NE(f, study::grid_fingerprint("t", "s", {"a=1"}, {study::parse_axis("run.seed=1,3")}));
}

}  // namespace
}  // namespace leeway
