// A boat with a sail polar of one's own: own_polar.toml is the built-in scenario "course_control"
// with [boat] sail_table = "my_sail.csv", a made-up sail with 85 % of the built-in sail's lift.
// Both scenarios are run to the end with their course controller; the weaker sail must sail
// slower.
//
//   own_polar PATH/own_polar.toml

#include <cstdio>
#include <string>

#include "leeway/core/error.hpp"
#include "leeway/io/scenario_loader.hpp"
#include "leeway/sim/metrics.hpp"
#include "leeway/sim/run_scenario.hpp"
#include "leeway/sim/scenario.hpp"

namespace {

// Runs a scenario (a file, or a built-in one by name) and prints its mean speed over ground;
// a negative speed means the run failed.
double mean_speed(const std::string& scenario) {
  const leeway::sim::Scenario sc = leeway::io::load_scenario(scenario);
  const leeway::sim::ScenarioResult r = leeway::sim::run_scenario(sc);
  if (r.failed) {
    std::printf("%-40s failed at t = %.2f s: %s\n", scenario.c_str(), r.failure_time_s, r.failure.c_str());
    return -1.0;
  }
  const double v = leeway::sim::compute_metrics(r.recording, sc.metrics_from_s).mean_speed_over_ground_mps;
  std::printf("%-40s mean speed over ground %.3f m/s\n", sc.source.c_str(), v);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PATH/own_polar.toml\n", argv[0]);
    return 2;
  }
  double own = 0.0, builtin = 0.0;
  try {
    own = mean_speed(argv[1]);
    builtin = mean_speed("course_control");
  } catch (const leeway::core::InputError& e) {  // the file, line, key and allowed range
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const bool ok = own > 0.0 && builtin > 0.0 && own < builtin;
  std::printf("%s: the weaker sail is %.1f %% %s\n", ok ? "ok" : "FAIL",
              100.0 * (builtin - own) / builtin, own < builtin ? "slower" : "not slower");
  return ok ? 0 : 1;
}
