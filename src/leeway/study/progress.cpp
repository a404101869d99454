#include "leeway/study/progress.hpp"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace leeway::study {

std::string format_duration(double s) {
  if (!(s >= 0.0)) s = 0.0;
  if (s < 10.0) return fmt::format("{:.1f} s", s);
  if (s < 60.0) return fmt::format("{:.0f} s", std::floor(s));
  if (s < 3600.0) {
    const long t = std::lround(std::floor(s));
    return fmt::format("{} min {} s", t / 60, t % 60);
  }
  const long m = std::lround(std::floor(s / 60.0));
  return fmt::format("{} h {} min", m / 60, m % 60);
}

std::string format_progress(double done, double total, double elapsed_s, const std::string& unit) {
  std::string left;
  if (done >= total)
    left = "done";
  else if (done > 0.0)
    left = "about " + format_duration(elapsed_s * (total - done) / done) + " left";
  else
    left = "time left unknown";
  return fmt::format("{:.0f}/{:.0f} {}, {} elapsed, {}", std::floor(done), total, unit,
                     format_duration(elapsed_s), left);
}

ProgressLine::ProgressLine(std::string unit, std::FILE* out, double delay_s, double min_interval_s)
    : unit_(std::move(unit)),
      out_(out),
      enabled_(out != nullptr && ::isatty(::fileno(out)) == 1),
      delay_s_(delay_s),
      min_interval_s_(min_interval_s),
      start_(Clock::now()),
      last_(start_) {}

ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::update(double done, double total) {
  if (!enabled_) return;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < delay_s_) return;
  if (shown_ && std::chrono::duration<double>(now - last_).count() < min_interval_s_) return;
  last_ = now;
  const std::string line = format_progress(done, total, elapsed, unit_);
  // Padded to the longest line so far: a shorter line leaves nothing of the previous one.
  width_ = std::max(width_, line.size());
  fmt::print(out_, "\r{:<{}}", line, width_);
  std::fflush(out_);
  shown_ = true;
}

void ProgressLine::clear() {
  if (!shown_) return;
  fmt::print(out_, "\r{:<{}}\r", "", width_);
  std::fflush(out_);
  shown_ = false;
}

}  // namespace leeway::study
