#include "landmarker/segmentation/shafts.h"

#include "landmarker/segmentation/clustering.h"
#include "xy_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace landmarker {
namespace {

constexpr double kEndSlice = 0.5;  // a cluster's foot / top: its points this close to its lowest / highest [m]

struct Extent {
  double z_min = 0, z_max = 0, width = 0;
  Eigen::Vector2d foot = Eigen::Vector2d::Zero(), top = Eigen::Vector2d::Zero();
};

Extent Describe(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& indices) {
  Extent e;
  e.z_min = e.z_max = points[indices[0]].z();
  Eigen::Vector2d lo = points[indices[0]].head<2>().cast<double>(), hi = lo;
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d p = points[i].cast<double>();
    e.z_min = std::min(e.z_min, p.z());
    e.z_max = std::max(e.z_max, p.z());
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  e.width = (hi - lo).maxCoeff();
  int n_foot = 0, n_top = 0;
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d p = points[i].cast<double>();
    if (p.z() <= e.z_min + kEndSlice) e.foot += p.head<2>(), ++n_foot;
    if (p.z() >= e.z_max - kEndSlice) e.top += p.head<2>(), ++n_top;
  }
  e.foot /= n_foot;
  e.top /= n_top;
  return e;
}

// Every clustered point in square xy cells, with the cluster it belongs to now.
struct ColumnGrid {
  struct Item {
    std::uint64_t cell;
    std::uint32_t point;
    std::int32_t cluster;
  };
  double edge = 1.0;
  std::vector<Item> items;  // sorted by (cell, point)

  // Calls f(item) for every item in the cells overlapping the disc (xy, radius).
  template <class F>
  void ForEachNear(const Eigen::Vector2d& xy, double radius, F&& f) {
    seg::ForEachXyColumn(xy, radius, edge, [&](std::int64_t, std::uint64_t first, std::uint64_t last) {
      auto it = std::lower_bound(items.begin(), items.end(), first,
                                 [](const Item& a, std::uint64_t k) { return a.cell < k; });
      for (; it != items.end() && it->cell <= last; ++it) f(*it);
    });
  }
};

}  // namespace

std::vector<std::vector<std::uint32_t>> ContinueShafts(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double link, const ShaftOptions& o) {
  if (!o.enabled || clusters.size() < 2) return clusters;
  std::vector<Extent> extents(clusters.size());
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(clusters.size()); ++c) {
    const auto k = static_cast<std::size_t>(c);
    if (!clusters[k].empty()) extents[k] = Describe(points, clusters[k]);
  }
  ColumnGrid grid;
  grid.edge = std::max(o.radius, 0.05);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (std::uint32_t i : clusters[c]) {
      const Eigen::Vector3f& p = points[i];
      grid.items.push_back({seg::XyCellKeyOf(p.x(), p.y(), grid.edge), i, static_cast<std::int32_t>(c)});
    }
  }
  std::sort(grid.items.begin(), grid.items.end(), [](const auto& a, const auto& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.point < b.point;
  });

  ClusteringOptions linked;  // every part, however small
  linked.tolerance = link;
  linked.min_points = 1;
  linked.max_points = std::numeric_limits<int>::max();
  std::vector<bool> lost(clusters.size(), false);
  bool moved = false;
  const double seed_r2 = o.seed_radius * o.seed_radius, r2 = o.radius * o.radius;
  for (std::size_t a = 0; a < clusters.size(); ++a) {
    const Extent& fragment = extents[a];
    if (clusters[a].empty() || fragment.width > o.max_width ||
        fragment.z_max - fragment.z_min < o.min_height) {
      continue;
    }
    const Eigen::Vector2d axis = fragment.top;
    // Other clusters' points in the cylinder from just below the fragment's top, per cluster.
    std::map<std::int32_t, std::vector<ColumnGrid::Item*>> inside;
    grid.ForEachNear(axis, o.radius, [&](ColumnGrid::Item& item) {
      const Eigen::Vector3f& p = points[item.point];
      if (item.cluster == static_cast<std::int32_t>(a) || p.z() < fragment.z_max - link ||
          (p.head<2>().cast<double>() - axis).squaredNorm() > r2) {
        return;
      }
      inside[item.cluster].push_back(&item);
    });
    for (auto& [b, items] : inside) {
      const Extent& other = extents[static_cast<std::size_t>(b)];
      if ((other.foot - axis).norm() < o.min_separation) continue;  // stands on the fragment
      // The shaft: the parts of these points that hold a seed near the fragment's top.
      std::map<std::uint32_t, ColumnGrid::Item*> item_of;
      std::vector<std::uint32_t> subset;
      for (ColumnGrid::Item* item : items) item_of[item->point] = item, subset.push_back(item->point);
      const auto is_seed = [&](std::uint32_t i) {
        const Eigen::Vector3f& p = points[i];
        return p.z() <= fragment.z_max + o.max_gap &&
               (p.head<2>().cast<double>() - axis).squaredNorm() <= seed_r2;
      };
      if (std::none_of(subset.begin(), subset.end(), is_seed)) continue;
      std::vector<std::uint32_t> shaft;
      for (const auto& part : EuclideanClusters(points, subset, linked)) {
        if (std::any_of(part.begin(), part.end(), is_seed)) shaft.insert(shaft.end(), part.begin(), part.end());
      }
      if (static_cast<int>(shaft.size()) < o.min_points) continue;
      for (std::uint32_t i : shaft) item_of[i]->cluster = static_cast<std::int32_t>(a);
      lost[static_cast<std::size_t>(b)] = true;
      moved = true;
    }
  }
  if (!moved) return clusters;

  // New membership; a cluster that gave points away is clustered again (the shaft may have
  // been its only bridge between parts).
  std::vector<std::vector<std::uint32_t>> members(clusters.size());
  for (const ColumnGrid::Item& item : grid.items) members[static_cast<std::size_t>(item.cluster)].push_back(item.point);
  std::vector<std::vector<std::uint32_t>> out;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    std::vector<std::uint32_t>& m = members[c];
    if (m.empty()) continue;
    std::sort(m.begin(), m.end());
    if (!lost[c]) {
      out.push_back(std::move(m));
      continue;
    }
    for (auto& piece : EuclideanClusters(points, m, linked)) out.push_back(std::move(piece));
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.front() < y.front(); });
  return out;
}

}  // namespace landmarker
