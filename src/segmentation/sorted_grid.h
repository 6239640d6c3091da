#pragma once
// A sorted voxel grid (private to the segmentation module): points ordered by a 63-bit key made
// of block coordinates then voxel coordinates inside the block, exact duplicates merged into one
// point with a multiplicity. Voxels and blocks are contiguous ranges, found by binary search, so
// there is no hash table and no per-voxel allocation.

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <vector>

namespace landmarker::seg {

/// Bits per axis of a voxel coordinate: 2^21 voxels per axis.
inline constexpr int kAxisBits = 21;

struct SortedGrid {
  double voxel = 1.0;                    ///< voxel edge [m]
  int block_shift = 0;                   ///< a block is 2^block_shift voxels per axis
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< min corner of voxel (0,0,0) [m]

  std::vector<Eigen::Vector3f> points;   ///< unique points, sorted by voxel key
  std::vector<std::uint32_t> weight;     ///< multiplicity of each unique point
  std::vector<std::uint32_t> unique_of_input;  ///< input index -> unique point index
  std::vector<std::uint64_t> voxel_key;  ///< ascending, one per occupied voxel
  std::vector<std::uint32_t> voxel_begin;  ///< voxel v holds points [begin[v], begin[v+1])
  std::vector<std::uint64_t> block_key;  ///< ascending, one per occupied block
  std::vector<std::uint32_t> block_begin;  ///< block b holds voxels [begin[b], begin[b+1])

  std::size_t num_voxels() const { return voxel_key.size(); }
  std::size_t num_blocks() const { return block_key.size(); }
  double block_edge() const { return voxel * static_cast<double>(1 << block_shift); }

  /// Integer voxel coordinates of a point (may be out of range for points not in the grid).
  Eigen::Vector3i VoxelOf(const Eigen::Vector3f& p) const;
  std::uint64_t BlockKey(const Eigen::Vector3i& block) const;
  /// First block with key >= `key` (num_blocks() if none).
  std::size_t LowerBoundBlock(std::uint64_t key) const;
  Eigen::Vector3i BlockCoords(std::uint64_t block_key) const;
};

/// Builds the grid over `points` (all finite). `dedupe` merges exact duplicates. Throws
/// Error(kInput) when the extent needs more than 2^21 voxels per axis.
SortedGrid BuildSortedGrid(const std::vector<Eigen::Vector3f>& points, double voxel,
                           int block_shift, bool dedupe);

/// Axis-aligned bounds of a set of points.
struct Box {
  Eigen::Vector3f lo{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                     std::numeric_limits<float>::max()};
  Eigen::Vector3f hi{-std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                     -std::numeric_limits<float>::max()};
  void Extend(const Eigen::Vector3f& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void Extend(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Eigen::Vector3f center() const { return 0.5f * (lo + hi); }
};

/// Squared smallest / largest distance between any point of `a` and any point of `b`.
inline float MinDistance2(const Box& a, const Box& b) {
  const Eigen::Vector3f gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0f);
  return gap.squaredNorm();
}
inline float MaxDistance2(const Box& a, const Box& b) {
  const Eigen::Vector3f span = (a.hi - b.lo).cwiseAbs().cwiseMax((b.hi - a.lo).cwiseAbs());
  return span.squaredNorm();
}
inline float MinDistance2(const Eigen::Vector3f& p, const Box& b) {
  const Eigen::Vector3f gap = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(0.0f);
  return gap.squaredNorm();
}
inline float MaxDistance2(const Eigen::Vector3f& p, const Box& b) {
  const Eigen::Vector3f span = (p - b.lo).cwiseAbs().cwiseMax((b.hi - p).cwiseAbs());
  return span.squaredNorm();
}

/// Sorts in parallel (two halves on two threads, then a merge); deterministic.
void ParallelSort(std::vector<std::pair<std::uint64_t, std::uint32_t>>& items);

}  // namespace landmarker::seg
