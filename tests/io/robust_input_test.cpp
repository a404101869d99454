// Malformed input that once crashed Leeway or slipped through (issue 15): deeply nested and
// oversized files and --set values, non-ASCII and control bytes in --set, limits that contradicted
// each other, errors without a place, and huge values echoed in full. Each is refused with an
// InputError (exit 2 from the CLI) whose message names where and what to do.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "leeway/core/error.hpp"
#include "leeway/env/wind.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/run_settings.hpp"
#include "support/input_error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace leeway::io {
namespace {

namespace fs = std::filesystem;
using leeway::testing::slurp;
using leeway::testing::Contains;
using leeway::testing::input_error;
using leeway::testing::TempDir;

// Lines: 1 [wind]  2 speed_10m_mps  3 from_deg  4 (blank)  5 [controller]  6 type  7 sail_deg
constexpr const char* kMinimal =
    "[wind]\n"
    "speed_10m_mps = 6.0\n"
    "from_deg = 90.0\n"
    "\n"
    "[controller]\n"
    "type = \"open_loop\"\n"
    "sail_deg = 30.0\n";

std::string parse_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return input_error([&] { parse_scenario(text, "test.toml", overrides); });
}

std::string repeat(const std::string& part, int n, const std::string& sep = "") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? sep : std::string()) + part;
  return out;
}

struct Cli {
  int exit_code = -1;
  std::string err;
};

// `leeway run FILE --out DIR` in `dir`; the exit code, or 1000 + the status when it did not exit.
Cli run_file(const TempDir& dir, const std::string& file) {
  const fs::path err = dir.path() / "stderr.txt";
  const std::string cmd = "cd '" + dir.path().string() + "' && '" + LEEWAY_BINARY + "' run " + file +
                          " --out out >/dev/null 2>stderr.txt";
  const int status = std::system(cmd.c_str());
  Cli r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
  r.err = slurp(err);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Item 1: nesting and size are bounded before toml++ sees the text (it recursed without limit on
// table headers and dotted keys, and 35 000 levels overflowed the stack: a segmentation fault).

TEST(RobustInput, DeepTableHeaderFileExitsTwoNamingTheLine) {
  TempDir dir;
  dir.write("d.toml", std::string(kMinimal) + "[" + repeat("a", 35000, ".") + "]\n");
  const Cli r = run_file(dir, "d.toml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "d.toml:8: nested more than 32 levels deep"));
}

TEST(RobustInput, DeepArrayOfTablesHeaderFileExitsTwo) {
  TempDir dir;
  dir.write("d.toml", "[[" + repeat("a", 35000, ".") + "]]\n" + kMinimal);
  const Cli r = run_file(dir, "d.toml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "d.toml:1: nested more than 32 levels deep"));
}

TEST(RobustInput, DeepDottedKeyFileExitsTwoNamingTheLine) {
  TempDir dir;
  dir.write("k.toml", std::string(kMinimal) + repeat("a", 35000, ".") + " = 1\n");
  const Cli r = run_file(dir, "k.toml");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "k.toml:8: nested more than 32 levels deep"));
}

// Headers, dotted keys, arrays and inline tables add up; 33 levels are refused, 32 are not
// (toml++ itself would take up to 256 levels of arrays: such a file used to load).
TEST(RobustInput, NestingCountsHeadersKeysArraysAndInlineTablesTogether) {
  const std::string at_limit = "[" + repeat("a", 30, ".") + "]\nb = [1]\n";  // 30 + 1 + 1
  EXPECT_FALSE(Contains(parse_error(std::string(kMinimal) + at_limit), "nested"));
  const std::string msg1 = parse_error(std::string(kMinimal) + "[" + repeat("a", 20, ".") + "]\n\n" +
                                       repeat("b", 13, ".") + " = 1\n");
  EXPECT_TRUE(Contains(msg1, "test.toml:10: nested more than 32 levels deep"));
  const std::string msg2 =
      parse_error(std::string(kMinimal) + "x = " + repeat("[", 20) + repeat("{a = ", 20) + "1" +
                  repeat("}", 20) + repeat("]", 20) + "\n");
  EXPECT_TRUE(Contains(msg2, "test.toml:8: nested more than 32 levels deep"));
  // An array spread over lines keeps its depth from line to line.
  const std::string msg3 =
      parse_error(std::string(kMinimal) + "x = [\n" + repeat("[\n", 40) + repeat("]\n", 40) + "]\n");
  EXPECT_TRUE(Contains(msg3, "nested more than 32 levels deep"));
}

// Brackets, braces and dots in strings and comments are no nesting.
TEST(RobustInput, BracketsInStringsAndCommentsAreNotNesting) {
  const std::string deep = repeat("[{.", 100);
  const std::string text = "# " + deep + "\n[wind] # " + deep +
                           "\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\n"
                           "[controller]\ntype = \"open_loop\"\nsail_deg = 30.0\n"
                           "[\"" + deep + "\"]\nx = '" + deep + "'\ny = \"\"\"\n" + deep + "\n\"\"\"\n" +
                           "z = '''" + deep + "'''\n";
  const std::string msg = parse_error(text);
  EXPECT_FALSE(Contains(msg, "nested"));
  EXPECT_TRUE(Contains(msg, "unknown key"));
}

TEST(RobustInput, FileLargerThanOneMebibyteIsRefused) {
  TempDir dir;
  const std::string path = dir.write("big.toml", std::string(kMinimal) + "# " + std::string(2 << 20, 'x') + "\n");
  const std::string msg = input_error([&] { load_scenario(path); });
  EXPECT_TRUE(Contains(msg, path + ": larger than 1 MiB (1048576 bytes)"));
  // The same text given directly is refused too.
  EXPECT_TRUE(Contains(parse_error(slurp(path)), "test.toml: larger than 1 MiB"));
}

TEST(RobustInput, DeepDottedSetKeyIsRefused) {
  const std::string key = repeat("a", 40, ".");
  const std::string msg = parse_error(kMinimal, {key + "=1"});
  EXPECT_TRUE(Contains(msg, "the key has 40 parts, more than the 32 levels of nesting allowed"));
}

TEST(RobustInput, DeepSetValueIsRefused) {
  const std::string msg1 = parse_error(kMinimal, {"run.x=" + repeat("[", 40) + repeat("]", 40)});
  EXPECT_TRUE(Contains(msg1, "--set run.x=[[[["));
  EXPECT_TRUE(Contains(msg1, "nested more than 32 levels deep"));
  // The key's parts count: 30 of them leave room for two levels of value.
  const std::string key = repeat("a", 30, ".");
  EXPECT_FALSE(Contains(parse_error(kMinimal, {key + "=[[1]]"}), "nested"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {key + "=[[[1]]]"}), "nested more than 32 levels deep"));
  const std::string msg2 = parse_error(kMinimal, {"run.x={" + repeat("a", 40, ".") + " = 1}"});
  EXPECT_TRUE(Contains(msg2, "nested more than 32 levels deep"));
}

TEST(RobustInput, SetLargerThanOneMebibyteIsRefused) {
  const std::string msg = parse_error(kMinimal, {"controller.type=" + std::string(2 << 20, 'a')});
  EXPECT_TRUE(Contains(msg, "larger than 1 MiB"));
  EXPECT_LT(msg.size(), 400u);
}

// ---------------------------------------------------------------------------------------------
// Item 6: one gust-line cap and one duration limit, each checked once, with messages that say
// what to change.

const env::NorsokWindParams& norsok(const sim::Scenario& sc) {
  return std::get<env::NorsokWindParams>(sc.wind);
}

// Without gust_frequencies a 300 000 s run needs 120 000 lines: it used to get 100 000 silently
// (a gust record that changes sign during the run); it is refused with what to do.
TEST(RobustInput, DefaultGustLinesBeyondTheCapAreRefusedSayingWhatToDo) {
  const std::string msg = parse_error(kMinimal, {"run.duration_s=300000"});
  EXPECT_TRUE(Contains(msg, "--set run.duration_s=300000: run.duration_s = 300000 s with "
                            "wind.gust_f_max_hz = 0.4 Hz needs 120000 gust frequency lines"));
  EXPECT_TRUE(Contains(msg, "more than the 100000 Leeway synthesises"));
  EXPECT_TRUE(Contains(msg, "shorten the run to at most 250000 s"));
  EXPECT_TRUE(Contains(msg, "lower wind.gust_f_max_hz to at most 0.333333 Hz"));
  EXPECT_TRUE(Contains(msg, "set wind.gusts = false"));
  // At the cap exactly, and without gusts, the run is fine.
  EXPECT_EQ(norsok(parse_scenario(kMinimal, "test.toml", {"run.duration_s=250000"})).gust_frequencies, 100000);
  EXPECT_NO_THROW(parse_scenario(kMinimal, "test.toml", {"run.duration_s=300000", "wind.gusts=false"}));
}

// Given explicitly, the same run used to be asked for "at least 400000 (up to 100000)".
TEST(RobustInput, ExplicitGustLinesAreNeverAskedForMoreThanTheCap) {
  const std::string msg = parse_error(kMinimal, {"run.duration_s=1e6", "wind.gust_frequencies=100000"});
  EXPECT_FALSE(Contains(msg, "at least 400000"));
  EXPECT_TRUE(Contains(msg, "needs 400000 gust frequency lines"));
  EXPECT_TRUE(Contains(msg, "shorten the run to at most 250000 s"));
  // Below the cap the explicit count is still checked against the run.
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"run.duration_s=3600", "wind.gust_frequencies=1200"}),
                       "give at least 1440 (up to 100000)"));
  // The longest run is within the cap with gusts up to 0.1 Hz.
  EXPECT_EQ(norsok(parse_scenario(kMinimal, "test.toml", {"run.duration_s=1e6", "wind.gust_f_max_hz=0.1",
                                                          "run.record_dt_s=1"}))
                .gust_frequencies,
            100000);
}

// The loader and sim::validate() refuse a run past the same limit, saying the same number.
TEST(RobustInput, DurationLimitIsOneNumberForLoaderAndValidate) {
  EXPECT_EQ(sim::kMaxDurationS, 1e6);
  const std::string loader = parse_error(kMinimal, {"run.duration_s=2e6"});
  EXPECT_TRUE(Contains(loader, "[0.001, 1000000] s"));
  sim::RunSettings s;
  s.duration_s = 2e6;
  const std::string validate = input_error([&] { sim::validate(s); });
  EXPECT_TRUE(Contains(validate, "outside (0, 1000000] s"));
}

// ---------------------------------------------------------------------------------------------
// Items 7 and 9: a --set is one line of plain ASCII, checked before toml++ parses any of it.

TEST(RobustInput, NonAsciiSetIsRefusedBeforeParsing) {
  const std::string msg = parse_error(kMinimal, {"run.seed=\xC3\xA9"});
  EXPECT_TRUE(Contains(msg, "--set run.seed=\xC3\xA9: byte 0xC3 at column 10 is not allowed: a --set "
                            "override is one line of plain ASCII text"));
  // A quoted value is valid TOML: it went through toml++ and past the check entirely.
  const std::string quoted = parse_error(kMinimal, {"controller.type=\"\xC3\xA9\""});
  EXPECT_TRUE(Contains(quoted, "byte 0xC3 at column 18 is not allowed"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"r\xC3\xA9n.seed=1"}), "byte 0xC3 at column 2"));
}

TEST(RobustInput, NewlineOrControlByteInSetIsRefused) {
  const std::string msg = parse_error(kMinimal, {"run.duration_s=20\nbogus = 1"});
  EXPECT_TRUE(Contains(msg, "--set run.duration_s=20\\x0Abogus = 1: "));  // echoed on one line
  EXPECT_TRUE(Contains(msg, "byte 0x0A (a newline) at column 18 is not allowed"));
  EXPECT_TRUE(Contains(msg, "give one --set per key"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"run.duration_s=20\r"}), "byte 0x0D at column 18"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"run.dura\x01tion_s=20"}), "byte 0x01 at column 9"));
  EXPECT_TRUE(Contains(parse_error(kMinimal, {"run.seed=\t1"}), "byte 0x09 (a tab) at column 10"));
}

// ---------------------------------------------------------------------------------------------
// Item 10: errors name where they come from, and long values are shortened.

// The mass matrix is checked once the whole boat is read, and named by where [boat] was written.
TEST(RobustInput, MassMatrixErrorNamesWhereTheBoatWasGiven) {
  const std::string from_set = parse_error(kMinimal, {"boat.I_xz=1e12"});
  EXPECT_TRUE(Contains(from_set, "--set boat.I_xz=1e12: boat parameters: M_RB + M_A is not positive definite"));
  const std::string from_file = parse_error(std::string(kMinimal) + "[boat]\nI_xz = 1e12\n");
  EXPECT_TRUE(Contains(from_file, "test.toml:8:1: boat parameters: M_RB + M_A is not positive definite"));
  EXPECT_TRUE(Contains(from_file, "I_xz = 1000000000000"));
}

TEST(RobustInput, BadKeelTablePathNamesTheUsersKey) {
  const std::string from_set = parse_error(kMinimal, {"boat.keel_table=nope.csv"});
  EXPECT_TRUE(Contains(from_set, "--set boat.keel_table=nope.csv: boat.keel_table = \"nope.csv\""));
  const std::string from_file = parse_error(std::string(kMinimal) + "[boat]\nkeel_table = \"nope.csv\"\n");
  EXPECT_TRUE(Contains(from_file, "test.toml:9:"));
  EXPECT_TRUE(Contains(from_file, "boat.keel_table = \"nope.csv\""));
}

TEST(RobustInput, LongBadValuesAreShortenedInMessages) {
  const std::string word(5000, 'q');
  const std::string from_file =
      parse_error("[wind]\nspeed_10m_mps = 6.0\nfrom_deg = 90.0\n[controller]\ntype = \"" + word + "\"\n");
  EXPECT_TRUE(Contains(from_file, "= \"" + std::string(80, 'q') + "... (5000 bytes)\" is not allowed"));
  EXPECT_LT(from_file.size(), 600u);
  const std::string wrong_type = parse_error(std::string(kMinimal) + "[run]\nduration_s = \"" + word + "\"\n");
  EXPECT_TRUE(Contains(wrong_type, "... (5000 bytes)\" must be a number"));
  EXPECT_LT(wrong_type.size(), 400u);
  const std::string from_set = parse_error(kMinimal, {"controller.type=" + word});
  EXPECT_TRUE(Contains(from_set, "--set controller.type=" + std::string(64, 'q') + "... (5016 bytes)"));
  EXPECT_LT(from_set.size(), 600u);
  const std::string unknown_key = parse_error(std::string(kMinimal) + word + " = 1\n");
  EXPECT_TRUE(Contains(unknown_key, "unknown key 'controller." + std::string(69, 'q') + "... (5011 bytes)'"));
  EXPECT_LT(unknown_key.size(), 400u);
  const std::string data_file = parse_error(kMinimal, {"boat.keel_table=" + word + ".csv"});
  EXPECT_LT(data_file.size(), 800u);
  EXPECT_TRUE(Contains(data_file, "... (5004 bytes)"));
}

}  // namespace
}  // namespace leeway::io
