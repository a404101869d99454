#pragma once
// The [geo] section of a scenario: where the simulation's north/east plane lies on the Earth and
// when the run starts. `leeway live` needs it for latitude, longitude and UTC time; the physics
// does not read it.
//
//   [geo]
//   origin_lat_deg = 54.3233     # the plane's origin (north = east = 0), WGS84
//   origin_lon_deg = 10.1394
//   start_utc = "2026-06-21T10:00:00Z"   # UTC at t = 0

#include "leeway/core/param_reader.hpp"

namespace leeway::geo {

struct GeoSettings {
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  double start_epoch_s = 0.0;  // UTC at t = 0, seconds since 1970-01-01T00:00:00Z
};

// Reads [geo]; every key has a default (0 N 0 E, 2000-01-01T00:00:00Z). Throws InputError with the
// file, line, key, value and range. Latitude is kept within +-85 deg: a local plane at a pole is
// of no use to a sailboat, and NMEA longitudes lose meaning there.
GeoSettings read_geo_settings(core::ParamReader& r);

}  // namespace leeway::geo
