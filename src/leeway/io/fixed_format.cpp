#include "leeway/io/fixed_format.hpp"

#include <iterator>

#include <fmt/format.h>

namespace leeway::io {

void append_fixed_fmt(std::string& out, double x, int decimals) {
  fmt::format_to(std::back_inserter(out), "{:.{}f}", x, decimals);
}

}  // namespace leeway::io
