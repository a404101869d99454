#include "leeway/live/pacer.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace leeway::live {

Pacer::Pacer(double speed, double t0_s, double max_lag_s)
    : speed_(speed), t0_(t0_s), max_lag_(max_lag_s), start_(Clock::now()), base_(start_) {}

Pacer::Clock::time_point Pacer::due(double t_s) const {
  if (!paced()) return Clock::time_point::min();
  return base_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t_s - t0_) / speed_));
}

std::string Pacer::close_minute() {
  if (current_.steps == 0 && current_.slipped_s == 0.0) return {};
  current_.mean_s = current_.steps ? current_sum_ / static_cast<double>(current_.steps) : 0.0;
  minutes_.push_back(current_);
  const LagMinute& m = minutes_.back();
  std::string line = fmt::format("lag in minute {}: mean {:.2f} ms, worst {:.2f} ms over {} steps", m.minute + 1,
                                 m.mean_s * 1e3, m.worst_s * 1e3, m.steps);
  if (m.slipped_s > 0.0)
    line += fmt::format("; CANNOT KEEP UP: fell {:.2f} s behind real time x {:g} (more than live.max_lag_s = {:g} s) "
                        "and slipped", m.slipped_s, speed_, max_lag_);
  current_ = LagMinute{};
  current_sum_ = 0.0;
  return line;
}

std::string Pacer::arrived(double t_s, Clock::time_point now) {
  if (!paced()) return {};
  const long minute = static_cast<long>(wall_s(now) / 60.0);
  std::string line;
  if (minute != current_.minute) {
    line = close_minute();
    current_.minute = minute;
  }
  const double lag = std::max(0.0, std::chrono::duration<double>(now - due(t_s)).count());
  ++current_.steps;
  current_sum_ += lag;
  current_.worst_s = std::max(current_.worst_s, lag);
  ++steps_;
  sum_ += lag;
  worst_ = std::max(worst_, lag);
  if (lag > max_lag_) {
    // Slip: this step becomes on time, and the ones after it are due from here. Said at once the
    // first time in a minute, and in the minute's line.
    if (current_.slipped_s == 0.0)
      line += fmt::format("{}cannot keep up: {:.3f} s behind real time x {:g} (more than live.max_lag_s = {:g} s); "
                          "slipping", line.empty() ? "" : "\n", lag, speed_, max_lag_);
    base_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lag));
    current_.slipped_s += lag;
    slipped_ += lag;
  }
  return line;
}

std::string Pacer::finish(Clock::time_point) {
  if (!paced()) return {};
  return close_minute();
}

}  // namespace leeway::live
