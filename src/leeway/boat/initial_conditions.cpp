#include "leeway/boat/initial_conditions.hpp"

#include <cmath>

#include <fmt/format.h>

#include "leeway/core/angles.hpp"
#include "leeway/core/error.hpp"

namespace leeway::boat {

void check_actuator_start(double rudder_rad, double rudder_limit_rad, double sail_rad,
                          double sail_limit_rad, const char* rudder_limit_key,
                          const char* sail_limit_key) {
  const auto check = [](double v, double limit, const char* key, const char* limit_key) {
    if (std::abs(v) > limit + 1e-12)
      throw core::InputError(fmt::format("initial.{} = {:g} is outside the boat's range [-{:g}, {:g}] (boat.{})",
                                         key, core::rad2deg(v), core::rad2deg(limit),
                                         core::rad2deg(limit), limit_key));
  };
  check(rudder_rad, rudder_limit_rad, "rudder_deg", rudder_limit_key);
  check(sail_rad, sail_limit_rad, "sail_deg", sail_limit_key);
}

}  // namespace leeway::boat
