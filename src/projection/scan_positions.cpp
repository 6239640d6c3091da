#include "landmarker/projection/scan_positions.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace landmarker {

namespace {

// map_from_lidar with the map's origin taken off: the LiDAR in map local coordinates.
Eigen::Isometry3d InMapLocal(Eigen::Isometry3d pose, const PointCloud& map) {
  pose.translation() -= map.origin;
  return pose;
}

}  // namespace

std::vector<Eigen::Isometry3d> ScanPoses(const Drive& drive, const PointCloud& map) {
  const std::unordered_set<std::uint32_t> in_map(map.source.begin(), map.source.end());
  std::vector<Eigen::Isometry3d> poses;
  for (const ScanFrame& scan : drive.scans) {
    if (map.has_source() && !in_map.count(static_cast<std::uint32_t>(scan.index))) continue;
    if (const auto pose = MapFromLidarAt(drive, scan.stamp_ns)) poses.push_back(InMapLocal(*pose, map));
  }
  return poses;
}

std::vector<std::optional<Eigen::Isometry3d>> ScanPosesByIndex(const Drive& drive, const PointCloud& map) {
  int last = -1;
  for (const ScanFrame& scan : drive.scans) last = std::max(last, scan.index);
  std::vector<std::optional<Eigen::Isometry3d>> poses(static_cast<std::size_t>(last + 1));
  for (const ScanFrame& scan : drive.scans) {
    if (scan.index < 0) continue;
    if (const auto pose = MapFromLidarAt(drive, scan.stamp_ns)) {
      poses[static_cast<std::size_t>(scan.index)] = InMapLocal(*pose, map);
    }
  }
  return poses;
}

std::vector<Eigen::Vector3d> ScanPositions(const Drive& drive, const PointCloud& map) {
  std::vector<Eigen::Vector3d> positions;
  for (const Eigen::Isometry3d& pose : ScanPoses(drive, map)) positions.push_back(pose.translation());
  return positions;
}

std::vector<Eigen::Vector3d> ScanPositionsByIndex(const Drive& drive, const PointCloud& map) {
  std::vector<Eigen::Vector3d> positions;
  for (const auto& pose : ScanPosesByIndex(drive, map)) {
    positions.push_back(pose ? Eigen::Vector3d(pose->translation()) : Eigen::Vector3d::Constant(std::nan("")));
  }
  return positions;
}

Drive OpenWholeDrive(const std::filesystem::path& input, const Drive& selected, DatasetOptions dataset,
                     PoseOptions poses) {
  dataset.frames.clear();
  // A georeferenced drive's frame starts at its first selected fix: keep that one.
  if (selected.origin) {
    const GeoPoint& o = *selected.origin;
    poses.origin = {o.latitude, o.longitude, o.altitude};
  }
  return OpenDrive(input, dataset, poses);
}

}  // namespace landmarker
