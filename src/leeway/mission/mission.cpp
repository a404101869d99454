#include "leeway/mission/mission.hpp"

namespace leeway::mission {

const char* to_string(Task t) {
  switch (t) {
    case Task::kNone: return "none";
    case Task::kRoute: return "route";
    case Task::kFleetRace: return "fleet_race";
    case Task::kUpwindBeat: return "upwind_beat";
    case Task::kStationKeeping: return "station_keeping";
    case Task::kAreaScanning: return "area_scanning";
  }
  return "?";
}

}  // namespace leeway::mission
