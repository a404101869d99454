// Golden summaries: every built-in scenario, run by the command line as a user runs it
// (`leeway run NAME --out DIR`), must give the summary.json stored in tests/golden/data/NAME.json:
// the same status, the same scenario settings, and the final state and metrics to the tolerance
// below. Only the binary and its output format are used, not the C++ API, so the test survives
// refactoring of the library and fails on any change of behaviour.
//
// Regenerate the goldens after a deliberate change of behaviour with
//   tests/golden/update_golden.sh [path/to/leeway]
// and say in the commit why the numbers moved.
//
// Tolerance. A number x of the golden passes if |x' - x| <= 1e-6 max(|x|, 1 unit) (m, m/s, deg,
// deg/s: the unit of its field), angles compared modulo 360 deg; counts (samples) and integers
// must match exactly, nulls stay null. Why 1e-6:
// - Rounding-level changes must pass (a reordered sum, an FMA contraction, another compiler). A
//   1-ulp change of the initial heading, the wind speed or its direction, or a 1e-12 m start
//   offset, moved the final state of the damped 4-DOF runs (course_control, close_hauled_pd,
//   station_keeping_4dof) by at most 1e-13 relative. position_keeping, a switching controller
//   holding a boat at v ~ 0, amplifies it most: 3e-8 relative (yaw rate), 5e-10 m/s on a surge
//   of 2.6e-4 m/s, 3e-6 deg on the course of a boat moving at 9 mm/s. 1e-6 leaves a margin of 30
//   over the worst of these.
// - Any physics change must fail. The smallest ones tried do: 1e-4 of the 4-DOF boat's mass
//   fails 55 fields of the three 4-DOF scenarios (1e-6 of it still fails station_keeping_4dof's
//   final roll), 1 % of its sway damping d_l22 fails 63; 1e-4 of the 3-DOF boat's friction p2
//   or of its mass p9 fails about 20 fields of position_keeping, its final position moving by
//   1 mm, 300 times the tolerance.
// The floor of 1 unit keeps values that happen to be near zero (an east offset of -0.35 m, a yaw
// rate of 0.01 deg/s) from being held to 1e-6 of themselves: they are held to a micrometre, a
// micro-degree, a micrometre per second.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using leeway::testing::slurp;
using leeway::testing::quote;
using nlohmann::json;

constexpr double kRelative = 1e-6;

const fs::path& golden_dir() {
  static const fs::path dir = fs::path(LEEWAY_SOURCE_DIR) / "tests" / "golden" / "data";
  return dir;
}

// Runs `leeway ARGS` with stdout to `out_file` and stderr to `err_file`; returns the exit code.
int leeway(const std::string& args, const fs::path& out_file, const fs::path& err_file) {
  const std::string cmd = quote(LEEWAY_BINARY) + " " + args + " >" + quote(out_file.string()) +
                          " 2>" + quote(err_file.string());
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + status;
}

std::set<std::string> golden_names() {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(golden_dir(), ec))
    if (e.path().extension() == ".json") names.insert(e.path().stem().string());
  return names;
}

std::string fmt_double(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

// Compares one field; `path` names it in messages ("final.north_m").
void expect_same(const std::string& path, const json& got, const json& want) {
  if (want.is_number_float()) {
    ASSERT_TRUE(got.is_number()) << path << ": golden " << want << ", got " << got;
    const double w = want.get<double>(), g = got.get<double>();
    double diff = g - w;
    const bool angle = path.size() > 4 && path.compare(path.size() - 4, 4, "_deg") == 0;
    if (angle) diff = std::remainder(diff, 360.0);  // 359.9999999 deg and 0.0000001 deg agree
    const double tol = kRelative * std::max(std::abs(w), 1.0);
    EXPECT_LE(std::abs(diff), tol) << path << ": golden " << fmt_double(w) << ", got "
                                   << fmt_double(g) << " (difference " << diff << ", tolerance "
                                   << tol << ")";
  } else if (want.is_object()) {
    ASSERT_TRUE(got.is_object()) << path << ": golden is an object, got " << got;
    for (const auto& [key, value] : want.items()) {
      if (!got.contains(key)) {
        ADD_FAILURE() << path << "." << key << " is missing from the summary";
        continue;
      }
      expect_same(path + "." + key, got.at(key), value);
    }
  } else {
    // integers (samples), strings (status, names), booleans, nulls, arrays (overrides): exactly
    EXPECT_EQ(got, want) << path;
  }
}

// Fields of `got` that the golden does not have: a new output field is not a regression, but the
// golden should be regenerated to guard it too.
void note_new_fields(const std::string& path, const json& got, const json& want) {
  for (const auto& [key, value] : got.items()) {
    if (!want.contains(key)) {
      ::testing::Test::RecordProperty("new_field_" + path + "." + key,
                                      "not in the golden; run tests/golden/update_golden.sh");
      std::cout << "note: " << path << "." << key
                << " is not in the golden; regenerate with tests/golden/update_golden.sh\n";
    } else if (value.is_object() && want.at(key).is_object()) {
      note_new_fields(path + "." + key, value, want.at(key));
    }
  }
}

// Every built-in scenario has a golden, and every golden is of a built-in scenario.
TEST(GoldenSummary, EveryBuiltInScenarioHasAGolden) {
  leeway::testing::TempDir tmp;
  const fs::path out = tmp.path() / "stdout.txt", err = tmp.path() / "stderr.txt";
  ASSERT_EQ(leeway("scenarios", out, err), 0) << slurp(err);
  std::set<std::string> built_in;
  std::istringstream in(slurp(out));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) built_in.insert(line);
  ASSERT_FALSE(built_in.empty());
  EXPECT_EQ(built_in, golden_names())
      << "the built-in scenarios and tests/golden/data/*.json differ: run "
         "tests/golden/update_golden.sh";
}

class GoldenScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenScenario, SummaryMatchesTheGolden) {
  const std::string name = GetParam();
  const json want = json::parse(slurp(golden_dir() / (name + ".json")));
  leeway::testing::TempDir tmp;
  const fs::path run_dir = tmp.path() / name;
  const int code = leeway("run " + quote(name) + " --out " + quote(run_dir.string()),
                          tmp.path() / "stdout.txt", tmp.path() / "stderr.txt");
  ASSERT_TRUE(fs::exists(run_dir / "summary.json"))
      << "exit code " << code << ": " << slurp(tmp.path() / "stderr.txt");
  const json got = json::parse(slurp(run_dir / "summary.json"));

  // The status first: a run that now fails (or now succeeds) is the headline.
  ASSERT_TRUE(want.contains("status"));
  EXPECT_EQ(got.value("status", std::string("(none)")), want.at("status").get<std::string>());
  // exit code 0 for a sound run, 3 for one that went bad (README)
  EXPECT_EQ(code, want.at("status") == "ok" ? 0 : 3) << slurp(tmp.path() / "stderr.txt");

  // The scenario as loaded (name, preset, seed, duration, steps, overrides): the golden is of
  // these settings. Its text is left out: a comment edited in the TOML changes no result.
  json scenario = want.at("scenario");
  scenario.erase("text");
  expect_same("scenario", got.at("scenario"), scenario);

  for (const char* section : {"final", "metrics"}) {
    ASSERT_TRUE(want.contains(section)) << section;
    ASSERT_TRUE(got.contains(section)) << section << " is missing from the summary";
    expect_same(section, got.at(section), want.at(section));
    note_new_fields(section, got.at(section), want.at(section));
  }
}

std::vector<std::string> golden_list() {
  const auto names = golden_names();
  return {names.begin(), names.end()};
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, GoldenScenario, ::testing::ValuesIn(golden_list()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

}  // namespace
