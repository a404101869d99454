#pragma once
// Failures a user sees: bad input (exit 2) and output that cannot be written (exit 4). A run that
// goes bad (exit 3) is not an exception: the simulation returns it with what was recorded.

#include <stdexcept>
#include <string>

namespace leeway::core {

// Bad input: a scenario value, a file, an override. The message names the file, line, key,
// value and the allowed range wherever they are known.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Output that cannot be written: a folder or file, or gnuplot missing or failing. What was
// computed before is already on disk.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace leeway::core
