#include "landmarker/mapping/voxel_grid.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace landmarker {
namespace {

constexpr int kBits = 21;
constexpr std::int64_t kHalf = std::int64_t{1} << (kBits - 1);  // 2^20
constexpr std::uint64_t kMask = (std::uint64_t{1} << kBits) - 1;
constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // never a packed key (those use 63 bits)

std::uint64_t Mix(std::uint64_t x) {  // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

VoxelIndex VoxelIndexOf(const Eigen::Vector3d& world, double size) {
  return {static_cast<std::int64_t>(std::floor(world.x() / size)),
          static_cast<std::int64_t>(std::floor(world.y() / size)),
          static_cast<std::int64_t>(std::floor(world.z() / size))};
}

std::optional<std::uint64_t> PackVoxelKey(const VoxelIndex& index, const VoxelIndex& anchor) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const std::int64_t rel = index[axis] - anchor[axis];
    if (rel <= -kHalf || rel >= kHalf) return std::nullopt;
    key = (key << kBits) | static_cast<std::uint64_t>(rel + kHalf);
  }
  return key;
}

VoxelIndex UnpackVoxelKey(std::uint64_t key, const VoxelIndex& anchor) {
  VoxelIndex index;
  for (int axis = 2; axis >= 0; --axis) {
    index[axis] = static_cast<std::int64_t>(key & kMask) - kHalf + anchor[axis];
    key >>= kBits;
  }
  return index;
}

VoxelAccumulator::VoxelAccumulator(double voxel_size) : size_(voxel_size) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size)) {
    throw ConfigError(fmt::format("voxel size must be positive, got {}", voxel_size));
  }
  slots_.assign(1 << 16, Slot{kEmpty, 0});
}

void VoxelAccumulator::Grow() {
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(old.size() * 2, Slot{kEmpty, 0});
  const std::uint64_t mask = slots_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.key == kEmpty) continue;
    std::uint64_t h = Mix(slot.key) & mask;
    while (slots_[h].key != kEmpty) h = (h + 1) & mask;
    slots_[h] = slot;
  }
}

std::uint32_t VoxelAccumulator::FindOrInsert(std::uint64_t key) {
  const std::uint64_t mask = slots_.size() - 1;
  std::uint64_t h = Mix(key) & mask;
  while (slots_[h].key != kEmpty) {
    if (slots_[h].key == key) return slots_[h].cell;
    h = (h + 1) & mask;
  }
  if (cells_.size() >= std::numeric_limits<std::uint32_t>::max() - 1) {
    throw Error(ErrorKind::kRuntime, "voxel grid: more than 4 billion voxels");
  }
  const auto cell = static_cast<std::uint32_t>(cells_.size());
  slots_[h] = Slot{key, cell};
  cells_.emplace_back();
  if (cells_.size() * 2 > slots_.size()) Grow();
  return cell;
}

void VoxelAccumulator::Add(const PointCloud& cloud, std::uint32_t source) {
  if (cloud.empty()) return;
  if (!anchored_) {
    anchor_ = VoxelIndexOf(cloud.origin + cloud.points.front().cast<double>(), size_);
    anchor_world_ = anchor_.cast<double>() * size_;
    anchored_ = true;
  }
  if (cloud.has_intensity()) has_intensity_ = true;
  const double inv = 1.0 / size_;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d world = cloud.origin + cloud.points[i].cast<double>();
    // Relative to the anchor corner in double: exact enough at any earth coordinate.
    const Eigen::Vector3d rel = world - anchor_world_;
    const VoxelIndex index(static_cast<std::int64_t>(std::floor(rel.x() * inv)) + anchor_.x(),
                           static_cast<std::int64_t>(std::floor(rel.y() * inv)) + anchor_.y(),
                           static_cast<std::int64_t>(std::floor(rel.z() * inv)) + anchor_.z());
    const auto key = PackVoxelKey(index, anchor_);
    if (!key) {
      throw Error(
          ErrorKind::kRuntime,
          fmt::format("voxel grid: point ({:.1f}, {:.1f}, {:.1f}) is more than {:.0f} m from the "
                      "first point at voxel size {} m; use a larger mapping.voxel_size or split "
                      "the drive",
                      world.x(), world.y(), world.z(), static_cast<double>(kHalf - 1) * size_,
                      size_));
    }
    Cell& c = cells_[FindOrInsert(*key)];
    c.sum[0] += rel.x();
    c.sum[1] += rel.y();
    c.sum[2] += rel.z();
    if (cloud.has_intensity()) c.intensity += cloud.intensity[i];
    ++c.count;
    const std::uint32_t s = cloud.has_source() ? cloud.source[i] : source;
    if (c.count == 1 || c.run_source != s) {
      c.run_source = s;
      c.run_count = 0;
    }
    ++c.run_count;
    if (c.run_count > c.best_count) {
      c.best_count = c.run_count;
      c.best_source = s;
    }
  }
  points_ += cloud.size();
}

PointCloud VoxelAccumulator::Centroids(const Eigen::Vector3d& origin) const {
  PointCloud out;
  out.origin = origin;
  out.points.reserve(cells_.size());
  out.source.reserve(cells_.size());
  if (has_intensity_) out.intensity.reserve(cells_.size());
  const Eigen::Vector3d shift = anchor_world_ - origin;
  for (const Cell& c : cells_) {
    const double n = c.count;
    out.points.emplace_back(
        (Eigen::Vector3d(c.sum[0] / n, c.sum[1] / n, c.sum[2] / n) + shift).cast<float>());
    out.source.push_back(c.best_source);
    if (has_intensity_) out.intensity.push_back(static_cast<float>(c.intensity / n));
  }
  return out;
}

PointCloud VoxelDownsample(const PointCloud& cloud, double voxel_size) {
  VoxelAccumulator grid(voxel_size);
  grid.Add(cloud);
  PointCloud out = grid.Centroids(cloud.origin);
  if (!cloud.has_source()) out.source.clear();
  return out;
}

}  // namespace landmarker
