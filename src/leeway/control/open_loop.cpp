#include "leeway/control/open_loop.hpp"

namespace leeway::control {

OpenLoopParams read_open_loop_params(core::ParamReader& r) {
  OpenLoopParams c;
  c.rudder_rad = r.degrees("rudder_deg", -90, 90, 0.0);
  c.sail_rad = r.degrees("sail_deg", -180, 180, 0.0);
  return c;
}

}  // namespace leeway::control
