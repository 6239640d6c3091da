#include "landmarker/mapping/deskew.h"

#include <cmath>
#include <vector>

namespace landmarker {

SweepTransformResult TransformSweep(const PointCloud& scan, std::int64_t stamp_ns,
                                    const PoseAtTime& target_from_lidar_at,
                                    const Eigen::Vector3d& target_origin, bool deskew) {
  SweepTransformResult result;
  result.deskewed = deskew && scan.has_time();
  const std::size_t n = scan.size();
  std::vector<Eigen::Vector3f> moved(n);
  std::vector<char> ok(n, 1);
  if (!result.deskewed) {
    const auto pose = target_from_lidar_at(stamp_ns);
    if (!pose) {
      result.dropped = n;
      return result;
    }
    const Eigen::Isometry3d T = *pose;
    const Eigen::Vector3d shift = T * scan.origin - target_origin;  // lidar origin in target, local
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      moved[i] = (T.linear() * scan.points[i].cast<double>() + shift).cast<float>();
    }
  } else {
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
      const auto t_ns = stamp_ns + static_cast<std::int64_t>(std::llround(scan.time[i] * 1e9));
      const auto pose = target_from_lidar_at(t_ns);
      if (!pose) {
        ok[i] = 0;
        continue;
      }
      moved[i] =
          (*pose * (scan.origin + scan.points[i].cast<double>()) - target_origin).cast<float>();
    }
  }
  std::vector<std::size_t> keep;
  keep.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (ok[i]) keep.push_back(i);
  }
  result.dropped = n - keep.size();
  result.cloud = keep.size() == n ? scan : scan.Select(keep);
  result.cloud.origin = target_origin;
  for (std::size_t k = 0; k < keep.size(); ++k) result.cloud.points[k] = moved[keep[k]];
  return result;
}

}  // namespace landmarker
