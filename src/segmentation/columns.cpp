#include "landmarker/segmentation/columns.h"

#include "landmarker/segmentation/clustering.h"
#include "split_each.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landmarker {
namespace {

struct CellIndex {
  double cell = 1.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> items;  // (cell key, point), sorted

  static std::uint64_t Key(std::int64_t ix, std::int64_t iy) {
    return (static_cast<std::uint64_t>(ix + (std::int64_t{1} << 30)) << 32) |
           static_cast<std::uint64_t>(iy + (std::int64_t{1} << 30));
  }
  std::int64_t Coord(double v) const { return static_cast<std::int64_t>(std::floor(v / cell)); }
  /// Calls f(point) for every point in the cells overlapping the disc (xy, radius).
  template <class F>
  void ForEachNear(const Eigen::Vector2d& xy, double radius, F&& f) const {
    for (std::int64_t ix = Coord(xy.x() - radius); ix <= Coord(xy.x() + radius); ++ix) {
      const std::uint64_t hi = Key(ix, Coord(xy.y() + radius));
      auto it = std::lower_bound(items.begin(), items.end(),
                                 std::make_pair(Key(ix, Coord(xy.y() - radius)), 0u));
      for (; it != items.end() && it->first <= hi; ++it) f(it->second);
    }
  }
};

std::vector<std::vector<std::uint32_t>> SplitOne(const std::vector<Eigen::Vector3f>& points,
                                                 const std::vector<std::uint32_t>& cluster,
                                                 double tolerance, const ColumnOptions& o) {
  Eigen::Vector2f lo = points[cluster[0]].head<2>(), hi = lo;
  for (std::uint32_t i : cluster) {
    lo = lo.cwiseMin(points[i].head<2>());
    hi = hi.cwiseMax(points[i].head<2>());
  }
  const double r = o.radius;
  if ((hi - lo).maxCoeff() <= 2.0 * r) return {cluster};

  CellIndex index;
  index.cell = r / 2.0;
  index.items.reserve(cluster.size());
  for (std::uint32_t i : cluster) {
    index.items.emplace_back(CellIndex::Key(index.Coord(points[i].x()), index.Coord(points[i].y())), i);
  }
  std::sort(index.items.begin(), index.items.end());
  // Per cell: the highest point. Seeds are cells whose top no cell within r exceeds.
  struct CellTop {
    std::uint64_t key;
    float z;
    Eigen::Vector2d xy;
  };
  std::vector<CellTop> tops;
  for (std::size_t a = 0; a < index.items.size();) {
    std::size_t b = a;
    CellTop top{index.items[a].first, -std::numeric_limits<float>::max(), {}};
    while (b < index.items.size() && index.items[b].first == top.key) {
      const Eigen::Vector3f& p = points[index.items[b].second];
      if (p.z() > top.z) top.z = p.z(), top.xy = p.head<2>().cast<double>();
      ++b;
    }
    tops.push_back(top);
    a = b;
  }
  std::vector<CellTop> seeds;
  for (const CellTop& t : tops) {
    bool highest = true;
    index.ForEachNear(t.xy, r, [&](std::uint32_t i) {
      const Eigen::Vector3f& p = points[i];
      if ((p.head<2>().cast<double>() - t.xy).norm() <= r && p.z() > t.z) highest = false;
    });
    if (highest) seeds.push_back(t);
  }
  std::sort(seeds.begin(), seeds.end(), [](const CellTop& a, const CellTop& b) {
    return a.z != b.z ? a.z > b.z : a.key < b.key;
  });

  std::vector<Eigen::Vector2d> axes;
  std::vector<std::vector<std::uint32_t>> columns;
  std::vector<std::uint32_t> in_column;
  for (const CellTop& seed : seeds) {
    bool near_accepted = false;
    for (const auto& a : axes) near_accepted |= (a - seed.xy).norm() < 2.0 * r;
    if (near_accepted) continue;
    const float band_low = seed.z - static_cast<float>(o.top_band);
    // The axis: centroid of the top band's points within r of the seed, refined once.
    Eigen::Vector2d axis = seed.xy;
    for (int pass = 0; pass < 2; ++pass) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int n = 0;
      index.ForEachNear(axis, r, [&](std::uint32_t i) {
        const Eigen::Vector3f& p = points[i];
        if (p.z() >= band_low && (p.head<2>().cast<double>() - axis).norm() <= r) {
          sum += p.head<2>().cast<double>();
          ++n;
        }
      });
      if (n > 0) axis = sum / n;
    }
    int inner = 0, outer = 0;
    index.ForEachNear(axis, 2.0 * r, [&](std::uint32_t i) {
      const Eigen::Vector3f& p = points[i];
      if (p.z() < band_low) return;
      const double d = (p.head<2>().cast<double>() - axis).norm();
      if (d <= r) ++inner;
      else if (d <= 2.0 * r) ++outer;
    });
    if (inner == 0 || outer > o.max_clutter * (inner + outer)) continue;
    std::vector<std::uint32_t> column;
    float z_min = std::numeric_limits<float>::max();
    index.ForEachNear(axis, r, [&](std::uint32_t i) {
      if ((points[i].head<2>().cast<double>() - axis).norm() <= r) {
        column.push_back(i);
        z_min = std::min(z_min, points[i].z());
      }
    });
    if (static_cast<int>(column.size()) < o.min_points || seed.z - z_min < o.min_height) continue;
    axes.push_back(axis);
    in_column.insert(in_column.end(), column.begin(), column.end());
    std::sort(column.begin(), column.end());
    columns.push_back(std::move(column));
  }
  if (columns.empty()) return {cluster};

  std::sort(in_column.begin(), in_column.end());
  std::vector<std::uint32_t> rest;
  std::set_difference(cluster.begin(), cluster.end(), in_column.begin(), in_column.end(),
                      std::back_inserter(rest));
  if (!rest.empty()) {
    ClusteringOptions clustering;
    clustering.tolerance = tolerance;
    clustering.min_points = 1;
    clustering.max_points = std::numeric_limits<int>::max();
    for (auto& piece : EuclideanClusters(points, rest, clustering)) columns.push_back(std::move(piece));
  }
  return columns;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> SplitColumns(
    const std::vector<Eigen::Vector3f>& points,
    const std::vector<std::vector<std::uint32_t>>& clusters, double tolerance,
    const ColumnOptions& options) {
  if (!options.enabled) return clusters;
  return seg::SplitEach(clusters, [&](const std::vector<std::uint32_t>& cluster) {
    return SplitOne(points, cluster, tolerance, options);
  });
}

}  // namespace landmarker
