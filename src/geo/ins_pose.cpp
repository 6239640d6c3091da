#include "landmarker/geo/ins_pose.h"

#include "landmarker/core/error.h"
#include "landmarker/geo/pose.h"

#include <fmt/format.h>
#include <GeographicLib/LocalCartesian.hpp>

#include <vector>

namespace landmarker {

PoseConvention ParsePoseConvention(const std::string& name) {
  if (name == "enu") return PoseConvention::kEnu;
  if (name == "kitti_mercator") return PoseConvention::kKittiMercator;
  throw ConfigError(fmt::format("poses.convention: must be enu or kitti_mercator, got '{}'", name));
}

std::string PoseConventionName(PoseConvention convention) {
  return convention == PoseConvention::kEnu ? "enu" : "kitti_mercator";
}

Eigen::Isometry3d MapFromInsFix(const GeoPoint& origin, const InsFix& fix,
                                PoseConvention convention) {
  const Eigen::Matrix3d level_from_body = RotationFromRollPitchYaw(fix.roll, fix.pitch, fix.yaw);
  if (convention == PoseConvention::kKittiMercator) {
    return MakeIsometry(level_from_body, KittiMercatorFromGeodetic(origin, fix.position));
  }
  const GeographicLib::LocalCartesian frame(origin.latitude, origin.longitude, origin.altitude);
  Eigen::Vector3d t;
  std::vector<double> m(9);
  frame.Forward(fix.position.latitude, fix.position.longitude, fix.position.altitude, t.x(), t.y(),
                t.z(), m);
  // GeographicLib: v_origin = M * v_local, M row-major.
  const Eigen::Matrix3d origin_from_level =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
  return MakeIsometry(origin_from_level * level_from_body, t);
}

}  // namespace landmarker
