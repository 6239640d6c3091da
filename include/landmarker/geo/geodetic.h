#pragma once
// Geodetic <-> local ENU conversions on the WGS84 ellipsoid (GeographicLib LocalCartesian), and
// the spherical-Mercator projection the KITTI devkit uses for its poses.

#include <Eigen/Core>

namespace landmarker {

/// WGS84 latitude/longitude [deg] and ellipsoidal altitude [m].
struct GeoPoint {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;
};

/// East-north-up coordinates [m] of `point` in the tangent plane at `origin`.
Eigen::Vector3d EnuFromGeodetic(const GeoPoint& origin, const GeoPoint& point);
/// Inverse of EnuFromGeodetic.
GeoPoint GeodeticFromEnu(const GeoPoint& origin, const Eigen::Vector3d& enu);

/// KITTI devkit / pykitti convention: spherical Mercator (R = 6378137 m) scaled by cos(lat0),
/// returned relative to the origin's own Mercator coordinates [m] (x east, y north, z = alt - alt0).
Eigen::Vector3d KittiMercatorFromGeodetic(const GeoPoint& origin, const GeoPoint& point);
/// Inverse of KittiMercatorFromGeodetic.
GeoPoint GeodeticFromKittiMercator(const GeoPoint& origin, const Eigen::Vector3d& xyz);

}  // namespace landmarker
