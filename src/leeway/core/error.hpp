#pragma once
// The two kinds of failure a user sees: bad input (exit 2) and a run that went bad (exit 3).

#include <stdexcept>
#include <string>

namespace leeway::core {

// Bad input: a scenario value, a file, an override. The message names the file, line, key,
// value and the allowed range wherever they are known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that went bad: NaN or Inf in the state, capsize, divergence. The message says when and
// why; whatever was recorded before stays available to the caller.
class RunError : public std::runtime_error {
 public:
  RunError(double time_s, const std::string& why)
      : std::runtime_error("run stopped at t = " + std::to_string(time_s) + " s: " + why),
        time_s_(time_s) {}
  double time_s() const { return time_s_; }

 private:
  double time_s_;
};

}  // namespace leeway::core
