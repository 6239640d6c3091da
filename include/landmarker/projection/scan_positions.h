#pragma once
// Where the LiDAR stood while it scanned a map. A landmark that the drive passed far from has
// its points as far apart as the scan lines were there, and landmark growth (landmark_growth.h)
// steps across such gaps.
#include "landmarker/core/point_cloud.h"
#include "landmarker/dataset/drive.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <vector>

namespace landmarker {

/// The LiDAR's pose (map local coordinates from the LiDAR's) at each of the drive's scans that
/// `map` holds points of (map.source; all scans when the map has none), in scan order; scans
/// without a pose are left out.
std::vector<Eigen::Isometry3d> ScanPoses(const Drive& drive, const PointCloud& map);

/// Per scan index (ScanFrame::index, the values of map.source), the LiDAR's pose at that scan
/// in map local coordinates; empty for indices without a scan or a pose.
std::vector<std::optional<Eigen::Isometry3d>> ScanPosesByIndex(const Drive& drive, const PointCloud& map);

/// The LiDAR's position at each of the drive's scans that `map` holds points of (map.source; all
/// of the drive's scans when the map has no source channel), in the map's local coordinates (the
/// map frame minus map.origin), in scan order. Scans without a pose are left out.
std::vector<Eigen::Vector3d> ScanPositions(const Drive& drive, const PointCloud& map);

/// Per scan index (ScanFrame::index, the values of map.source), the LiDAR's position at that
/// scan in the map's local coordinates; NaN for indices without a scan or a pose. Tells the
/// stem fit where each map point was measured from (stem_model.h).
std::vector<Eigen::Vector3d> ScanPositionsByIndex(const Drive& drive, const PointCloud& map);

/// The drive at `input` opened with all its frames (dataset.frames ignored), in the map frame
/// of `selected`, the same drive opened with a frame selection: a map built from the whole
/// drive holds scans outside the frames a run labels, and their positions count too (pass it
/// to the functions above). Throws what OpenDrive throws.
Drive OpenWholeDrive(const std::filesystem::path& input, const Drive& selected, DatasetOptions dataset,
                     PoseOptions poses);

}  // namespace landmarker
