#pragma once
// leeway mission: registration of the subcommand and its body (apps/leeway/mission_command.cpp).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "leeway/sim/progress.hpp"

namespace leeway::cli {

struct MissionOptions {
  std::vector<std::string> tasks;  // empty: all
  std::vector<std::string> overrides;
  int seeds = 8;
  std::string out_dir = "out";
  unsigned jobs = 0;
  bool no_figures = false;
};

// Adds `mission` to `app`, its options written into `o`.
CLI::App* add_mission_command(CLI::App& app, MissionOptions& o);

// Runs the benchmark and writes it; returns the exit code (0, or 3 when runs failed).
int mission_command(const MissionOptions& o, const sim::Progress* progress);

}  // namespace leeway::cli
