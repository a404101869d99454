#include "leeway/boat/param_spec.hpp"

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::boat {

void throw_param_out_of_range(const char* key, double shown, const char* unit, double min,
                              double max, const char* meaning) {
  throw core::InputError(
      fmt::format("boat parameter {} = {} {} is outside [{}, {}] ({})", key, shown, unit, min, max, meaning));
}

}  // namespace leeway::boat
