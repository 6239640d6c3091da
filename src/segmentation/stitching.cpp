#include "landmarker/segmentation/stitching.h"

#include "symmetric_eigen.h"
#include "union_find.h"

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace {

constexpr double kEndSlice = 0.5;     // the "end" of a fragment: points this close to its top/bottom [m]
constexpr double kMaxOverlap = 0.5;   // fragments may overlap in z by this much [m]
constexpr double kShortFragment = 0.5;

struct Fragment {
  double z_min = 0, z_max = 0;
  Eigen::Vector2d bottom = Eigen::Vector2d::Zero(), top = Eigen::Vector2d::Zero();
  bool vertical = false;
};

Fragment Describe(const std::vector<Eigen::Vector3f>& points,
                  const std::vector<std::uint32_t>& indices, const StitchingOptions& options) {
  Fragment f;
  f.z_min = f.z_max = points[indices[0]].z();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector2d lo = points[indices[0]].head<2>().cast<double>(), hi = lo;
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d p = points[i].cast<double>();
    f.z_min = std::min(f.z_min, p.z());
    f.z_max = std::max(f.z_max, p.z());
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    mean += p;
  }
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector2d bottom = Eigen::Vector2d::Zero(), top = Eigen::Vector2d::Zero();
  int n_bottom = 0, n_top = 0;
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d p = points[i].cast<double>();
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
    if (p.z() <= f.z_min + kEndSlice) bottom += p.head<2>(), ++n_bottom;
    if (p.z() >= f.z_max - kEndSlice) top += p.head<2>(), ++n_top;
  }
  f.bottom = bottom / n_bottom;
  f.top = top / n_top;
  const double height = f.z_max - f.z_min;
  const double width = (hi - lo).norm();
  bool vertical = height < kShortFragment || width <= options.max_xy_distance;
  if (!vertical) {
    const Eigen::Vector3d values = seg::SymmetricEigenvalues(cov);
    const Eigen::Vector3d axis = seg::SymmetricEigenvector(cov, values[2]);
    const double tilt = std::acos(std::min(1.0, std::abs(axis.z()))) * 180.0 / M_PI;
    vertical = tilt <= options.max_tilt_deg;
  }
  f.vertical = vertical;
  return f;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> StitchClusters(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, const StitchingOptions& options) {
  if (!options.enabled || clusters.size() < 2) return clusters;
  std::vector<Fragment> fragments(clusters.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(clusters.size()); ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (!clusters[k].empty()) fragments[k] = Describe(points, clusters[k], options);
  }

  // Bottom ends in a 2-D grid; every top end looks for bottoms in the 3 x 3 cells around it.
  const double cell = std::max(options.max_xy_distance, 0.05);
  auto cell_of = [&](const Eigen::Vector2d& xy) {
    return Eigen::Vector2i(static_cast<int>(std::floor(xy.x() / cell)),
                           static_cast<int>(std::floor(xy.y() / cell)));
  };
  auto key_of = [](const Eigen::Vector2i& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x())) << 32) |
           static_cast<std::uint32_t>(c.y());
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> bottoms;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (!clusters[c].empty() && (fragments[c].vertical || options.any_shape_above)) {
      bottoms.emplace_back(key_of(cell_of(fragments[c].bottom)), static_cast<std::uint32_t>(c));
    }
  }
  std::sort(bottoms.begin(), bottoms.end());
  seg::UnionFind sets(clusters.size());
  const double max_d2 = options.max_xy_distance * options.max_xy_distance;
  for (std::size_t lower = 0; lower < clusters.size(); ++lower) {
    const Fragment& l = fragments[lower];
    if (clusters[lower].empty() || !l.vertical) continue;
    const Eigen::Vector2i c = cell_of(l.top);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::uint64_t key = key_of({c.x() + dx, c.y() + dy});
        auto it = std::lower_bound(bottoms.begin(), bottoms.end(), std::make_pair(key, 0u));
        for (; it != bottoms.end() && it->first == key; ++it) {
          const std::size_t upper = it->second;
          if (upper == lower) continue;
          const Fragment& u = fragments[upper];
          const double gap = u.z_min - l.z_max;
          if (gap < -kMaxOverlap || gap > options.max_gap) continue;
          if (u.z_min < l.z_min) continue;  // "upper" must really start above the lower one
          if ((u.bottom - l.top).squaredNorm() > max_d2) continue;
          sets.Union(static_cast<std::uint32_t>(lower), static_cast<std::uint32_t>(upper));
        }
      }
    }
  }

  std::vector<std::vector<std::uint32_t>> merged;
  std::vector<std::int64_t> slot(clusters.size(), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::uint32_t root = sets.Find(static_cast<std::uint32_t>(c));
    if (slot[root] < 0) {
      slot[root] = static_cast<std::int64_t>(merged.size());
      merged.emplace_back();
    }
    auto& out = merged[static_cast<std::size_t>(slot[root])];
    out.insert(out.end(), clusters[c].begin(), clusters[c].end());
  }
  for (auto& m : merged) std::sort(m.begin(), m.end());
  std::erase_if(merged, [](const auto& m) { return m.empty(); });
  std::sort(merged.begin(), merged.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return merged;
}

}  // namespace landmarker
