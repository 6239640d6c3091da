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

}  // namespace landmarker
