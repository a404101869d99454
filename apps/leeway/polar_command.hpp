#pragma once
// leeway polar: registration of the subcommand and its body (apps/leeway/polar_command.cpp).

#include <CLI/CLI.hpp>

#include "leeway/sim/progress.hpp"

namespace leeway::cli {

struct PolarOptions {
  std::string scenario = "fresh_breeze_dsyhs";
  std::vector<std::string> overrides;
  std::vector<double> tws_kn{4, 6, 8, 12, 16};
  std::vector<double> twa_deg;  // empty: 30..180 step 5
  std::string out_dir = "out";
  unsigned jobs = 0;
};

// Adds `polar` to `app`, its options written into `o`.
CLI::App* add_polar_command(CLI::App& app, PolarOptions& o);

// Computes and writes the polar; returns the exit code (0, or 3 when points failed).
int polar_command(const PolarOptions& o, const sim::Progress* progress);

}  // namespace leeway::cli
