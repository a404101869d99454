#pragma once
// Simulated time against the wall clock: where a control step is due in real time (at a multiple
// `speed` of it), and how late the loop got there, as mean and worst lag per minute of wall time.
// A loop more than max_lag_s late does not race to catch up (that would burst the sentences): it
// slips, moving its time base, and the slip is counted and reported.

#include <chrono>
#include <string>
#include <vector>

namespace leeway::live {

struct LagMinute {
  long minute = 0;        // of wall time since the start (0: the first)
  long steps = 0;
  double mean_s = 0.0;
  double worst_s = 0.0;
  double slipped_s = 0.0;  // the time base moved by this much in the minute
};

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  // `speed` 0: as fast as possible (nothing is due, no lag).
  Pacer(double speed, double t0_s, double max_lag_s);

  bool paced() const { return speed_ > 0.0; }
  // When simulated time t_s is due.
  Clock::time_point due(double t_s) const;
  // The step of t_s ran its control at `now`: records the lag, slips past a late one. Returns
  // log lines ('\n' between two): a minute that closed (its statistics, and whether the loop kept
  // up), the first slip of a minute; else "".
  std::string arrived(double t_s, Clock::time_point now);
  // Closes the last, partial minute (its log line, or "").
  std::string finish(Clock::time_point now);

  const std::vector<LagMinute>& minutes() const { return minutes_; }
  double worst_s() const { return worst_; }
  double mean_s() const { return steps_ ? sum_ / static_cast<double>(steps_) : 0.0; }
  double slipped_s() const { return slipped_; }
  bool kept_up() const { return slipped_ == 0.0; }
  double wall_s(Clock::time_point now) const { return std::chrono::duration<double>(now - start_).count(); }

 private:
  std::string close_minute();

  double speed_, t0_, max_lag_;
  Clock::time_point start_, base_;
  LagMinute current_;
  double current_sum_ = 0.0;
  std::vector<LagMinute> minutes_;
  double worst_ = 0.0, sum_ = 0.0, slipped_ = 0.0;
  long steps_ = 0;
};

}  // namespace leeway::live
