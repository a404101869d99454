#include "leeway/geo/geo_settings.hpp"

#include <fmt/format.h>

#include "leeway/core/error.hpp"
#include "leeway/geo/utc_time.hpp"

namespace leeway::geo {

GeoSettings read_geo_settings(core::ParamReader& r) {
  GeoSettings g;
  g.origin_lat_deg = r.number("origin_lat_deg", -85.0, 85.0, "deg", 0.0);
  g.origin_lon_deg = r.number("origin_lon_deg", -180.0, 180.0, "deg", 0.0);
  const std::string start = r.string("start_utc", {}, "2000-01-01T00:00:00Z");
  const auto epoch = parse_utc(start);
  if (!epoch)
    throw core::InputError(fmt::format("{}: {} = \"{}\" is not a UTC time: expected YYYY-MM-DDTHH:MM:SSZ "
                                       "(optionally with fractional seconds) between 1970 and 2099",
                                       r.where("start_utc"), r.dotted("start_utc"), start));
  g.start_epoch_s = *epoch;
  r.reject_unknown();
  return g;
}

}  // namespace leeway::geo
