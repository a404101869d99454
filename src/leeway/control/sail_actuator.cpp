#include "leeway/control/sail_actuator.hpp"

#include <fmt/format.h>

#include "leeway/boat/melin3dof.hpp"
#include "leeway/core/error.hpp"

namespace leeway::control {

SailActuator read_sail_actuator(core::ParamReader& r, const core::AnyParams& plant) {
  const bool sheeted = plant.get_if<boat::melin3dof::Params>() != nullptr;
  const SailActuator a = r.string("sail_actuator", {"sheet", "boom"}, sheeted ? "sheet" : "boom") == "sheet"
                             ? SailActuator::kSheet
                             : SailActuator::kBoom;
  if (!sheeted && a == SailActuator::kSheet)
    throw core::InputError(fmt::format(
        "{}: controller.sail_actuator = \"sheet\" is not allowed for boat.model = \"{}\": "
        "its boom is set by a servo (give \"boom\")",
        r.where("sail_actuator"), plant.kind));
  return a;
}

}  // namespace leeway::control
