#include "landmarker/pipeline/observed.h"

#include "landmarker/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>
#include <vector>

namespace landmarker {
namespace {

/// Per landmark id: the highest z of the map points labelled with it (map frame).
std::unordered_map<int, double> LabelledTops(const PointCloud& map) {
  std::unordered_map<int, double> top;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const int id = static_cast<int>(map.label[i] >> 16);
    if (id == 0 || !map.points[i].allFinite()) continue;
    const double z = map.origin.z() + map.points[i].z();
    auto [it, added] = top.emplace(id, z);
    if (!added) it->second = std::max(it->second, z);
  }
  return top;
}

}  // namespace

LandmarkSet ObservedLandmarks(const LandmarkSet& truth, const PointCloud& map,
                              const ObservedOptions& options) {
  if (options.seen_heights && !map.has_label()) {
    throw Error(ErrorKind::kInput, "seen heights need a map whose points carry their landmark's "
                                   "id (a label field); this map has none");
  }
  const double cell = std::max(options.radius, 1e-3);
  auto key = [&](double x, double y) {
    return std::make_pair(static_cast<std::int64_t>(std::floor(x / cell)),
                          static_cast<std::int64_t>(std::floor(y / cell)));
  };
  const std::size_t n = truth.landmarks.size();
  std::vector<Eigen::Vector2d> xy(n);
  std::multimap<std::pair<std::int64_t, std::int64_t>, std::size_t> grid;
  for (std::size_t k = 0; k < n; ++k) {
    xy[k] = (truth.map_offset + truth.landmarks[k].centroid).head<2>();
    grid.emplace(key(xy[k].x(), xy[k].y()), k);
  }
  // Per landmark: the z of the points in its disc (two passes would need the ground first).
  std::vector<std::vector<float>> disc_z(n);
  const double r2 = options.radius * options.radius;
  for (const Eigen::Vector3f& p : map.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = map.origin + p.cast<double>();
    const auto [cx, cy] = key(q.x(), q.y());
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        auto [first, last] = grid.equal_range({cx + dx, cy + dy});
        for (auto it = first; it != last; ++it) {
          if ((q.head<2>() - xy[it->second]).squaredNorm() <= r2) {
            disc_z[it->second].push_back(static_cast<float>(q.z()));
          }
        }
      }
    }
  }
  const auto tops = options.seen_heights ? LabelledTops(map) : std::unordered_map<int, double>{};
  LandmarkSet observed = truth;
  observed.landmarks.clear();
  for (std::size_t k = 0; k < n; ++k) {
    float ground = std::numeric_limits<float>::infinity();
    for (float z : disc_z[k]) ground = std::min(ground, z);
    int count = 0;
    for (float z : disc_z[k]) count += z > ground + options.min_height;
    if (count < options.min_points) continue;
    Landmark landmark = truth.landmarks[k];
    if (const auto top = tops.find(landmark.id); top != tops.end()) {
      const double base_z = truth.map_offset.z() + landmark.base.z();
      landmark.height = std::clamp(top->second - base_z, 0.0, landmark.height);
    }
    observed.landmarks.push_back(std::move(landmark));
  }
  return observed;
}

}  // namespace landmarker
