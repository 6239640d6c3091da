#include "landmarker/projection/scan_positions.h"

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

std::vector<Eigen::Vector3d> ScanPositions(const std::filesystem::path& input,
                                           const Drive& selected, DatasetOptions dataset,
                                           PoseOptions poses, const PointCloud& map) {
  dataset.frames.clear();
  // A georeferenced drive's frame starts at its first selected fix: keep that one.
  if (selected.origin) {
    const GeoPoint& o = *selected.origin;
    poses.origin = {o.latitude, o.longitude, o.altitude};
  }
  return ScanPositions(OpenDrive(input, dataset, poses), map);
}

}  // namespace landmarker
