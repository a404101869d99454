// Output files written atomically and checked: a temporary renamed into place, every write,
// flush and close checked (a full disk is simulated by a temporary that is a link to /dev/full),
// the streamed trajectory byte-identical to the one written at the end, invalid UTF-8 in the
// summary replaced, and the folder lock.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "leeway/core/error.hpp"
#include "leeway/io/atomic_file.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/io/summary_json.hpp"
#include "leeway/io/trajectory_csv.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace leeway {
namespace {

namespace fs = std::filesystem;
using leeway::testing::slurp;

// The temporary this process's AtomicFile uses for `path`, made a link to /dev/full: every byte
// written to it is refused with ENOSPC, as on a full disk.
void full_disk_for(const fs::path& path) {
  const fs::path tmp = path.parent_path() / ("." + path.filename().string() + "." + std::to_string(::getpid()) + ".tmp");
  fs::create_symlink("/dev/full", tmp);
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, PublishRenamesIntoPlaceAndLeavesNoTemporary) {
  testing::TempDir dir;
  const fs::path p = dir.path() / "a.txt";
  io::write_file_atomically(p.string(), "hello\n");
  EXPECT_EQ(slurp(p), "hello\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, UnpublishedLeavesThePreviousFileAndNoTemporary) {
  testing::TempDir dir;
  const fs::path p = dir.write("a.txt", "previous\n");
  {
    io::AtomicFile f(p.string());
    f.stream() << "half a new fi";
    EXPECT_EQ(slurp(p), "previous\n");  // nothing of the new file is visible until publish()
  }
  EXPECT_EQ(slurp(p), "previous\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, AFullDiskThrowsAndKeepsThePreviousFile) {
  testing::TempDir dir;
  const fs::path p = dir.write("a.txt", "previous\n");
  full_disk_for(p);
  io::AtomicFile f(p.string());
  f.stream() << "a short text that stays in the stream's buffer until the last flush\n";
  try {
    f.publish();
    FAIL() << "a write to /dev/full was reported as written";
  } catch (const core::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(p), "previous\n");
}

TEST(AtomicFile, AFolderThatDoesNotExistThrows) {
  testing::TempDir dir;
  EXPECT_THROW(io::write_file_atomically((dir.path() / "no" / "a.txt").string(), "x"), core::OutputError);
}

sim::ScenarioResult short_run(bool forces) {
  auto sc = io::load_scenario("course_control",
                              {"run.duration_s=3", std::string("run.record_forces=") + (forces ? "true" : "false")});
  return sim::run_scenario(sc);
}

TEST(OutputWriters, TrajectoryOnAFullDiskThrows) {
  testing::TempDir dir;
  const fs::path p = dir.path() / "trajectory.csv";
  full_disk_for(p);
  EXPECT_THROW(io::write_trajectory_csv(p.string(), short_run(false).recording), core::OutputError);
  EXPECT_FALSE(fs::exists(p));
}

TEST(OutputWriters, SummaryOnAFullDiskThrows) {
  testing::TempDir dir;
  const fs::path p = dir.path() / "summary.json";
  full_disk_for(p);
  EXPECT_THROW(io::write_json(p.string(), nlohmann::ordered_json{{"a", 1}}), core::OutputError);
  EXPECT_FALSE(fs::exists(p));
}

// The writer `leeway run` streams with gives the bytes write_trajectory_csv gives at the end.
TEST(TrajectoryCsvWriter, StreamsTheSameBytesAsTheRecording) {
  for (const bool forces : {false, true}) {
    auto sc = io::load_scenario("course_control",
                                {"run.duration_s=3", std::string("run.record_forces=") + (forces ? "true" : "false")});
    std::ostringstream streamed, batch;
    io::TrajectoryCsvWriter writer(streamed, sc.record_forces);
    const auto r = sim::run_scenario(sc, &writer);
    writer.finish();
    io::write_trajectory_csv(batch, r.recording);
    EXPECT_EQ(writer.rows(), r.recording.rows.size());
    EXPECT_EQ(streamed.str(), batch.str()) << "forces " << forces;
  }
}

TEST(TrajectoryCsvWriter, ARunWithNoRowStillGetsTheHeader) {
  std::ostringstream out;
  io::TrajectoryCsvWriter writer(out, false);
  writer.finish();
  EXPECT_EQ(out.str(), io::trajectory_header() + "\n");
}

// A file name that is not UTF-8 ends up in summary.json's scenario.source: replaced, not refused.
TEST(SummaryJson, InvalidUtf8IsReplacedNotRefused) {
  nlohmann::ordered_json j = {{"source", "bad\xff.toml"}};
  std::string text;
  ASSERT_NO_THROW(text = io::json_text(j));
  const auto back = nlohmann::json::parse(text);
  EXPECT_EQ(back["source"].get<std::string>(), "bad\xEF\xBF\xBD.toml");
  // Valid text is untouched.
  EXPECT_EQ(io::json_text(nlohmann::ordered_json{{"a", "b\xC3\xA9"}}), "{\n  \"a\": \"b\xC3\xA9\"\n}\n");
}

TEST(FolderLock, ASecondLockOnTheSameFolderIsRefusedUntilTheFirstGoes) {
  testing::TempDir dir;
  {
    const io::FolderLock first(dir.path().string());
    try {
      const io::FolderLock second(dir.path().string());
      FAIL() << "two locks on one folder";
    } catch (const core::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("another leeway run"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(io::FolderLock again(dir.path().string()));
  EXPECT_EQ(entries(dir.path()), 0u);  // the lock leaves no file behind
}

TEST(RemoveStaleTemporaries, RemovesOnlyTheNamedFilesTemporaries) {
  testing::TempDir dir;
  dir.write(".trajectory.csv.123.tmp", "stale");
  dir.write("trajectory.csv", "kept");
  dir.write(".summary.json.123.tmp", "other file's");
  io::remove_stale_temporaries(dir.path().string(), "trajectory.csv");
  EXPECT_FALSE(fs::exists(dir.path() / ".trajectory.csv.123.tmp"));
  EXPECT_TRUE(fs::exists(dir.path() / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / ".summary.json.123.tmp"));
}

}  // namespace
}  // namespace leeway
