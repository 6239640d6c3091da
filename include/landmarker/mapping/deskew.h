#pragma once
// Moving a LiDAR sweep into the map frame, with per-point motion compensation (deskew): each
// point p measured at time t goes to target_from_lidar(t) * p, so a sweep taken while the car
// moves lands where the surfaces are instead of smeared by speed x sweep time. Without deskew
// every point uses the pose at the scan stamp. Point times come from the dataset
// (PointCloud::time, seconds relative to the stamp; see dataset/point_time.h).

#include "landmarker/core/point_cloud.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <optional>

namespace landmarker {

/// target_from_lidar at a time [ns]; nothing where there is no pose.
using PoseAtTime = std::function<std::optional<Eigen::Isometry3d>(std::int64_t)>;

struct SweepTransformResult {
  PointCloud cloud;         ///< target frame, local to the requested origin
  std::size_t dropped = 0;  ///< points whose time had no pose
  bool deskewed = false;    ///< per-point poses were used
};

/// Transforms `scan` (LiDAR frame, world = scan.origin + point) into the target frame with
/// points stored relative to `target_origin`. With `deskew` and per-point times each point uses
/// its own pose; otherwise all use the pose at `stamp_ns`. Channels are kept (time included).
/// Parallel over points (OpenMP), deterministic.
SweepTransformResult TransformSweep(const PointCloud& scan, std::int64_t stamp_ns,
                                    const PoseAtTime& target_from_lidar_at,
                                    const Eigen::Vector3d& target_origin, bool deskew);

}  // namespace landmarker
