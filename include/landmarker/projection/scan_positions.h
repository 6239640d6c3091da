#pragma once
// Where the LiDAR stood while it scanned a map. A landmark that the drive passed far from has
// its points as far apart as the scan lines were there, and landmark growth (landmark_growth.h)
// steps across such gaps.
#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/drive.h"

#include <Eigen/Core>

#include <vector>

namespace landmarker {

/// The LiDAR's position at each of the drive's scans that `map` holds points of (map.source; all
/// of the drive's scans when the map has no source channel), in the map's local coordinates (the
/// map frame minus map.origin), in scan order. Scans without a pose are left out.
std::vector<Eigen::Vector3d> ScanPositions(const Drive& drive, const PointCloud& map);

}  // namespace landmarker
