// The progress line: its text, and that it is written only to a terminal.

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "leeway/study/progress.hpp"

namespace {

using leeway::study::format_duration;
using leeway::study::format_progress;
using leeway::study::ProgressLine;

TEST(Progress, FormatsDoneOfTotalElapsedAndTimeLeft) {
  EXPECT_EQ(format_progress(12, 200, 3.1, "runs"), "12/200 runs, 3.1 s elapsed, about 48 s left");
  EXPECT_EQ(format_progress(0, 200, 0.4, "runs"), "0/200 runs, 0.4 s elapsed, time left unknown");
  EXPECT_EQ(format_progress(200, 200, 51.7, "runs"), "200/200 runs, 51 s elapsed, done");
  EXPECT_EQ(format_progress(120.6, 3000, 2.0, "s simulated"),
            "120/3000 s simulated, 2.0 s elapsed, about 47 s left");
  EXPECT_EQ(format_progress(1, 100, 30, "runs"), "1/100 runs, 30 s elapsed, about 49 min 30 s left");
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(format_duration(0.0), "0.0 s");
  EXPECT_EQ(format_duration(9.94), "9.9 s");
  EXPECT_EQ(format_duration(59.9), "59 s");
  EXPECT_EQ(format_duration(125.0), "2 min 5 s");
  EXPECT_EQ(format_duration(3900.0), "1 h 5 min");
}

TEST(Progress, WritesNothingWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line("runs", f, 0.0, 0.0);
    EXPECT_FALSE(line.enabled());
    line.update(1, 2);
    line.update(2, 2);
  }
  EXPECT_EQ(std::ftell(f), 0L);
  std::fclose(f);
}

TEST(Progress, RewritesOneLineOnATerminalAndClearsIt) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) GTEST_SKIP() << "no pseudo-terminal";
  std::FILE* tty = std::fopen(::ptsname(master), "w");
  ASSERT_NE(tty, nullptr);
  {
    ProgressLine line("runs", tty, 0.0, 0.0);
    ASSERT_TRUE(line.enabled());
    line.update(1, 4);
    line.update(2, 4);
  }
  std::fclose(tty);
  std::string got;
  char buf[512];
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  ::close(master);
  EXPECT_EQ(got.find('\n'), std::string::npos) << got;
  EXPECT_NE(got.find("\r1/4 runs, "), std::string::npos) << got;
  EXPECT_NE(got.find("\r2/4 runs, "), std::string::npos) << got;
  EXPECT_EQ(got.back(), '\r');  // cleared: the next output starts at the left margin
}

TEST(Progress, WaitsBeforeItsFirstLine) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) GTEST_SKIP() << "no pseudo-terminal";
  std::FILE* tty = std::fopen(::ptsname(master), "w");
  ASSERT_NE(tty, nullptr);
  {
    ProgressLine line("runs", tty, 60.0, 0.0);  // work shorter than a minute shows nothing
    line.update(1, 4);
  }
  std::fclose(tty);
  char buf[64];
  ::fcntl(master, F_SETFL, O_NONBLOCK);
  EXPECT_LE(::read(master, buf, sizeof buf), 0);
  ::close(master);
}

}  // namespace
