#include "landmarker/segmentation/normals.h"

#include "landmarker/core/cancel.h"
#include "sorted_grid.h"
#include "symmetric_eigen.h"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <limits>

namespace landmarker {
namespace {

using seg::Box;
using seg::SortedGrid;

/// Zeroth, first and second moments of a weighted point set about a reference point.
struct Moments {
  double n = 0.0;
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;

  void AddPoint(const Eigen::Vector3d& d, double w) {
    n += w;
    s1 += w * d;
    xx += w * d.x() * d.x();
    xy += w * d.x() * d.y();
    xz += w * d.x() * d.z();
    yy += w * d.y() * d.y();
    yz += w * d.y() * d.z();
    zz += w * d.z() * d.z();
  }
  /// Adds a set given by its weight, centroid offset `d` (centroid - reference) and its scatter
  /// about its own centroid (parallel-axis theorem).
  void AddSet(double w, const Eigen::Vector3d& d, const double* scatter) {
    n += w;
    s1 += w * d;
    xx += scatter[0] + w * d.x() * d.x();
    xy += scatter[1] + w * d.x() * d.y();
    xz += scatter[2] + w * d.x() * d.z();
    yy += scatter[3] + w * d.y() * d.y();
    yz += scatter[4] + w * d.y() * d.z();
    zz += scatter[5] + w * d.z() * d.z();
  }
  /// The same moments about reference b, given e = a - b for the current reference a.
  Moments Shifted(const Eigen::Vector3d& e) const {
    Moments m = *this;
    m.s1 = s1 + n * e;
    m.xx = xx + 2 * s1.x() * e.x() + n * e.x() * e.x();
    m.xy = xy + s1.x() * e.y() + e.x() * s1.y() + n * e.x() * e.y();
    m.xz = xz + s1.x() * e.z() + e.x() * s1.z() + n * e.x() * e.z();
    m.yy = yy + 2 * s1.y() * e.y() + n * e.y() * e.y();
    m.yz = yz + s1.y() * e.z() + e.y() * s1.z() + n * e.y() * e.z();
    m.zz = zz + 2 * s1.z() * e.z() + n * e.z() * e.z();
    return m;
  }
};

struct VoxelStats {
  Box box;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3f centroid_f = Eigen::Vector3f::Zero();
  double n = 0.0;
  double scatter[6] = {0, 0, 0, 0, 0, 0};  // about the centroid: xx xy xz yy yz zz
};

std::vector<VoxelStats> ComputeVoxelStats(const SortedGrid& grid) {
  std::vector<VoxelStats> stats(grid.num_voxels());
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::int64_t v = 0; v < static_cast<std::int64_t>(grid.num_voxels()); ++v) {
    VoxelStats& s = stats[static_cast<std::size_t>(v)];
    const std::uint32_t first = grid.voxel_begin[static_cast<std::size_t>(v)];
    const std::uint32_t last = grid.voxel_begin[static_cast<std::size_t>(v) + 1];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::uint32_t i = first; i < last; ++i) {
      s.box.Extend(grid.points[i]);
      s.n += grid.weight[i];
      sum += grid.weight[i] * grid.points[i].cast<double>();
    }
    s.centroid = sum / s.n;
    s.centroid_f = s.centroid.cast<float>();
    for (std::uint32_t i = first; i < last; ++i) {
      const Eigen::Vector3d d = grid.points[i].cast<double>() - s.centroid;
      const double w = grid.weight[i];
      s.scatter[0] += w * d.x() * d.x();
      s.scatter[1] += w * d.x() * d.y();
      s.scatter[2] += w * d.x() * d.z();
      s.scatter[3] += w * d.y() * d.y();
      s.scatter[4] += w * d.y() * d.z();
      s.scatter[5] += w * d.z() * d.z();
    }
  }
  return stats;
}

void AddVoxel(Moments& m, const VoxelStats& w, const Eigen::Vector3d& reference) {
  m.AddSet(w.n, w.centroid - reference, w.scatter);
}

struct LocalFit {
  Eigen::Vector3f normal = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  float linearity = 0.0f;
  float axis_vertical = 0.0f;
};

LocalFit FitOf(const Moments& m, const Eigen::Vector3f& point, const Eigen::Vector3d& viewpoint,
               bool with_shape) {
  LocalFit fit;
  if (m.n < 3.0) return fit;
  const Eigen::Vector3d mean = m.s1 / m.n;
  Eigen::Matrix3d c;
  c(0, 0) = m.xx / m.n - mean.x() * mean.x();
  c(0, 1) = m.xy / m.n - mean.x() * mean.y();
  c(0, 2) = m.xz / m.n - mean.x() * mean.z();
  c(1, 1) = m.yy / m.n - mean.y() * mean.y();
  c(1, 2) = m.yz / m.n - mean.y() * mean.z();
  c(2, 2) = m.zz / m.n - mean.z() * mean.z();
  c(1, 0) = c(0, 1);
  c(2, 0) = c(0, 2);
  c(2, 1) = c(1, 2);
  if (!(c.trace() > 1e-14)) return fit;
  const Eigen::Vector3d values = seg::SymmetricEigenvalues(c);
  Eigen::Vector3d normal = seg::SymmetricEigenvector(c, values[0]);
  const Eigen::Vector3d to_view = viewpoint - (point.cast<double>());
  if (to_view.dot(normal) < 0.0) normal = -normal;
  fit.normal = normal.cast<float>();
  if (with_shape && values[2] > 0.0) {
    fit.linearity = static_cast<float>((values[2] - values[1]) / values[2]);
    fit.axis_vertical = static_cast<float>(std::abs(seg::SymmetricEigenvector(c, values[2]).z()));
  }
  return fit;
}

}  // namespace

namespace {

NormalsAndShape Estimate(const std::vector<Eigen::Vector3f>& points, const NormalOptions& options,
                         bool with_shape) {
  const std::size_t n = points.size();
  NormalsAndShape result;
  result.normals.resize(n);
  if (with_shape) {
    result.linearity.resize(n);
    result.axis_vertical.resize(n);
  }
  if (n == 0) return result;
  const int cells = options.cells_per_radius > 0 ? options.cells_per_radius
                                                 : (options.approximate ? 8 : 2);
  const double radius = options.radius;
  const float r2 = static_cast<float>(radius * radius);
  const SortedGrid grid = seg::BuildSortedGrid(points, radius / cells, /*block_shift=*/2, /*dedupe=*/true);
  const std::vector<VoxelStats> voxels = ComputeVoxelStats(grid);

  std::vector<Box> block_box(grid.num_blocks());
  for (std::size_t b = 0; b < grid.num_blocks(); ++b) {
    for (std::uint32_t v = grid.block_begin[b]; v < grid.block_begin[b + 1]; ++v) {
      block_box[b].Extend(voxels[v].box);
    }
  }

  std::vector<LocalFit> unique_fits(grid.points.size());
  const double block_edge = grid.block_edge();
  const int max_block = (1 << (seg::kAxisBits - grid.block_shift)) - 1;
  const auto block_index = [&](double coordinate, int axis) {
    const double q = std::floor((coordinate - grid.origin[axis]) / block_edge);
    return static_cast<int>(std::clamp(q, 0.0, static_cast<double>(max_block)));
  };

  // Exceptions must not leave an OpenMP region: remember the request and throw after it.
  std::atomic<bool> cancelled{false};
#pragma omp parallel
  {
    std::vector<std::uint32_t> block_candidates, voxel_candidates;
    block_candidates.reserve(4096);
    voxel_candidates.reserve(1024);
#pragma omp for schedule(dynamic, 8)
    for (std::int64_t bi = 0; bi < static_cast<std::int64_t>(grid.num_blocks()); ++bi) {
      const std::size_t b = static_cast<std::size_t>(bi);
      if (cancelled.load(std::memory_order_relaxed)) continue;
      if ((b & 255) == 0 && CancelRequested()) cancelled = true;
      const Box& bbox = block_box[b];
      const Eigen::Vector3d block_ref = bbox.center().cast<double>();
      Moments block_sum;
      block_candidates.clear();
      // Every voxel within the radius of the block's box, from the blocks around it.
      Eigen::Vector3i lo, hi;
      for (int a = 0; a < 3; ++a) {
        lo[a] = block_index(bbox.lo[a] - radius, a);
        hi[a] = block_index(bbox.hi[a] + radius, a);
      }
      for (int bx = lo.x(); bx <= hi.x(); ++bx) {
        for (int by = lo.y(); by <= hi.y(); ++by) {
          const std::uint64_t key_hi = grid.BlockKey({bx, by, hi.z()});
          for (std::size_t o = grid.LowerBoundBlock(grid.BlockKey({bx, by, lo.z()}));
               o < grid.num_blocks() && grid.block_key[o] <= key_hi; ++o) {
            if (seg::MinDistance2(bbox, block_box[o]) > r2) continue;
            for (std::uint32_t w = grid.block_begin[o]; w < grid.block_begin[o + 1]; ++w) {
              const Box& wbox = voxels[w].box;
              if (seg::MinDistance2(bbox, wbox) > r2) continue;
              if (seg::MaxDistance2(bbox, wbox) <= r2) {
                AddVoxel(block_sum, voxels[w], block_ref);
              } else {
                block_candidates.push_back(w);
              }
            }
          }
        }
      }
      for (std::uint32_t v = grid.block_begin[b]; v < grid.block_begin[b + 1]; ++v) {
        const Box& vbox = voxels[v].box;
        const Eigen::Vector3d ref = vbox.center().cast<double>();
        Moments voxel_sum = block_sum.Shifted(block_ref - ref);
        voxel_candidates.clear();
        for (std::uint32_t w : block_candidates) {
          const Box& wbox = voxels[w].box;
          if (seg::MinDistance2(vbox, wbox) > r2) continue;
          if (seg::MaxDistance2(vbox, wbox) <= r2) {
            AddVoxel(voxel_sum, voxels[w], ref);
          } else {
            voxel_candidates.push_back(w);
          }
        }
        for (std::uint32_t i = grid.voxel_begin[v]; i < grid.voxel_begin[v + 1]; ++i) {
          const Eigen::Vector3f& p = grid.points[i];
          Moments sum = voxel_sum;
          for (std::uint32_t w : voxel_candidates) {
            const VoxelStats& ws = voxels[w];
            if (options.approximate) {
              if ((ws.centroid_f - p).squaredNorm() <= r2) AddVoxel(sum, ws, ref);
              continue;
            }
            if (seg::MinDistance2(p, ws.box) > r2) continue;
            if (seg::MaxDistance2(p, ws.box) <= r2) {
              AddVoxel(sum, ws, ref);
              continue;
            }
            for (std::uint32_t j = grid.voxel_begin[w]; j < grid.voxel_begin[w + 1]; ++j) {
              if ((grid.points[j] - p).squaredNorm() <= r2) {
                sum.AddPoint(grid.points[j].cast<double>() - ref, grid.weight[j]);
              }
            }
          }
          unique_fits[i] = FitOf(sum, p, options.viewpoint, with_shape);
        }
      }
    }
  }

  ThrowIfCancelled();
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const LocalFit& fit = unique_fits[grid.unique_of_input[k]];
    result.normals[k] = fit.normal;
    if (with_shape) {
      result.linearity[k] = fit.linearity;
      result.axis_vertical[k] = fit.axis_vertical;
    }
  }
  return result;
}

}  // namespace

std::vector<Eigen::Vector3f> EstimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             const NormalOptions& options) {
  return Estimate(points, options, /*with_shape=*/false).normals;
}

NormalsAndShape EstimateNormalsAndShape(const std::vector<Eigen::Vector3f>& points,
                                        const NormalOptions& options) {
  return Estimate(points, options, /*with_shape=*/true);
}

}  // namespace landmarker
