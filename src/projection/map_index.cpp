#include "landmarker/projection/map_index.h"

#include "landmarker/core/log.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace landmarker {
namespace {

constexpr int kAxisBits = 21;
constexpr std::int64_t kAxisCells = std::int64_t{1} << kAxisBits;

void PointBounds(const std::vector<Eigen::Vector3f>& points, Eigen::Vector3f& lo, Eigen::Vector3f& hi) {
  lo = Eigen::Vector3f::Zero();
  hi = Eigen::Vector3f::Zero();
  if (points.empty()) return;
  lo = hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

// The cell side actually used: the requested one, enlarged if the extent would not fit the key.
double FittingCellSize(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, double requested) {
  const double extent = static_cast<double>((hi - lo).maxCoeff());
  double size = requested;
  while (extent / size >= static_cast<double>(kAxisCells - 1)) size *= 2.0;
  return size;
}

// (key, index) pairs sorted by key: points grouped by the cell of side `size` they fall in.
std::vector<std::pair<std::uint64_t, std::uint32_t>> SortedByCell(
    const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& lo, double size) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  const double inv = 1.0 / size;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = (points[i] - lo).cast<double>() * inv;
    const auto ix = static_cast<std::uint64_t>(std::clamp<double>(std::floor(q.x()), 0, kAxisCells - 1));
    const auto iy = static_cast<std::uint64_t>(std::clamp<double>(std::floor(q.y()), 0, kAxisCells - 1));
    const auto iz = static_cast<std::uint64_t>(std::clamp<double>(std::floor(q.z()), 0, kAxisCells - 1));
    keyed[i] = {(ix << (2 * kAxisBits)) | (iy << kAxisBits) | iz, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  return keyed;
}

// Voxels with fewer points than this borrow the estimate of their fullest neighbour, or get the
// smallest footprint when no neighbour has this many.
constexpr std::size_t kReliableCount = 6;

// A voxel is planar when its smallest spread is below this fraction of the middle one.
constexpr double kPlanarRatio = 0.1;
// ... and linear when its middle spread is below this fraction of the largest one.
constexpr double kLinearRatio = 0.05;

struct VoxelSurface {
  double spacing = 0.0;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  bool linear = false;
};

// Mean spacing of the points of one voxel: the area they cover (from their covariance: a
// uniform a x b patch has variances a^2/12 and b^2/12) shared among them, or the step along
// them when they are (nearly) a line, whichever is larger. Few points: voxel / sqrt(n), the
// spacing of n points on a surface crossing the whole voxel. The normal is the direction of
// least spread when the points are flat.
VoxelSurface VoxelEstimate(const std::vector<Eigen::Vector3f>& points,
                           const std::vector<std::pair<std::uint64_t, std::uint32_t>>& keyed,
                           std::size_t begin, std::size_t end, double voxel) {
  const double n = static_cast<double>(end - begin);
  VoxelSurface out;
  if (end - begin < kReliableCount) {
    out.spacing = voxel / std::sqrt(n);
    return out;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t k = begin; k < end; ++k) mean += points[keyed[k].second].cast<double>();
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = begin; k < end; ++k) {
    const Eigen::Vector3d d = points[keyed[k].second].cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= n;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov, Eigen::ComputeEigenvectors);
  const double l1 = std::max(eig.eigenvalues()(2), 0.0), l2 = std::max(eig.eigenvalues()(1), 0.0);
  const double l3 = std::max(eig.eigenvalues()(0), 0.0);
  const double area = 12.0 * std::sqrt(l1 * l2);
  const double along = std::sqrt(12.0 * l1) / n;
  out.spacing = std::max(std::sqrt(area / n), along);
  if (l2 > 0.0 && l3 < kPlanarRatio * l2) {
    out.normal = eig.eigenvectors().col(0).normalized().cast<float>();
  }
  out.linear = l2 < kLinearRatio * l1;
  return out;
}

}  // namespace

SurfaceEstimate EstimateSurfaces(const std::vector<Eigen::Vector3f>& points,
                                 const ProjectionOptions& options) {
  const auto lo_clamp = static_cast<float>(options.footprint_min_m);
  const auto hi_clamp = static_cast<float>(options.footprint_max_m);
  SurfaceEstimate result;
  result.footprint.assign(points.size(), hi_clamp);
  result.normal.assign(points.size(), Eigen::Vector3f::Zero());
  result.linear.assign(points.size(), 0);
  if (points.empty()) return result;
  Eigen::Vector3f lo, hi;
  PointBounds(points, lo, hi);
  const double voxel = FittingCellSize(lo, hi, options.footprint_voxel_m);
  const auto keyed = SortedByCell(points, lo, voxel);

  // One estimate per occupied voxel, from the spread of its points.
  struct Voxel {
    std::uint64_t key;
    std::size_t begin, end;
    double spacing;
    Eigen::Vector3f normal;
    bool linear;
  };
  std::vector<Voxel> voxels;
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    const VoxelSurface surface = VoxelEstimate(points, keyed, begin, end, voxel);
    voxels.push_back({keyed[begin].first, begin, end, surface.spacing, surface.normal, surface.linear});
    begin = end;
  }
  // A voxel with few points usually holds the edge of a surface that continues next door: it
  // takes the estimate of its fullest neighbour (a lone count would give a huge footprint and
  // bloat the silhouettes of objects in the depth buffer).
  const auto count = [&](const Voxel& v) { return v.end - v.begin; };
  std::vector<double> spacing(voxels.size());
  for (std::size_t n = 0; n < voxels.size(); ++n) {
    spacing[n] = voxels[n].spacing;
    if (count(voxels[n]) >= kReliableCount) continue;
    std::size_t best = 0;
    const std::uint64_t key = voxels[n].key;
    const auto ix = static_cast<std::int64_t>(key >> (2 * kAxisBits));
    const auto iy = static_cast<std::int64_t>((key >> kAxisBits) & (kAxisCells - 1));
    const auto iz = static_cast<std::int64_t>(key & (kAxisCells - 1));
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::int64_t x = ix + dx, y = iy + dy, z = iz + dz;
          if ((dx == 0 && dy == 0 && dz == 0) || x < 0 || y < 0 || z < 0 || x >= kAxisCells ||
              y >= kAxisCells || z >= kAxisCells) {
            continue;
          }
          const std::uint64_t k = (static_cast<std::uint64_t>(x) << (2 * kAxisBits)) |
                                  (static_cast<std::uint64_t>(y) << kAxisBits) |
                                  static_cast<std::uint64_t>(z);
          const auto it = std::lower_bound(voxels.begin(), voxels.end(), k,
                                           [](const Voxel& v, std::uint64_t q) { return v.key < q; });
          if (it == voxels.end() || it->key != k) continue;
          if (count(*it) > best) {
            best = count(*it);
            if (best >= kReliableCount) spacing[n] = it->spacing;
          }
        }
      }
    }
    // No well-sampled surface around: stray returns (noise, dust) or a surface seen too sparsely
    // to trust; drawn as single pixels rather than as the big splats their lone counts would
    // give (hole filling still closes gaps between sparse points of a real surface).
    if (best < kReliableCount) spacing[n] = 0.0;
  }
  const bool fixed = options.footprint_m > 0.0;
  for (std::size_t n = 0; n < voxels.size(); ++n) {
    const float value = fixed ? static_cast<float>(options.footprint_m)
                              : std::clamp(static_cast<float>(spacing[n]), lo_clamp, hi_clamp);
    for (std::size_t k = voxels[n].begin; k < voxels[n].end; ++k) {
      result.footprint[keyed[k].second] = value;
      result.normal[keyed[k].second] = voxels[n].normal;
      result.linear[keyed[k].second] = voxels[n].linear ? 1 : 0;
    }
  }
  return result;
}

MapIndex BuildMapIndex(const PointCloud& map, const ProjectionOptions& options) {
  MapIndex index;
  const auto& points = map.points;
  PointBounds(points, index.lo, index.hi);
  index.cell_size = FittingCellSize(index.lo, index.hi, options.grid_cell_m);
  const SurfaceEstimate surface = EstimateSurfaces(points, options);
  const std::vector<float>& footprint = surface.footprint;
  const auto keyed = SortedByCell(points, index.lo, index.cell_size);

  index.points.resize(points.size());
  index.footprint.resize(points.size());
  index.normal.resize(points.size());
  index.linear.resize(points.size());
  index.map_index.resize(points.size());
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    MapCell cell;
    cell.begin = static_cast<std::uint32_t>(begin);
    cell.end = static_cast<std::uint32_t>(end);
    cell.lo = cell.hi = points[keyed[begin].second];
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t i = keyed[k].second;
      index.points[k] = points[i];
      index.footprint[k] = footprint[i];
      index.normal[k] = surface.normal[i];
      index.linear[k] = surface.linear[i];
      index.map_index[k] = i;
      cell.lo = cell.lo.cwiseMin(points[i]);
      cell.hi = cell.hi.cwiseMax(points[i]);
    }
    index.cells.push_back(cell);
    begin = end;
  }
  if (!footprint.empty()) {
    std::vector<float> sorted = footprint;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    index.median_footprint = sorted[sorted.size() / 2];
  }
  LogDebug("map index: {} points in {} cells of {:.2f} m, median footprint {:.3f} m",
           index.size(), index.cells.size(), index.cell_size, index.median_footprint);
  return index;
}

}  // namespace landmarker
