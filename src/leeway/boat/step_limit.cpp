#include "leeway/boat/step_limit.hpp"

#include <fmt/format.h>

#include "leeway/core/error.hpp"

namespace leeway::boat {

void check_step(const StepLimit& limit, double dt_s) {
  if (dt_s > limit.max_dt_s)
    throw core::InputError(fmt::format(
        "run.dt_s = {} s is too large for this boat: its fastest mode is the {}, and RK4 is "
        "stable only for dt below {} / |lambda| = {:.3g} s: give run.dt_s <= {:.3g} (a whole "
        "divisor of the control and record periods)",
        dt_s, limit.mode, kRk4StabilityBound, limit.max_dt_s, limit.max_dt_s));
}

}  // namespace leeway::boat
