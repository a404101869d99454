#pragma once
// A scenario's [mission] section to mission::Mission (docs/missions.md, "The [mission] section"):
// the task, its legs, station or area, each value checked like the rest of the scenario (file,
// line and column, dotted key, value, what is allowed), unknown keys and keys of another task
// refused, and the task's geometry validated (a fleet race starts and finishes on a line, ...).

#include "leeway/io/toml_reader.hpp"
#include "leeway/mission/mission.hpp"

namespace leeway::io {

// Reads [mission] from the scenario's root table `scenario`; a scenario without one gets
// Task::kNone. A point given as lat_deg/lon_deg is placed on the plane through the scenario's
// [geo] origin (geo::read_geo_settings, read only then); without origin_lat_deg and
// origin_lon_deg in [geo] such a point is an error naming its key. Throws core::InputError.
mission::Mission read_mission(TomlReader& scenario);

}  // namespace leeway::io
