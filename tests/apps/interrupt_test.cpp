// Ctrl-C (SIGINT) and SIGTERM stop long work cleanly: what was finished is written, complete,
// the message says the work was interrupted, and the exit code is 130. With stderr not a
// terminal (a file here), no progress line is written.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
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

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::size_t fields(const std::string& csv_line) {
  // No quoted commas in the lines checked here (their messages are empty).
  return static_cast<std::size_t>(std::count(csv_line.begin(), csv_line.end(), ',')) + 1;
}

struct Result {
  int exit_code = -1;
  std::string out, err;
};

class Interrupt : public ::testing::Test {
 protected:
  // Starts `leeway ARGS...` in the temporary folder, stdout and stderr to files; once `ready()`
  // holds (polled; at most a minute, so that a slow sanitizer build gets there too) and then
  // `wait` later, sends `sig` and waits for it to end.
  Result run_and_signal(const std::vector<std::string>& args, int sig, std::chrono::milliseconds wait,
                        const std::function<bool()>& ready = [] { return true; }) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir_.c_str()) != 0) ::_exit(127);
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> argv{const_cast<char*>(LEEWAY_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(LEEWAY_BINARY, argv.data());
      ::_exit(127);
    }
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (!ready() && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(wait);
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  leeway::testing::TempDir tmp_;
  const fs::path& dir_ = tmp_.path();
};

TEST_F(Interrupt, CtrlCOnALongRunWritesCompleteOutputsMarkedInterrupted) {
  // Signalled once the streamed trajectory holds some rows, whatever the build's speed; steady
  // wind, so that a long run costs no gust synthesis and is still going then.
  const auto streamed_rows = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir_ / "o", ec))
      if (e.path().filename().string().rfind(".trajectory.csv", 0) == 0 && fs::file_size(e.path(), ec) > 20000)
        return true;
    return false;
  };
  const Result r = run_and_signal({"run", "course_control", "--set", "run.duration_s=3000", "--set", "wind.gusts=false",
                                   "--out", "o"},
                                  SIGINT, std::chrono::milliseconds(0), streamed_rows);
  ASSERT_EQ(r.exit_code, 130) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "interrupted at t = ")) << r.err;
  EXPECT_FALSE(contains(r.err, "\r")) << "a progress line with stderr not a terminal";
  const auto j = nlohmann::json::parse(slurp(dir_ / "o" / "summary.json"));
  EXPECT_EQ(j["status"], "interrupted");
  const double t = j["final"]["t_s"].get<double>();
  EXPECT_EQ(j["interrupted"]["t_s"].get<double>(), t);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 3000.0);
  const std::string csv = slurp(dir_ / "o" / "trajectory.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  const auto rows = lines(csv);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(fields(rows.back()), fields(rows.front()));
  EXPECT_TRUE(rows.front().rfind("t_s,", 0) == 0) << rows.front();
  // The last row is at the summary's final time (t_s is the first column).
  EXPECT_NEAR(std::stod(rows.back().substr(0, rows.back().find(','))), t, 1e-6) << rows.back();
  // No temporary left behind.
  for (const auto& e : fs::directory_iterator(dir_ / "o"))
    EXPECT_TRUE(e.path().filename() == "summary.json" || e.path().filename() == "trajectory.csv") << e.path();
}

TEST_F(Interrupt, SigtermOnASweepWritesTheRunsFinished) {
  // 10 s: a few hundred of the 2 000 runs of 200 s in a release build (35 ms each), a few in a
  // sanitizer build; so many that no build of today's speed, or several times it, finishes them.
  const Result r = run_and_signal({"sweep", "course_control", "--vary", "run.seed=1:2000:1", "--jobs", "1", "--out", "s"},
                                  SIGTERM, std::chrono::milliseconds(10000));
  ASSERT_EQ(r.exit_code, 130) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "sweep interrupted")) << r.err;
  EXPECT_FALSE(contains(r.err, "\r"));
  const auto rows = lines(slurp(dir_ / "s" / "sweep.csv"));
  ASSERT_GE(rows.size(), 2u) << "no run finished in 10 s";
  EXPECT_LT(rows.size(), 2001u);
  EXPECT_TRUE(contains(r.err, std::to_string(rows.size() - 1) + " of 2000 runs finished")) << r.err;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(fields(rows[i]), fields(rows[0])) << rows[i];
    EXPECT_EQ(rows[i].rfind(std::to_string(i) + ",ok,", 0), 0u) << rows[i];  // seeds 1, 2, ... in order
  }
}

TEST_F(Interrupt, CtrlCOnAReproductionWritesNothingPartial) {
  // Runs of 2 000 s on one core: about 15 s in a release build, so that 0.7 s is well inside
  // it whatever the build's speed (the default 200 s runs now end in under a second).
  const Result r = run_and_signal({"reproduce", "points-of-sail", "--set", "run.duration_s=2000", "--jobs", "1",
                                   "--out", "p"},
                                  SIGINT, std::chrono::milliseconds(700));
  ASSERT_EQ(r.exit_code, 130) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "reproduction interrupted: nothing written to p")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "p" / "points_of_sail.csv"));
}

}  // namespace
