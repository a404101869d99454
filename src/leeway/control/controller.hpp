#pragma once
// The controllers a scenario can pick, as a closed set of parameter types. Each type builds its
// controller; the simulation visits the variant once per run, never per step.

#include <variant>

#include "leeway/control/course_control.hpp"
#include "leeway/control/open_loop.hpp"
#include "leeway/control/pd_heading.hpp"
#include "leeway/control/position_keeping.hpp"

namespace leeway::control {

using ControllerParams =
    std::variant<OpenLoopParams, PdHeadingParams, CourseControlParams, PositionKeepingParams>;

// The controller type built from a parameter type.
template <class P> struct ControllerFor;
template <> struct ControllerFor<OpenLoopParams> { using type = OpenLoop; };
template <> struct ControllerFor<PdHeadingParams> { using type = PdHeading; };
template <> struct ControllerFor<CourseControlParams> { using type = CourseControl; };
template <> struct ControllerFor<PositionKeepingParams> { using type = PositionKeeping; };

}  // namespace leeway::control
