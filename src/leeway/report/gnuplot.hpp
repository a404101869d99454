#pragma once
// Figures: Leeway writes a gnuplot script beside each PNG (so a reader can restyle or rerun it)
// and runs gnuplot on it. The figures of one command are drawn by one gnuplot process (a
// FigureBatch): gnuplot takes 50-100 ms to start, several times what one of our figures costs.

#include <string>
#include <vector>

namespace leeway::report {

// The common head of every script: PNG terminal (cairo), size, font, grid and key style.
std::string png_preamble(const std::string& png_path, int width_px = 1000, int height_px = 700);

// Scripts written now and drawn later, all by one gnuplot process. Each script must set its own
// terminal and output (png_preamble does); gnuplot's `reset` runs before each one, so no
// setting (arrows, objects, multiplot, ranges) leaks from one figure into the next.
class FigureBatch {
 public:
  // Writes `script` to `script_path` (core::OutputError when it cannot) and queues it.
  void add(const std::string& script_path, const std::string& script);
  // Runs `gnuplot -e reset A.gp -e reset B.gp ...` on the scripts queued, in order, and empties
  // the queue. Throws core::OutputError when gnuplot is missing or fails, quoting its exit status
  // and what it said (which names the script and line at fault). Nothing queued: no process.
  void draw();
  std::size_t pending() const { return scripts_.size(); }

 private:
  std::vector<std::string> scripts_;
};

// Writes `script` to `script_path` and runs gnuplot on it alone (a batch of one).
void run_gnuplot(const std::string& script_path, const std::string& script);

// Quotes a string for a gnuplot script (single quotes, embedded ones doubled).
std::string gp_quote(const std::string& s);

}  // namespace leeway::report
