#pragma once
// The progress line of long work on a terminal: "12/200 runs, 3.1 s elapsed, about 48 s left",
// rewritten in place on stderr with '\r' a few times a second. Nothing at all when stderr is not
// a terminal, so files, pipes, tests and CI see the same bytes as without it.

#include <chrono>
#include <cstdio>
#include <string>

namespace leeway::study {

// "12/200 runs, 3.1 s elapsed, about 48 s left"; `unit` follows the counts ("runs",
// "s simulated"). Done and total print as whole numbers; the time left is elapsed times what
// remains over what is done ("time left unknown" before anything is done, "done" at the end).
// Times of a minute or more print as "2 min 5 s", of an hour or more as "1 h 5 min".
std::string format_progress(double done, double total, double elapsed_s, const std::string& unit);

// A duration as format_progress writes it: "3.1 s", "48 s", "2 min 5 s", "1 h 5 min".
std::string format_duration(double seconds);

// Rewrites one line on `out` (stderr by default) as update() is called: at most every
// `min_interval_s` and not before `delay_s` have passed (work shorter than that shows nothing),
// and only when `out` is a terminal. clear() (and the destructor) erase the line if one was
// shown, so that what follows starts at the left margin. update() may be called from one thread
// at a time.
class ProgressLine {
 public:
  explicit ProgressLine(std::string unit, std::FILE* out = stderr, double delay_s = 1.0,
                        double min_interval_s = 0.25);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void update(double done, double total);
  void clear();
  bool enabled() const { return enabled_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::string unit_;
  std::FILE* out_;
  bool enabled_;
  double delay_s_, min_interval_s_;
  Clock::time_point start_, last_;
  bool shown_ = false;
  std::size_t width_ = 0;
};

}  // namespace leeway::study
