#include "sorted_grid.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace landmarker::seg {
namespace {

constexpr std::int64_t kAxisCells = std::int64_t{1} << kAxisBits;

bool PointLess(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

}  // namespace

void ParallelSort(std::vector<std::pair<std::uint64_t, std::uint32_t>>& items) {
  const std::size_t n = items.size();
  if (n < 200000 || omp_get_max_threads() < 2) {
    std::sort(items.begin(), items.end());
    return;
  }
  const auto middle = items.begin() + static_cast<std::ptrdiff_t>(n / 2);
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    std::sort(items.begin(), middle);
#pragma omp section
    std::sort(middle, items.end());
  }
  std::inplace_merge(items.begin(), middle, items.end());
}

Eigen::Vector3i SortedGrid::VoxelOf(const Eigen::Vector3f& p) const {
  const Eigen::Vector3d q = (p.cast<double>() - origin) / voxel;
  return Eigen::Vector3i(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                         static_cast<int>(std::floor(q.z())));
}

std::uint64_t SortedGrid::BlockKey(const Eigen::Vector3i& b) const {
  const int bits = kAxisBits - block_shift;
  return (static_cast<std::uint64_t>(b.x()) << (2 * bits)) |
         (static_cast<std::uint64_t>(b.y()) << bits) | static_cast<std::uint64_t>(b.z());
}

Eigen::Vector3i SortedGrid::BlockCoords(std::uint64_t key) const {
  const int bits = kAxisBits - block_shift;
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
  return Eigen::Vector3i(static_cast<int>((key >> (2 * bits)) & mask),
                         static_cast<int>((key >> bits) & mask), static_cast<int>(key & mask));
}

std::size_t SortedGrid::LowerBoundBlock(std::uint64_t key) const {
  return static_cast<std::size_t>(std::lower_bound(block_key.begin(), block_key.end(), key) -
                                  block_key.begin());
}

SortedGrid BuildSortedGrid(const std::vector<Eigen::Vector3f>& points, double voxel,
                           int block_shift, bool dedupe) {
  SortedGrid grid;
  grid.voxel = voxel;
  grid.block_shift = block_shift;
  const std::size_t n = points.size();
  if (n == 0) {
    grid.voxel_begin = {0};
    grid.block_begin = {0};
    return grid;
  }
  Eigen::Vector3f lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // One voxel of margin below so that floor() never goes negative through rounding.
  grid.origin = lo.cast<double>() - Eigen::Vector3d::Constant(voxel);
  const double cells = ((hi - lo).cast<double>().maxCoeff() / voxel) + 3.0;
  if (cells >= static_cast<double>(kAxisCells)) {
    throw Error(ErrorKind::kInput,
                fmt::format("cloud extent {:.0f} m is too large for a {} m grid (at most {} "
                            "cells per axis): crop or tile the map",
                            (hi - lo).maxCoeff(), voxel, kAxisCells));
  }

  const int local_bits = block_shift;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    const Eigen::Vector3i v = grid.VoxelOf(points[static_cast<std::size_t>(i)]);
    const Eigen::Vector3i b(v.x() >> block_shift, v.y() >> block_shift, v.z() >> block_shift);
    const std::uint64_t local_mask = (std::uint64_t{1} << local_bits) - 1;
    const std::uint64_t local = ((static_cast<std::uint64_t>(v.x()) & local_mask) << (2 * local_bits)) |
                                ((static_cast<std::uint64_t>(v.y()) & local_mask) << local_bits) |
                                (static_cast<std::uint64_t>(v.z()) & local_mask);
    keyed[static_cast<std::size_t>(i)] = {(grid.BlockKey(b) << (3 * local_bits)) | local,
                                          static_cast<std::uint32_t>(i)};
  }
  ParallelSort(keyed);

  // Voxel runs, then (optionally) duplicates inside each run.
  std::vector<std::uint32_t> run_begin;
  run_begin.reserve(n / 4 + 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      run_begin.push_back(static_cast<std::uint32_t>(i));
      grid.voxel_key.push_back(keyed[i].first);
    }
  }
  run_begin.push_back(static_cast<std::uint32_t>(n));
  const std::size_t num_voxels = grid.voxel_key.size();

  grid.unique_of_input.assign(n, 0);
  if (dedupe) {
    // Sort each run by coordinates (ties by index, for determinism) and count unique points.
    std::vector<std::uint32_t> unique_count(num_voxels);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t v = 0; v < static_cast<std::int64_t>(num_voxels); ++v) {
      auto first = keyed.begin() + run_begin[static_cast<std::size_t>(v)];
      auto last = keyed.begin() + run_begin[static_cast<std::size_t>(v) + 1];
      std::sort(first, last, [&](const auto& a, const auto& b) {
        const auto& pa = points[a.second];
        const auto& pb = points[b.second];
        if (PointLess(pa, pb)) return true;
        if (PointLess(pb, pa)) return false;
        return a.second < b.second;
      });
      std::uint32_t count = 0;
      for (auto it = first; it != last; ++it) {
        if (it == first || points[it->second] != points[(it - 1)->second]) ++count;
      }
      unique_count[static_cast<std::size_t>(v)] = count;
    }
    grid.voxel_begin.resize(num_voxels + 1);
    grid.voxel_begin[0] = 0;
    for (std::size_t v = 0; v < num_voxels; ++v) {
      grid.voxel_begin[v + 1] = grid.voxel_begin[v] + unique_count[v];
    }
    grid.points.resize(grid.voxel_begin[num_voxels]);
    grid.weight.assign(grid.points.size(), 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t v = 0; v < static_cast<std::int64_t>(num_voxels); ++v) {
      std::int64_t out = static_cast<std::int64_t>(grid.voxel_begin[static_cast<std::size_t>(v)]) - 1;
      const std::uint32_t first = run_begin[static_cast<std::size_t>(v)];
      const std::uint32_t last = run_begin[static_cast<std::size_t>(v) + 1];
      for (std::uint32_t i = first; i < last; ++i) {
        const Eigen::Vector3f& p = points[keyed[i].second];
        if (i == first || p != points[keyed[i - 1].second]) {
          ++out;
          grid.points[static_cast<std::size_t>(out)] = p;
        }
        ++grid.weight[static_cast<std::size_t>(out)];
        grid.unique_of_input[keyed[i].second] = static_cast<std::uint32_t>(out);
      }
    }
  } else {
    grid.voxel_begin = run_begin;
    grid.points.resize(n);
    grid.weight.assign(n, 1);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
      const auto& [key, index] = keyed[static_cast<std::size_t>(i)];
      grid.points[static_cast<std::size_t>(i)] = points[index];
      grid.unique_of_input[index] = static_cast<std::uint32_t>(i);
    }
  }

  // Blocks: runs of equal block keys over the voxels.
  for (std::size_t v = 0; v < num_voxels; ++v) {
    const std::uint64_t bk = grid.voxel_key[v] >> (3 * local_bits);
    if (grid.block_key.empty() || grid.block_key.back() != bk) {
      grid.block_key.push_back(bk);
      grid.block_begin.push_back(static_cast<std::uint32_t>(v));
    }
  }
  grid.block_begin.push_back(static_cast<std::uint32_t>(num_voxels));
  return grid;
}

}  // namespace landmarker::seg
