#pragma once
// How a reproduction runs and draws: its runs on every core, its figures drawn or not, and by
// whom (one gnuplot process for all the figures of a command).

namespace leeway::report {
class FigureBatch;
}

namespace leeway::study {

struct ReproductionOptions {
  // Runs in parallel (0: one per core). The runs are independent and deterministic from their
  // own seeds and land in slots by index: every output is the same for any number.
  unsigned jobs = 0;
  // false (--no-figures): no figures/ folder at all, neither PNGs nor their scripts and data.
  bool figures = true;
  // Where the figures are queued, for the caller to draw them all with one gnuplot process;
  // null: the reproduction draws its own before it returns.
  report::FigureBatch* batch = nullptr;
};

}  // namespace leeway::study
