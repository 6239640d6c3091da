#include "landmarker/segmentation/clustering.h"

#include "landmarker/core/cancel.h"
#include "sorted_grid.h"
#include "union_find.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace landmarker {
namespace {

using seg::Box;

/// True when some point of cell a is within sqrt(t2) of some point of cell b.
bool CellsTouch(const seg::SortedGrid& grid, std::size_t a, const Box& box_b, std::size_t b,
                float t2) {
  for (std::uint32_t i = grid.voxel_begin[a]; i < grid.voxel_begin[a + 1]; ++i) {
    const Eigen::Vector3f& p = grid.points[i];
    if (seg::MinDistance2(p, box_b) > t2) continue;
    for (std::uint32_t j = grid.voxel_begin[b]; j < grid.voxel_begin[b + 1]; ++j) {
      if ((grid.points[j] - p).squaredNorm() <= t2) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> EuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& subset,
    const ClusteringOptions& options) {
  std::vector<std::uint32_t> members = subset;
  std::sort(members.begin(), members.end());
  if (members.empty()) return {};
  std::vector<Eigen::Vector3f> selected(members.size());
  for (std::size_t i = 0; i < members.size(); ++i) selected[i] = points[members[i]];

  // Cells of edge tolerance / sqrt(3): every two points of a cell are within the tolerance.
  const double tolerance = options.tolerance;
  const float t2 = static_cast<float>(tolerance * tolerance);
  const seg::SortedGrid grid =
      seg::BuildSortedGrid(selected, tolerance / std::sqrt(3.0) * (1.0 - 1e-6), 0, true);
  const std::size_t cells = grid.num_voxels();
  std::vector<Box> box(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::uint32_t i = grid.voxel_begin[c]; i < grid.voxel_begin[c + 1]; ++i) box[c].Extend(grid.points[i]);
  }

  // Edges between touching cells (each pair tested once, from the cell with the lower key).
  const int threads = omp_get_max_threads();
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> edges(static_cast<std::size_t>(threads));
  std::atomic<bool> cancelled{false};
  const int max_coord = (1 << seg::kAxisBits) - 1;
#pragma omp parallel
  {
    auto& local = edges[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t ci = 0; ci < static_cast<std::int64_t>(cells); ++ci) {
      if (cancelled.load(std::memory_order_relaxed)) continue;
      if ((ci & 65535) == 0 && CancelRequested()) cancelled = true;
      const auto a = static_cast<std::size_t>(ci);
      const Eigen::Vector3i c = grid.BlockCoords(grid.voxel_key[a]);
      for (int dx = -2; dx <= 2; ++dx) {
        for (int dy = -2; dy <= 2; ++dy) {
          const int x = c.x() + dx, y = c.y() + dy;
          if (x < 0 || y < 0 || x > max_coord || y > max_coord) continue;
          const int z_lo = std::max(c.z() - 2, 0), z_hi = std::min(c.z() + 2, max_coord);
          const std::uint64_t key_hi = grid.BlockKey({x, y, z_hi});
          for (std::size_t b = grid.LowerBoundBlock(grid.BlockKey({x, y, z_lo}));
               b < cells && grid.voxel_key[b] <= key_hi; ++b) {
            if (b <= a) continue;
            if (seg::MinDistance2(box[a], box[b]) > t2) continue;
            if (CellsTouch(grid, a, box[b], b, t2)) {
              local.emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
            }
          }
        }
      }
    }
  }
  ThrowIfCancelled();
  seg::UnionFind sets(cells);
  for (const auto& list : edges) {
    for (const auto& [a, b] : list) sets.Union(a, b);
  }

  // Cell of each selected point -> its set; clusters numbered by first (smallest) member.
  std::vector<std::uint32_t> cell_of_unique(grid.points.size());
  for (std::size_t c = 0; c < cells; ++c) {
    for (std::uint32_t i = grid.voxel_begin[c]; i < grid.voxel_begin[c + 1]; ++i) {
      cell_of_unique[i] = static_cast<std::uint32_t>(c);
    }
  }
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> cluster_of_root(cells, kNone);
  std::vector<std::vector<std::uint32_t>> clusters;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const std::uint32_t root = sets.Find(cell_of_unique[grid.unique_of_input[i]]);
    if (cluster_of_root[root] == kNone) {
      cluster_of_root[root] = static_cast<std::uint32_t>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of_root[root]].push_back(members[i]);
  }
  std::vector<std::vector<std::uint32_t>> kept;
  for (auto& cluster : clusters) {
    const auto size = static_cast<std::int64_t>(cluster.size());
    if (size >= options.min_points && size <= options.max_points) kept.push_back(std::move(cluster));
  }
  return kept;
}

std::vector<std::vector<std::uint32_t>> EuclideanClusters(
    const std::vector<Eigen::Vector3f>& points, const ClusteringOptions& options) {
  std::vector<std::uint32_t> all(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  return EuclideanClusters(points, all, options);
}

}  // namespace landmarker
