#include "landmark_growth.h"

#include "landmarker/core/cell_key.h"
#include "landmarker/projection/stem_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

// Points on the surface of the landmark's fitted stem, no further apart than half a step, as
// extra starting points of the growth: the LiDAR sees one side of a trunk, and a branch that
// leaves it on the other side starts a trunk's width away from every point seen.
std::vector<Eigen::Vector3f> StemSurfaceSeeds(const std::vector<StemSection>& stem, float step) {
  std::vector<Eigen::Vector3f> seeds;
  const float spacing = 0.5f * step;
  for (const StemSection& s : stem) {
    const int around = std::max(6, static_cast<int>(std::ceil(2.0 * M_PI * s.radius / spacing)));
    const int along = std::max(1, static_cast<int>(std::ceil((s.top - s.bottom).norm() / spacing)));
    for (int j = 0; j <= along; ++j) {
      const Eigen::Vector3f centre = s.bottom + (s.top - s.bottom) * (static_cast<float>(j) / along);
      for (int i = 0; i < around; ++i) {
        const double a = 2.0 * M_PI * i / around;
        seeds.push_back(centre + Eigen::Vector3f(static_cast<float>(s.radius * std::cos(a)),
                                                 static_cast<float>(s.radius * std::sin(a)), 0.0f));
      }
    }
  }
  return seeds;
}

// Within kStemClearance radii of the stem's surface. The map index calls many voxels there
// planar: a trunk's seen side is flat at that size, and so is a trunk's edge with a branch
// leaving it (two lines span a plane). Relative to the radius, so that a thin pole does not
// reach the tree 0.6 m beside it (with a clearance of 0.4 m, and those points taken, seed 1's
// lamp post GT 13 did: box IoU 0.61 -> 0.50).
constexpr double kStemClearance = 2.0;

bool NearStem(const std::vector<StemSection>& stem, const Eigen::Vector3f& p) {
  for (const StemSection& s : stem) {
    if (const auto d = StemAxisDistance(s, p)) return *d <= (1.0 + kStemClearance) * s.radius;
  }
  return false;
}

// The map points among `cubes` that stand off the side of the stem no scan position saw, within
// a radius plus a step of its surface. A branch that leaves that side is hidden near its root by
// the trunk itself (from wherever the LiDAR stood the root lies behind the trunk), so its first
// seen points may start up to a radius further out than one step (simulated drive 1: tree GT
// 18's low branch is first seen 0.41 m from its 0.2 m trunk's surface). The surface point
// facing direction d from the axis is seen from a scan position s when d . (s - axis) > radius.
// None without scan positions: nothing then tells the unseen side.
std::vector<std::uint32_t> HiddenRootPoints(
    const std::vector<StemSection>& stem,
    const std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>& cubes,
    const MapIndex& index, float step, const std::vector<Eigen::Vector3d>& scan_positions) {
  std::vector<std::uint32_t> found;
  if (stem.empty() || scan_positions.empty()) return found;
  for (const auto& [key, members] : cubes) {
    for (const std::uint32_t i : members) {
      const Eigen::Vector3f& p = index.points[i];
      for (const StemSection& s : stem) {
        if (!(p.z() >= s.bottom.z() && p.z() <= s.top.z())) continue;
        const Eigen::Vector2f axis = StemAxisAt(s, p.z());
        const Eigen::Vector2f off = p.head<2>() - axis;
        const float distance = off.norm();
        if (distance > 2.0f * s.radius + step || distance <= 0.0f) break;
        const Eigen::Vector2f d = off / distance;
        const bool seen =
            std::any_of(scan_positions.begin(), scan_positions.end(), [&](const Eigen::Vector3d& q) {
              return d.dot(q.head<2>().cast<float>() - axis) > s.radius;
            });
        if (!seen) found.push_back(i);
        break;
      }
    }
  }
  std::sort(found.begin(), found.end());  // cubes are unordered: keep the growth deterministic
  return found;
}

// The growth step of one landmark: step_m, or longer where the LiDAR was never near it. Scan
// lines lie a fixed angle apart, so far from every scan position a branch's points do too
// (simulated drive 2: tree GT 27, 48 m from the nearest scan, has its low branch's map points
// 0.3-0.55 m apart).
float StepFor(const Landmark& landmark, const std::vector<Eigen::Vector3d>& scan_positions,
              const GrowthOptions& o) {
  if (scan_positions.empty() || o.step_per_range <= 0.0) return static_cast<float>(o.step_m);
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& s : scan_positions) {
    nearest = std::min(nearest, (s.head<2>() - landmark.base.head<2>()).norm());
  }
  return static_cast<float>(std::max(o.step_m, o.step_per_range * nearest));
}

// The map points (indices into index.points) one landmark grows into.
std::vector<std::uint32_t> GrowOne(const LandmarkCloud& cloud, const Landmark& landmark,
                                   const MapIndex& index,
                                   const std::unordered_set<std::uint64_t>& owned,
                                   const GrowthOptions& o, float step,
                                   const std::vector<Eigen::Vector3d>& scan_positions) {
  const int hops = static_cast<int>(std::ceil(o.reach_m / step - 1e-9));
  const Eigen::Vector3f pad = Eigen::Vector3f::Constant(static_cast<float>(o.reach_m));
  const Eigen::Vector3f lo = cloud.lo - pad, hi = cloud.hi + pad;
  float floor_z = static_cast<float>(landmark.base.z());
  if (const auto ground = GroundAround(index, landmark.base)) floor_z = std::min(floor_z, *ground);
  const float zmin = floor_z + static_cast<float>(o.min_height_m);
  const std::vector<StemSection> stem = o.from_stem ? FitStemModel(cloud.points) : std::vector<StemSection>{};

  // Candidates in cubes of one step, each cube's points in index order.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cubes;
  std::unordered_set<std::uint32_t> bridge;
  for (const MapCell& cell : index.cells) {
    if ((cell.lo.array() > hi.array()).any() || (cell.hi.array() < lo.array()).any()) continue;
    for (std::uint32_t i = cell.begin; i < cell.end; ++i) {
      const Eigen::Vector3f& p = index.points[i];
      if (p.z() < zmin || !Inside(p, lo, hi) || owned.count(CellKeyOf(p, kOwnVoxel))) continue;
      // Planar: a wall, a roof, not a landmark. Near the stem such points are passed through
      // (a branch leaving the trunk), not taken: a facade just behind a pole stays out. A voxel
      // whose points lie along a line is flat too when they are one side of a thin branch, but
      // it is no wall (simulated drive 3: a tree's branches, detected box IoU 0.59 -> 0.80).
      if (index.normal[i].squaredNorm() > 0.0f && !index.linear[i]) {
        if (!NearStem(stem, p)) continue;
        bridge.insert(i);
      }
      cubes[CellKeyOf(p, step)].push_back(i);
    }
  }
  if (cubes.empty()) return {};

  // Breadth first from the landmark's own points: every point reached within `hops` steps.
  std::unordered_set<std::uint32_t> taken;
  std::vector<std::pair<Eigen::Vector3f, int>> queue;
  queue.reserve(cloud.points.size());
  for (const auto& p : cloud.points) queue.emplace_back(p, 0);
  for (const auto& p : StemSurfaceSeeds(stem, step)) queue.emplace_back(p, 0);
  for (const std::uint32_t i : HiddenRootPoints(stem, cubes, index, step, scan_positions)) {
    if (taken.insert(i).second) queue.emplace_back(index.points[i], 1);
  }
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
  std::vector<std::uint32_t> grown;
  for (std::uint32_t i : taken) {
    if (!bridge.count(i)) grown.push_back(i);
  }
  std::sort(grown.begin(), grown.end());
  return grown;
}

}  // namespace

void GrowLandmarkClouds(std::vector<LandmarkCloud>& clouds, const std::vector<Landmark>& landmarks,
                        const MapIndex& index, const GrowthOptions& options,
                        const std::vector<Eigen::Vector3d>& scan_positions) {
  if (options.reach_m <= 0.0 || options.step_m <= 0.0) return;
  std::unordered_set<std::uint64_t> owned;
  for (const auto& cloud : clouds) {
    for (const auto& p : cloud.points) owned.insert(CellKeyOf(p, kOwnVoxel));
  }
  std::vector<std::vector<std::uint32_t>> grown(clouds.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < clouds.size(); ++k) {
    if (clouds[k].points.empty() || clouds[k].source == "labels") continue;
    grown[k] = GrowOne(clouds[k], landmarks[k], index, owned, options,
                       StepFor(landmarks[k], scan_positions, options), scan_positions);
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
