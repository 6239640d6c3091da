#include "landmarker/segmentation/label_instances.h"

#include "landmarker/segmentation/clustering.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace landmarker {
namespace {

bool IsOneOf(std::uint32_t label, const std::vector<double>& ids) {
  for (double id : ids) {
    if (static_cast<std::uint32_t>(id) == label) return true;
  }
  return false;
}

std::uint64_t CellKey(const Eigen::Vector2d& xy, double cell, int dx = 0, int dy = 0) {
  const auto ix = static_cast<std::int64_t>(std::floor(xy.x() / cell)) + dx + (std::int64_t{1} << 30);
  const auto iy = static_cast<std::int64_t>(std::floor(xy.y() / cell)) + dy + (std::int64_t{1} << 30);
  return (static_cast<std::uint64_t>(ix) << 32) | static_cast<std::uint64_t>(iy);
}

}  // namespace

std::vector<LabelledInstance> InstancesFromLabels(const std::vector<Eigen::Vector3f>& points,
                                                  const std::vector<std::uint32_t>& semantic,
                                                  const LabelGroundTruthOptions& options) {
  std::vector<LabelledInstance> instances;
  const std::size_t n = std::min(points.size(), semantic.size());
  std::vector<std::uint32_t> pole_points, trunk_points, crown_points, finite;
  for (std::size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) continue;
    finite.push_back(static_cast<std::uint32_t>(i));
    const std::uint32_t label = semantic[i] & 0xffffu;
    if (IsOneOf(label, options.pole_labels)) pole_points.push_back(static_cast<std::uint32_t>(i));
    if (IsOneOf(label, options.trunk_labels)) trunk_points.push_back(static_cast<std::uint32_t>(i));
    if (options.attach_crowns && label == static_cast<std::uint32_t>(options.crown_label)) {
      crown_points.push_back(static_cast<std::uint32_t>(i));
    }
  }
  ClusterGeometryOptions geometry_options;
  const MapContext context(points, finite, geometry_options);
  ClusteringOptions clustering;
  clustering.tolerance = options.tolerance;
  clustering.min_points = options.min_points;
  clustering.max_points = std::numeric_limits<int>::max();

  auto in_range = [&](const Eigen::Vector3d& position) {
    if (options.range <= 0.0 || options.center.size() != 2) return true;
    return std::hypot(position.x() - options.center[0], position.y() - options.center[1]) <=
           options.range;
  };
  auto centroid = [&](const std::vector<std::uint32_t>& indices) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t i : indices) sum += points[i].cast<double>();
    return Eigen::Vector3d(sum / static_cast<double>(indices.size()));
  };

  if (!pole_points.empty()) {
    const auto first_pole_label =
        options.pole_labels.empty() ? 0u : static_cast<std::uint32_t>(options.pole_labels[0]);
    for (auto& cluster : EuclideanClusters(points, pole_points, clustering)) {
      const auto poles = std::count_if(cluster.begin(), cluster.end(), [&](std::uint32_t i) {
        return (semantic[i] & 0xffffu) == first_pole_label;
      });
      if (poles < options.min_pole_points) continue;
      LabelledInstance instance;
      instance.class_name = "pole";
      instance.position = centroid(cluster);
      if (!in_range(instance.position)) continue;
      instance.geometry = ComputeClusterGeometry(points, cluster, context, geometry_options);
      instance.indices = std::move(cluster);
      instances.push_back(std::move(instance));
    }
  }

  if (!trunk_points.empty()) {
    auto trunks = EuclideanClusters(points, trunk_points, clustering);
    std::vector<Eigen::Vector3d> positions(trunks.size());
    std::vector<double> bottoms(trunks.size());
    for (std::size_t t = 0; t < trunks.size(); ++t) {
      positions[t] = centroid(trunks[t]);
      bottoms[t] = std::numeric_limits<double>::max();
      for (std::uint32_t i : trunks[t]) bottoms[t] = std::min(bottoms[t], static_cast<double>(points[i].z()));
    }
    // Each crown point joins the nearest trunk axis within crown_radius (above the trunk's foot).
    if (!crown_points.empty() && !trunks.empty() && options.crown_radius > 0.0) {
      const double cell = options.crown_radius;
      std::vector<std::pair<std::uint64_t, std::uint32_t>> trunk_cells;
      for (std::size_t t = 0; t < trunks.size(); ++t) {
        trunk_cells.emplace_back(CellKey(positions[t].head<2>(), cell), static_cast<std::uint32_t>(t));
      }
      std::sort(trunk_cells.begin(), trunk_cells.end());
      const double r2 = options.crown_radius * options.crown_radius;
      for (std::uint32_t i : crown_points) {
        const Eigen::Vector2d xy = points[i].head<2>().cast<double>();
        double best = r2;
        std::int64_t best_trunk = -1;
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            const std::uint64_t key = CellKey(xy, cell, dx, dy);
            auto it = std::lower_bound(trunk_cells.begin(), trunk_cells.end(), std::make_pair(key, 0u));
            for (; it != trunk_cells.end() && it->first == key; ++it) {
              const double d2 = (positions[it->second].head<2>() - xy).squaredNorm();
              if (d2 <= best && points[i].z() >= bottoms[it->second]) {
                best = d2;
                best_trunk = it->second;
              }
            }
          }
        }
        if (best_trunk >= 0) trunks[static_cast<std::size_t>(best_trunk)].push_back(i);
      }
    }
    for (std::size_t t = 0; t < trunks.size(); ++t) {
      if (!in_range(positions[t])) continue;
      LabelledInstance instance;
      instance.class_name = "tree";
      instance.position = positions[t];
      std::sort(trunks[t].begin(), trunks[t].end());
      instance.geometry = ComputeClusterGeometry(points, trunks[t], context, geometry_options);
      instance.indices = std::move(trunks[t]);
      instances.push_back(std::move(instance));
    }
  }
  return instances;
}

}  // namespace landmarker
