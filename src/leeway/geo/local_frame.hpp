#pragma once
// The simulation's flat north/east plane tied to the Earth: a local tangent plane at an origin
// (latitude, longitude on the WGS84 ellipsoid, height 0), so that positions can be given to a GPS
// receiver, a chart plotter or a mission as latitude and longitude. GeographicLib's LocalCartesian
// does the conversion; it stays out of this header, so that code built against an installed Leeway
// needs no GeographicLib headers.

#include <memory>

namespace leeway::geo {

struct LatLon {
  double lat_deg = 0.0;  // + north, WGS84
  double lon_deg = 0.0;  // + east
};

struct NorthEast {
  double north_m = 0.0;
  double east_m = 0.0;
};

class LocalFrame {
 public:
  // Throws std::invalid_argument for a latitude outside [-90, 90] or a longitude outside
  // [-180, 180] (or not finite).
  LocalFrame(double origin_lat_deg, double origin_lon_deg);
  ~LocalFrame();
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);

  // A point of the plane (height 0 above the ellipsoid at the origin's tangent plane) as latitude
  // and longitude.
  LatLon to_geodetic(double north_m, double east_m) const;
  // Latitude and longitude (height 0) to the plane.
  NorthEast to_local(double lat_deg, double lon_deg) const;
  LatLon origin() const { return origin_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LatLon origin_;
};

}  // namespace leeway::geo
