#include "landmark_growth.h"

#include "landmarker/core/cell_key.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace landmarker {
namespace {

// Voxels holding any landmark's points: the map points there are spoken for.
constexpr float kOwnVoxel = 0.1f;

bool Inside(const Eigen::Vector3f& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// The ground around a landmark's base: a low percentile of the map's flat, level points (the
// map index's normals) in a ring around it; nothing when the ring holds none. A landmark's base
// can stand well above its ground: a far tree's cluster may start where its low branches do
// (detect's ground ring then sees the branches), and growth above such a base misses them.
std::optional<float> GroundAround(const MapIndex& index, const Eigen::Vector3d& base) {
  constexpr float kInner = 0.5f, kOuter = 3.0f;  // ring around the base [m]
  constexpr float kLevel = 0.9f;                  // |normal z| of a level surface
  constexpr double kPercentile = 0.1;
  const Eigen::Vector2f xy = base.head<2>().cast<float>();
  std::vector<float> z;
  for (const MapCell& cell : index.cells) {
    if (cell.lo.x() > xy.x() + kOuter || cell.hi.x() < xy.x() - kOuter ||
        cell.lo.y() > xy.y() + kOuter || cell.hi.y() < xy.y() - kOuter) {
      continue;
    }
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      if (std::abs(index.normal[i].z()) < kLevel) continue;
      const float d2 = (index.points[i].head<2>() - xy).squaredNorm();
      if (d2 >= kInner * kInner && d2 <= kOuter * kOuter) z.push_back(index.points[i].z());
    }
  }
  if (z.empty()) return std::nullopt;
  const auto rank = static_cast<std::ptrdiff_t>(kPercentile * static_cast<double>(z.size() - 1));
  const auto nth = z.begin() + rank;
  std::nth_element(z.begin(), nth, z.end());
  return *nth;
}

// The map points (indices into index.points) one landmark grows into.
std::vector<std::uint32_t> GrowOne(const LandmarkCloud& cloud, const Landmark& landmark,
                                   const MapIndex& index,
                                   const std::unordered_set<std::uint64_t>& owned,
                                   const GrowthOptions& o) {
  const float step = static_cast<float>(o.step_m);
  const int hops = static_cast<int>(std::ceil(o.reach_m / o.step_m - 1e-9));
  const Eigen::Vector3f pad = Eigen::Vector3f::Constant(static_cast<float>(o.reach_m));
  const Eigen::Vector3f lo = cloud.lo - pad, hi = cloud.hi + pad;
  float floor_z = static_cast<float>(landmark.base.z());
  if (const auto ground = GroundAround(index, landmark.base)) floor_z = std::min(floor_z, *ground);
  const float zmin = floor_z + static_cast<float>(o.min_height_m);

  // Candidates in cubes of one step, each cube's points in index order.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cubes;
  for (const MapCell& cell : index.cells) {
    if ((cell.lo.array() > hi.array()).any() || (cell.hi.array() < lo.array()).any()) continue;
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      const Eigen::Vector3f& p = index.points[i];
      if (p.z() < zmin || !Inside(p, lo, hi) || owned.count(CellKeyOf(p, kOwnVoxel))) continue;
      if (index.normal[i].squaredNorm() > 0.0f) continue;  // planar: a wall, a roof, not a landmark
      cubes[CellKeyOf(p, step)].push_back(i);
    }
  }
  if (cubes.empty()) return {};

  // Breadth first from the landmark's own points: every point reached within `hops` steps.
  std::unordered_set<std::uint32_t> taken;
  std::vector<std::pair<Eigen::Vector3f, int>> queue;
  queue.reserve(cloud.points.size());
  for (const auto& p : cloud.points) queue.emplace_back(p, 0);
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const Eigen::Vector3f p = queue[q].first;
    const int hop = queue[q].second;
    if (hop >= hops) continue;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cubes.find(CellKeyOf(p, step, dx, dy, dz));
          if (it == cubes.end()) continue;
          for (std::uint32_t i : it->second) {
            if ((index.points[i] - p).squaredNorm() > step * step) continue;
            if (taken.insert(i).second) queue.emplace_back(index.points[i], hop + 1);
          }
        }
      }
    }
  }
  std::vector<std::uint32_t> grown(taken.begin(), taken.end());
  std::sort(grown.begin(), grown.end());
  return grown;
}

}  // namespace

void GrowLandmarkClouds(std::vector<LandmarkCloud>& clouds, const std::vector<Landmark>& landmarks,
                        const MapIndex& index, const GrowthOptions& options) {
  if (options.reach_m <= 0.0 || options.step_m <= 0.0) return;
  std::unordered_set<std::uint64_t> owned;
  for (const auto& cloud : clouds) {
    for (const auto& p : cloud.points) owned.insert(CellKeyOf(p, kOwnVoxel));
  }
  std::vector<std::vector<std::uint32_t>> grown(clouds.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    if (clouds[k].points.empty() || clouds[k].source == "labels") continue;
    grown[k] = GrowOne(clouds[k], landmarks[k], index, owned, options);
  }
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    LandmarkCloud& cloud = clouds[k];
    for (std::uint32_t i : grown[k]) {
      cloud.points.push_back(index.points[i]);
      cloud.footprint.push_back(index.footprint[i]);
      cloud.normal.push_back(index.normal[i]);
      cloud.lo = cloud.lo.cwiseMin(index.points[i]);
      cloud.hi = cloud.hi.cwiseMax(index.points[i]);
    }
  }
}

}  // namespace landmarker
