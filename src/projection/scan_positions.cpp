#include "landmarker/projection/scan_positions.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace landmarker {

std::vector<Eigen::Vector3d> ScanPositions(const Drive& drive, const PointCloud& map) {
  const std::unordered_set<std::uint32_t> in_map(map.source.begin(), map.source.end());
  std::vector<Eigen::Vector3d> positions;
  for (const ScanFrame& scan : drive.scans) {
    if (map.has_source() && !in_map.count(static_cast<std::uint32_t>(scan.index))) continue;
    if (const auto pose = MapFromLidarAt(drive, scan.stamp_ns)) {
      positions.push_back(pose->translation() - map.origin);
    }
  }
  return positions;
}

std::vector<Eigen::Vector3d> ScanPositionsByIndex(const Drive& drive, const PointCloud& map) {
  int last = -1;
  for (const ScanFrame& scan : drive.scans) last = std::max(last, scan.index);
  std::vector<Eigen::Vector3d> positions(static_cast<std::size_t>(last + 1),
                                         Eigen::Vector3d::Constant(std::nan("")));
  for (const ScanFrame& scan : drive.scans) {
    if (scan.index < 0) continue;
    if (const auto pose = MapFromLidarAt(drive, scan.stamp_ns)) {
      positions[static_cast<std::size_t>(scan.index)] = pose->translation() - map.origin;
    }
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
