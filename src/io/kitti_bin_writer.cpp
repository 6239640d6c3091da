// KITTI .bin output: float32 x y z intensity (0 when the cloud has none), plus the ring as a
// fifth float for nuScenes-style *.pcd.bin names. The format has no header for an origin.
#include "io/writers.h"
#include "landmarker/core/atomic_file.h"
#include "landmarker/core/log.h"

#include <algorithm>
#include <vector>

namespace landmarker::io_detail {

void WriteKittiBin(const std::filesystem::path& path, const PointCloud& cloud, bool with_ring) {
  cloud.CheckConsistent();
  const bool shifted = cloud.origin != Eigen::Vector3d::Zero();
  if (shifted) {
    LogWarn(
        "{}: .bin has no place for the origin: writing world coordinates in float32 (use .pcd "
        "or .ply to keep full precision)",
        path.string());
  }
  const std::size_t per_point = with_ring ? 5 : 4;
  constexpr std::size_t kChunk = 1 << 14;
  std::vector<float> buffer(std::min(cloud.size(), kChunk) * per_point);
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  for (std::size_t begin = 0; begin < cloud.size(); begin += kChunk) {
    const std::size_t m = std::min(kChunk, cloud.size() - begin);
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t p = begin + i;
      float* r = buffer.data() + i * per_point;
      if (shifted) {
        const Eigen::Vector3d world = cloud.origin + cloud.points[p].cast<double>();
        for (int k = 0; k < 3; ++k) r[k] = static_cast<float>(world[k]);
      } else {
        for (int k = 0; k < 3; ++k) r[k] = cloud.points[p][k];
      }
      r[3] = cloud.has_intensity() ? cloud.intensity[p] : 0.0f;
      if (with_ring) r[4] = cloud.has_ring() ? static_cast<float>(cloud.ring[p]) : 0.0f;
    }
    out.write(reinterpret_cast<const char*>(buffer.data()),
              static_cast<std::streamsize>(m * per_point * sizeof(float)));
  }
  file.Commit();
}

}  // namespace landmarker::io_detail
