#pragma once
// Whether the LiDAR saw a landmark's top. A vehicle's LiDAR looks only a little upwards (the
// HDL-64E +2 deg), so a lamp post or a crown higher than that at every distance the drive passed
// it is in the map only up to where the scans stopped: its masks end there, not at the object's
// top, and a user training on them may want to ignore the image above them. The answer needs
// where the LiDAR stood and how far up and out it reached. The reach is estimated from the map
// itself (each point seen from the scan it came from), so no sensor model is needed.
#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/drive.h"
#include "landmarker/projection/landmark_points.h"
#include "landmarker/projection/projection_options.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace landmarker {

/// How far a LiDAR reached.
struct LidarReach {
  double up_rad = 0.0;   ///< highest elevation a point was measured at, LiDAR frame (+ up) [rad]
  double range_m = 0.0;  ///< farthest range [m]
};

/// The LiDAR's highest elevation (in its own frame, + up) and its range, from the map's points
/// seen from the scans they came from (`lidar_poses_by_index`[map.source[i]]: map local from
/// LiDAR). The 99.9 % quantiles, over the points at least 15 m away where there are enough of
/// them (there a point's time within the sweep moves its elevation least), so that the few
/// points that another scan merged into (voxel centroids) do not set it. Unknown (nullopt)
/// without a source channel or poses.
std::optional<LidarReach> EstimateLidarReach(const PointCloud& map,
                                             const std::vector<std::optional<Eigen::Isometry3d>>& lidar_poses_by_index);

/// How far inside the reach a landmark's top must lie, seen from a scan, for the LiDAR's beams
/// to have passed above it there.
struct TopSeenMargin {
  double elevation_deg = 0.4;  ///< below the highest elevation [deg]
  double range_m = 2.0;        ///< short of the farthest range [m]
};

/// Whether, from any of `lidar_poses` (map local from LiDAR), the landmark's highest point lay
/// inside the LiDAR's reach by the margin: then beams passed above it there and found nothing,
/// so the landmark ends there and its mask's top is the object's (within a line spacing).
/// False: the top was at or beyond the edge of the LiDAR's view wherever the drive passed, and
/// the object may go on above it. Occlusion is not checked: a top hidden behind a crown from
/// the only scans that could see past it counts as seen. `points` must not be empty.
bool LandmarkTopSeen(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Isometry3d>& lidar_poses,
                     const LidarReach& reach, const TopSeenMargin& margin);

/// The margin the projection options set.
inline TopSeenMargin TopSeenMarginOf(const ProjectionOptions& o) {
  return {o.top_seen_margin_deg, o.top_seen_margin_range_m};
}

/// Sets scene.top_seen for the map and the drive that scanned it, and returns the reach it
/// estimated; every landmark unknown (and nullopt) where the map has no source channel or the
/// drive no poses.
std::optional<LidarReach> MarkTopsSeen(LandmarkScene& scene, const PointCloud& map, const Drive& drive,
                                       const TopSeenMargin& margin);

}  // namespace landmarker
