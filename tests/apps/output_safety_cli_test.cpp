// `leeway run` and `leeway sweep` outputs under kill -9, concurrent runs, a full disk, names that
// are not UTF-8, and ranges too large to count: the summary is present only beside the complete
// trajectory it describes, a folder takes one run at a time, and every failure is reported.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using leeway::testing::slurp;
using leeway::testing::quote;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

struct Result {
  int exit_code = -1;
  std::string out, err;
};

class OutputSafety : public ::testing::Test {
 protected:
  // Runs `PREFIX leeway ARGS` through sh from the temporary folder.
  Result leeway(const std::string& args, const std::string& prefix = "") {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd " + quote(dir_.string()) + " && " + prefix + quote(LEEWAY_BINARY) + " " + args +
                            " >" + quote(out.string()) + " 2>" + quote(err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  // Starts `leeway ARGS...` in the temporary folder, its output discarded; returns its pid.
  pid_t start(const std::vector<std::string>& args) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir_.c_str()) != 0) ::_exit(127);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      std::vector<char*> argv{const_cast<char*>(LEEWAY_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(LEEWAY_BINARY, argv.data());
      ::_exit(127);
    }
    return pid;
  }

  leeway::testing::TempDir tmp_;
  const fs::path& dir_ = tmp_.path();
};

std::vector<std::string> run_args(int duration_s, const std::string& out) {
  return {"run", "course_control", "--set", "run.duration_s=" + std::to_string(duration_s), "--out", out};
}

std::string run_line(int duration_s, const std::string& out) {
  std::string s;
  for (const auto& a : run_args(duration_s, out)) s += quote(a) + " ";
  return s;
}

// kill -9 at many moments of a run into a folder that holds a previous complete run: whenever
// summary.json is there, it and trajectory.csv are byte for byte one complete run's outputs, the
// previous one or the new one; never a cut trajectory beside a summary.
TEST_F(OutputSafety, KillNineLeavesThePreviousOrTheNewCompleteOutputs) {
  constexpr int kOld = 5, kNew = 600;
  std::map<int, std::pair<std::string, std::string>> complete;  // duration -> (trajectory, summary)
  for (const int d : {kOld, kNew}) {
    const std::string ref = "ref" + std::to_string(d);
    ASSERT_EQ(leeway(run_line(d, ref)).exit_code, 0);
    complete[d] = {slurp(dir_ / ref / "trajectory.csv"), slurp(dir_ / ref / "summary.json")};
  }
  ASSERT_EQ(leeway(run_line(kOld, "o")).exit_code, 0);
  int saw_old = 0, saw_new = 0, saw_none = 0;
  for (const int delay_ms : {0, 5, 20, 50, 100, 150, 200, 300, 400, 600, 800, 1000, 1300, 1700, 2500}) {
    const pid_t pid = start(run_args(kNew, "o"));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const fs::path summary = dir_ / "o" / "summary.json", trajectory = dir_ / "o" / "trajectory.csv";
    if (!fs::exists(summary)) {
      ++saw_none;  // no summary: nothing is presented as complete
      continue;
    }
    const std::string s = slurp(summary);
    const auto j = nlohmann::json::parse(s, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "a summary.json that is not JSON after a kill at " << delay_ms << " ms";
    const int d = static_cast<int>(j["scenario"]["duration_s"].get<double>());
    ASSERT_TRUE(complete.count(d)) << d;
    EXPECT_EQ(s, complete[d].second) << "kill at " << delay_ms << " ms";
    EXPECT_TRUE(slurp(trajectory) == complete[d].first)
        << "summary.json of the " << d << " s run beside another trajectory.csv (" << fs::file_size(trajectory)
        << " bytes, complete: " << complete[d].first.size() << "), kill at " << delay_ms << " ms";
    (d == kOld ? saw_old : saw_new)++;
  }
  // The moment trajectory.csv changes (a writer has started on it, or a new one was renamed into
  // place), kill -9 at once: the window in which a file written in place is cut beside the old
  // summary.
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(leeway(run_line(kOld, "o")).exit_code, 0);
    const pid_t pid = start(run_args(kNew, "o"));
    const fs::path trajectory = dir_ / "o" / "trajectory.csv";
    const auto old_size = complete[kOld].first.size();
    std::error_code ec;
    for (int polls = 0; polls < 2000000; ++polls) {
      const auto size = fs::file_size(trajectory, ec);
      if (ec || size != old_size) break;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    const fs::path summary = dir_ / "o" / "summary.json";
    if (!fs::exists(summary)) {
      ++saw_none;
      continue;
    }
    const std::string s = slurp(summary);
    const auto j = nlohmann::json::parse(s, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << "a summary.json that is not JSON after a kill as trajectory.csv changed";
    const int d = static_cast<int>(j["scenario"]["duration_s"].get<double>());
    ASSERT_TRUE(complete.count(d)) << d;
    EXPECT_EQ(s, complete[d].second);
    EXPECT_TRUE(slurp(trajectory) == complete[d].first)
        << "summary.json of the " << d << " s run beside another trajectory.csv (" << fs::file_size(trajectory, ec)
        << " bytes, complete: " << complete[d].first.size() << "), kill as trajectory.csv changed";
    (d == kOld ? saw_old : saw_new)++;
  }
  std::cout << "kills: previous outputs " << saw_old << ", new outputs " << saw_new << ", no summary " << saw_none
            << "\n";
  // A run that completes after the kills cleans up what they left.
  ASSERT_EQ(leeway(run_line(kOld, "o")).exit_code, 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "o")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"summary.json", "trajectory.csv"}));
}

// While one run writes into a folder, a second one into it exits 4 and says why; the first is
// left alone.
TEST_F(OutputSafety, ASecondRunIntoABusyFolderExitsFour) {
  const pid_t pid = start(run_args(20000, "o"));
  // The first run holds the lock from before it creates its temporary trajectory.
  const fs::path tmp = dir_ / "o" / (".trajectory.csv." + std::to_string(pid) + ".tmp");
  for (int i = 0; i < 200 && !fs::exists(tmp); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const bool started = fs::exists(tmp);
  const Result r = leeway(run_line(5, "o"));
  const Result s = leeway("sweep course_control --vary run.seed=1,2 --set run.duration_s=2 --out o");
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  EXPECT_TRUE(started) << "no temporary trajectory from the first run";
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "another leeway run is writing to this folder")) << r.err;
  EXPECT_EQ(s.exit_code, 4) << s.out << s.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "sweep.csv"));
  // Once the first is gone, the folder takes a run again.
  EXPECT_EQ(leeway(run_line(5, "o")).exit_code, 0);
}

// A full disk under trajectory.csv (its temporary is made a link to /dev/full; sh's pid is the
// pid leeway runs as after exec): exit 4 naming trajectory.csv, and no output presented.
TEST_F(OutputSafety, AFullDiskUnderTheTrajectoryExitsFour) {
  fs::create_directories(dir_ / "o");
  const Result r = leeway("run course_control --set run.duration_s=20 --out o",
                          "sh -c 'ln -s /dev/full o/.trajectory.csv.$$.tmp && exec \"$0\" \"$@\"' ");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "trajectory.csv")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

TEST_F(OutputSafety, AFullDiskUnderSweepCsvExitsFour) {
  fs::create_directories(dir_ / "s");
  const Result r = leeway("sweep course_control --vary run.seed=1,2 --set run.duration_s=2 --out s",
                          "sh -c 'ln -s /dev/full s/.sweep.csv.$$.tmp && exec \"$0\" \"$@\"' ");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "sweep.csv")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s" / "sweep.csv"));
}

// A run that goes bad (exit 3) still writes both files completely.
TEST_F(OutputSafety, AFailedRunWritesBothFilesCompletely) {
  const Result r = leeway("run close_hauled_pd --set run.duration_s=20 --set run.metrics_from_s=10 "
                          "--set wind.speed_10m_mps=40 --set controller.sail_deg=0 --out o");
  ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
  const auto j = nlohmann::json::parse(slurp(dir_ / "o" / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  const std::string csv = slurp(dir_ / "o" / "trajectory.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1);
}

// A scenario file whose name is not UTF-8: the run succeeds and summary.json is valid JSON with
// U+FFFD for the bad byte.
TEST_F(OutputSafety, AFileNameThatIsNotUtf8RunsAndIsReplacedInTheSummary) {
  const std::string name = "bad\xff.toml";
  tmp_.write(name, slurp(fs::path(LEEWAY_SOURCE_DIR) / "scenarios" / "course_control.toml"));
  const Result r = leeway("run " + quote(name) + " --set run.duration_s=5 --set run.metrics_from_s=0 --out u");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(slurp(dir_ / "u" / "summary.json"));
  EXPECT_TRUE(contains(j["scenario"]["source"].get<std::string>(), "bad\xEF\xBF\xBD.toml"))
      << j["scenario"]["source"];
}

// A range whose count overflows any integer is refused, not run as nothing.
TEST_F(OutputSafety, ASweepRangeTooLargeToCountExitsTwo) {
  for (const std::string range : {"0:1e20:1", "0:1e300:1e-300"}) {
    const Result r = leeway("sweep course_control --vary run.seed=" + range + " --out s");
    EXPECT_EQ(r.exit_code, 2) << range << ": " << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "more than 100000 values")) << r.err;
  }
}

// A combination the boat refuses: exit 2 with the first refused combination and the count on
// stderr, not only in sweep.csv.
TEST_F(OutputSafety, ARefusedSweepCombinationIsNamedOnStderr) {
  const Result r = leeway("sweep course_control --set run.duration_s=2 --vary initial.rudder_deg=0,50,60 --out s");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "2 of 3 combinations refused")) << r.err;
  EXPECT_TRUE(contains(r.err, "initial.rudder_deg=50")) << r.err;
  EXPECT_TRUE(contains(r.err, "initial.rudder_deg = 50")) << r.err;
}

}  // namespace
