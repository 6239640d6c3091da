#include "landmarker/segmentation/columns.h"

#include "landmarker/segmentation/clustering.h"
#include "split_each.h"
#include "xy_cells.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landmarker {
namespace {

struct CellIndex {
  double cell = 1.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> items;  // (cell key, point), sorted

  /// Calls f(point) for every point in the cells overlapping the disc (xy, radius).
  template <class F>
  void ForEachNear(const Eigen::Vector2d& xy, double radius, F&& f) const {
    seg::ForEachXyColumn(xy, radius, cell, [&](std::int64_t, std::uint64_t first, std::uint64_t last) {
      auto it = std::lower_bound(items.begin(), items.end(), std::make_pair(first, 0u));
      for (; it != items.end() && it->first <= last; ++it) f(it->second);
    });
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
    index.items.emplace_back(seg::XyCellKeyOf(points[i].x(), points[i].y(), index.cell), i);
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

  // A column of radius `radius` around the seed: its points, or empty when its top band holds
  // more than max_clutter of points between radius and `free_radius` that `excused` does not
  // excuse, or it is too small or too short. `axis` receives its axis.
  const auto column_at = [&](const CellTop& seed, double radius, double free_radius,
                             const auto& excused, Eigen::Vector2d& axis) {
    const float band_low = seed.z - static_cast<float>(o.top_band);
    // The axis: centroid of the top band's points within radius of the seed, refined once.
    axis = seed.xy;
    for (int pass = 0; pass < 2; ++pass) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int n = 0;
      index.ForEachNear(axis, radius, [&](std::uint32_t i) {
        const Eigen::Vector3f& p = points[i];
        if (p.z() >= band_low && (p.head<2>().cast<double>() - axis).norm() <= radius) {
          sum += p.head<2>().cast<double>();
          ++n;
        }
      });
      if (n > 0) axis = sum / n;
    }
    int inner = 0, outer = 0;
    index.ForEachNear(axis, free_radius, [&](std::uint32_t i) {
      const Eigen::Vector3f& p = points[i];
      if (p.z() < band_low) return;
      const double d = (p.head<2>().cast<double>() - axis).norm();
      if (d <= radius) ++inner;
      else if (d <= free_radius && !excused(p)) ++outer;
    });
    std::vector<std::uint32_t> column;
    if (inner == 0 || outer > o.max_clutter * (inner + outer)) return column;
    float z_min = std::numeric_limits<float>::max();
    index.ForEachNear(axis, radius, [&](std::uint32_t i) {
      if ((points[i].head<2>().cast<double>() - axis).norm() <= radius) {
        column.push_back(i);
        z_min = std::min(z_min, points[i].z());
      }
    });
    if (static_cast<int>(column.size()) < o.min_points || seed.z - z_min < o.min_height) {
      column.clear();
    }
    return column;
  };
  const auto nothing_excused = [](const Eigen::Vector3f&) { return false; };

  // Two posts closer than 2 x radius (a pair under one board) are each other's clutter. A top
  // that is free within 2 x narrow_radius is a twin candidate; a candidate whose surroundings
  // within 2 x radius hold nothing but other candidates' tops is cut out at narrow_radius. A
  // sapling's leader is free at the narrow radius too, but its crown is not another candidate.
  const double n = o.narrow_radius;
  struct Top {
    Eigen::Vector2d axis;
    float z;
  };
  // Found on first need: most wide clusters have no seed that fails at radius.
  std::vector<Top> twins;
  std::vector<bool> is_twin;
  const auto find_twins = [&] {
    is_twin.assign(seeds.size(), false);
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      Eigen::Vector2d axis;
      if (!column_at(seeds[k], n, 2.0 * n, nothing_excused, axis).empty()) {
        twins.push_back({axis, seeds[k].z});
        is_twin[k] = true;
      }
    }
  };

  struct Axis {
    Eigen::Vector2d xy;
    double radius;
  };
  std::vector<Axis> axes;
  std::vector<std::vector<std::uint32_t>> columns;
  std::vector<std::uint32_t> in_column;
  const auto accept = [&](const Eigen::Vector2d& axis, double radius,
                          std::vector<std::uint32_t> column) {
    axes.push_back({axis, radius});
    in_column.insert(in_column.end(), column.begin(), column.end());
    std::sort(column.begin(), column.end());
    columns.push_back(std::move(column));
  };
  const auto near_accepted = [&](const Eigen::Vector2d& xy, double radius) {
    for (const Axis& a : axes) {
      if ((a.xy - xy).norm() < a.radius + radius) return true;
    }
    return false;
  };
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const CellTop& seed = seeds[k];
    Eigen::Vector2d axis;
    if (!near_accepted(seed.xy, r)) {
      auto column = column_at(seed, r, 2.0 * r, nothing_excused, axis);
      if (!column.empty()) {
        accept(axis, r, std::move(column));
        continue;
      }
    }
    if (n <= 0.0 || n >= r) continue;
    if (is_twin.empty()) find_twins();
    if (!is_twin[k] || near_accepted(seed.xy, n)) continue;
    const auto other_twin = [&](const Eigen::Vector3f& p) {
      for (const Top& t : twins) {
        const double d = (p.head<2>().cast<double>() - t.axis).norm();
        if (d <= n && (t.axis - seed.xy).norm() > 2.0 * n &&
            std::abs(t.z - seed.z) <= static_cast<float>(o.top_band)) {
          return true;
        }
      }
      return false;
    };
    auto column = column_at(seed, n, 2.0 * r, other_twin, axis);
    if (!column.empty()) accept(axis, n, std::move(column));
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
