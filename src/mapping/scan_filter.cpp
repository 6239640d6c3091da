#include "landmarker/mapping/scan_filter.h"

namespace landmarker {

PointCloud CropScan(const PointCloud& scan, const std::vector<double>& ego_box, double max_range) {
  const bool box = ego_box.size() == 6;
  const double r2 = max_range * max_range;
  std::vector<std::size_t> keep;
  keep.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3d p = scan.origin + scan.points[i].cast<double>();
    if (p.squaredNorm() > r2) continue;
    if (box && p.x() >= ego_box[0] && p.x() <= ego_box[1] && p.y() >= ego_box[2] &&
        p.y() <= ego_box[3] && p.z() >= ego_box[4] && p.z() <= ego_box[5]) {
      continue;
    }
    keep.push_back(i);
  }
  if (keep.size() == scan.size()) return scan;
  return scan.Select(keep);
}

}  // namespace landmarker
