#pragma once
// `leeway live [SCENARIO]`: the scenario run in real time (or a multiple of it), served as NMEA
// 0183 and steered from outside (src/leeway/live/). Stopped by the flag (SIGINT, SIGTERM), it
// writes DIR/trajectory.csv and DIR/summary.json complete, as `leeway run` does.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

namespace leeway::app {

struct LiveOptions {
  std::string scenario = "live_harbour";
  std::vector<std::string> overrides;
  std::string out_dir = "out";
  std::optional<double> speed;  // replaces live.speed; 0: as fast as possible
};

// Returns the exit code: 0 finished, 3 the run failed, 130 stopped by the flag. Throws
// core::InputError / core::OutputError as `leeway run` does.
int live_command(const LiveOptions& options, const std::atomic<bool>& stop);

}  // namespace leeway::app
