#pragma once
// GNSS/INS fixes (KITTI OXTS, a rig's GNSS file) to poses of the INS body in a local map frame.
// Two conventions: "enu" (default) is the WGS84 tangent plane at the origin (GeographicLib
// LocalCartesian), with each fix's local east-north-up axes rotated into the origin's axes;
// "kitti_mercator" reproduces the KITTI devkit / pykitti poses (spherical Mercator scaled by
// cos(lat0), z = alt - alt0, rotation used as is).

#include "landmarker/geo/geodetic.h"

#include <Eigen/Geometry>

#include <string>

namespace landmarker {

enum class PoseConvention { kEnu, kKittiMercator };

/// "enu" or "kitti_mercator"; throws ConfigError otherwise.
PoseConvention ParsePoseConvention(const std::string& name);
std::string PoseConventionName(PoseConvention convention);

/// One GNSS/INS fix: position and attitude of the body (x forward, y left, z up).
struct InsFix {
  GeoPoint position;
  double roll = 0.0;   ///< about x [rad]
  double pitch = 0.0;  ///< about y [rad]
  double yaw = 0.0;    ///< about z, 0 = east, counter-clockwise [rad]
};

/// map_from_body for `fix`, the map frame being the convention's local frame at `origin`.
/// Rotation: Rz(yaw) Ry(pitch) Rx(roll) in the fix's local level frame (for "enu" then rotated
/// into the origin's tangent plane, which differs by the meridian convergence, ~0.01 deg/km).
Eigen::Isometry3d MapFromInsFix(const GeoPoint& origin, const InsFix& fix,
                                PoseConvention convention);

}  // namespace landmarker
