#include "landmarker/geo/geodetic.h"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

namespace landmarker {
namespace {

constexpr double kMercatorRadius = 6378137.0;  // the devkit's earth radius [m]
constexpr double kDegToRad = M_PI / 180.0;

Eigen::Vector2d MercatorXY(double scale, double latitude, double longitude) {
  const double x = scale * longitude * kDegToRad * kMercatorRadius;
  const double y = scale * kMercatorRadius * std::log(std::tan(M_PI * (90.0 + latitude) / 360.0));
  return {x, y};
}

}  // namespace

Eigen::Vector3d EnuFromGeodetic(const GeoPoint& origin, const GeoPoint& point) {
  const GeographicLib::LocalCartesian frame(origin.latitude, origin.longitude, origin.altitude);
  Eigen::Vector3d enu;
  frame.Forward(point.latitude, point.longitude, point.altitude, enu.x(), enu.y(), enu.z());
  return enu;
}

GeoPoint GeodeticFromEnu(const GeoPoint& origin, const Eigen::Vector3d& enu) {
  const GeographicLib::LocalCartesian frame(origin.latitude, origin.longitude, origin.altitude);
  GeoPoint p;
  frame.Reverse(enu.x(), enu.y(), enu.z(), p.latitude, p.longitude, p.altitude);
  return p;
}

Eigen::Vector3d KittiMercatorFromGeodetic(const GeoPoint& origin, const GeoPoint& point) {
  const double scale = std::cos(origin.latitude * kDegToRad);
  const Eigen::Vector2d xy = MercatorXY(scale, point.latitude, point.longitude) -
                             MercatorXY(scale, origin.latitude, origin.longitude);
  return {xy.x(), xy.y(), point.altitude - origin.altitude};
}

GeoPoint GeodeticFromKittiMercator(const GeoPoint& origin, const Eigen::Vector3d& xyz) {
  const double scale = std::cos(origin.latitude * kDegToRad);
  const Eigen::Vector2d o = MercatorXY(scale, origin.latitude, origin.longitude);
  const double mx = xyz.x() + o.x();
  const double my = xyz.y() + o.y();
  GeoPoint p;
  p.longitude = mx / (scale * kMercatorRadius) / kDegToRad;
  p.latitude = 360.0 * std::atan(std::exp(my / (scale * kMercatorRadius))) / M_PI - 90.0;
  p.altitude = origin.altitude + xyz.z();
  return p;
}

}  // namespace landmarker
