#pragma once
// Voxel downsampling with a hash grid. Voxel coordinates are floor(world / size) in int64 and
// are packed into 64-bit keys relative to an anchor voxel (21 bits per axis: +-1,048,575
// voxels, e.g. +-52 km at 5 cm), so no int32 index overflows as in PCL's VoxelGrid; a point
// beyond that range raises an error instead of colliding silently. Each voxel keeps the
// centroid of its points (double sums), their mean intensity, and as `source` the scan that put
// the most points into it (ties: the earlier scan). Output order is the order voxels were first
// touched, so results are deterministic.

#include "landmarker/core/point_cloud.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace landmarker {

using VoxelIndex = Eigen::Matrix<std::int64_t, 3, 1>;

/// floor(world / size) per axis.
VoxelIndex VoxelIndexOf(const Eigen::Vector3d& world, double size);

/// 21 bits per axis relative to `anchor`; nothing when an axis is more than 2^20 - 1 voxels away.
std::optional<std::uint64_t> PackVoxelKey(const VoxelIndex& index, const VoxelIndex& anchor);
VoxelIndex UnpackVoxelKey(std::uint64_t key, const VoxelIndex& anchor);

/// Accumulates clouds voxel by voxel; memory grows with the number of occupied voxels.
class VoxelAccumulator {
 public:
  explicit VoxelAccumulator(double voxel_size);

  /// Adds every point of `cloud` (world = cloud.origin + point) as coming from scan `source`
  /// (cloud.source, when present, takes precedence per point). Throws Error(kRuntime) when a
  /// point lies outside the key range around the first point added.
  void Add(const PointCloud& cloud, std::uint32_t source = 0);
  /// One point per voxel, local to `origin` (world = origin + point), with intensity (if the
  /// input had it) and source channels.
  PointCloud Centroids(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) const;
  std::size_t voxel_count() const { return cells_.size(); }
  std::uint64_t point_count() const { return points_; }

 private:
  struct Cell {
    double sum[3] = {0, 0, 0};  // relative to the anchor voxel's corner
    double intensity = 0;
    std::uint32_t count = 0;
    std::uint32_t run_source = 0, run_count = 0;    // the scan adding points now
    std::uint32_t best_source = 0, best_count = 0;  // the scan with the most points so far
  };
  std::uint32_t FindOrInsert(std::uint64_t key);
  void Grow();

  double size_;
  bool anchored_ = false;
  VoxelIndex anchor_ = VoxelIndex::Zero();
  Eigen::Vector3d anchor_world_ = Eigen::Vector3d::Zero();
  struct Slot {
    std::uint64_t key;   // kEmpty marks a free slot
    std::uint32_t cell;  // index into cells_
  };
  std::vector<Slot> slots_;  // open addressing with linear probing, load factor <= 0.5
  std::vector<Cell> cells_;  // in first-touch order
  bool has_intensity_ = false;
  std::uint64_t points_ = 0;
};

/// One-shot downsampling of a cloud (source taken from cloud.source when present).
PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_size);

}  // namespace landmarker
