#include "leeway/geo/local_frame.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <GeographicLib/LocalCartesian.hpp>

namespace leeway::geo {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalFrame::LocalFrame(double origin_lat_deg, double origin_lon_deg) : origin_{origin_lat_deg, origin_lon_deg} {
  if (!(std::abs(origin_lat_deg) <= 90.0) || !(std::abs(origin_lon_deg) <= 180.0))
    throw std::invalid_argument("geo::LocalFrame: origin " + std::to_string(origin_lat_deg) + ", " +
                                std::to_string(origin_lon_deg) +
                                " deg is outside latitude [-90, 90] / longitude [-180, 180]");
  impl_ = std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin_lat_deg, origin_lon_deg, 0.0)});
}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other)
    : impl_(std::make_unique<Impl>(*other.impl_)), origin_(other.origin_) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  if (this != &other) {
    impl_ = std::make_unique<Impl>(*other.impl_);
    origin_ = other.origin_;
  }
  return *this;
}

LatLon LocalFrame::to_geodetic(double north_m, double east_m) const {
  // LocalCartesian is east, north, up. The sea surface is the tangent plane only near the
  // origin (it drops 7.8 cm at 1 km); the boat stays on the plane, so z = 0 there, and the
  // height above the ellipsoid that Reverse returns is dropped.
  double lat = 0.0, lon = 0.0, h = 0.0;
  impl_->lc.Reverse(east_m, north_m, 0.0, lat, lon, h);
  return {lat, lon};
}

NorthEast LocalFrame::to_local(double lat_deg, double lon_deg) const {
  // The inverse of to_geodetic: the point of the plane whose normal to the ellipsoid goes through
  // (lat, lon). It lies at the height h above the ellipsoid that to_geodetic drops, so a few fixed
  // point steps find it (h is quadratic in the distance: each step gains ~d^2 / R^2, 1e-5 at 20 km).
  double x = 0.0, y = 0.0, z = 0.0, h = 0.0;
  impl_->lc.Forward(lat_deg, lon_deg, h, x, y, z);
  for (int i = 0; i < 4; ++i) {
    double lat = 0.0, lon = 0.0;
    impl_->lc.Reverse(x, y, 0.0, lat, lon, h);
    impl_->lc.Forward(lat_deg, lon_deg, h, x, y, z);
  }
  return {y, x};
}

}  // namespace leeway::geo
