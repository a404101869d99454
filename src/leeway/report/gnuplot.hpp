#pragma once
// Figures: Leeway writes a gnuplot script beside each PNG (so a reader can restyle or rerun it)
// and runs gnuplot on it.

#include <string>

namespace leeway::report {

// The common head of every script: PNG terminal (cairo), size, font, grid and key style.
std::string png_preamble(const std::string& png_path, int width_px = 1000, int height_px = 700);

// Writes `script` to `script_path` and runs `gnuplot script_path`. Throws core::OutputError when
// gnuplot is missing or fails, quoting its exit status and what it said.
void run_gnuplot(const std::string& script_path, const std::string& script);

// Quotes a string for a gnuplot script (single quotes, embedded ones doubled).
std::string gp_quote(const std::string& s);

}  // namespace leeway::report
