#include "landmarker/segmentation/cluster_geometry.h"

#include "sorted_grid.h"
#include "symmetric_eigen.h"
#include "xy_cells.h"

#include <algorithm>
#include <cmath>

namespace landmarker {
namespace {

constexpr double kClutterMaxWidth = 2.0;       // wider clusters get no clutter figure [m]
constexpr double kClutterRing[2] = {0.2, 0.7};  // ring outside the cluster's radius [m]
constexpr double kClutterAboveGround = 0.5;    // ignore the ground and curbs [m]
constexpr double kOccluderMinGap = 0.5;          // smaller gaps need no explanation [m]
constexpr double kOccluderClearance = 0.3;       // an occluder stands outside the radius + this [m]
constexpr double kOccluderBand = 0.5;            // it reaches up to the cluster's lowest point [m]
constexpr double kOccluderAboveGround = 0.3;     // and is not the ground or a curb [m]
constexpr std::size_t kOccluderMinPoints = 10;

/// The p-th percentile (0-100) of `values` by rank (reorders them).
float Percentile(std::vector<float>& values, double p) {
  const auto rank = static_cast<std::size_t>(
      std::floor(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
  return values[rank];
}

/// Extent of 2-D points along their main direction (rotation invariant width).
double MainExtent(const std::vector<Eigen::Vector2d>& xy) {
  if (xy.size() < 2) return 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : xy) mean += p;
  mean /= static_cast<double>(xy.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : xy) {
    const Eigen::Vector2d d = p - mean;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const Eigen::Vector2d axis(std::cos(angle), std::sin(angle));
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& p : xy) {
    const double t = axis.dot(p);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  return hi - lo;
}

}  // namespace

MapContext::MapContext(const std::vector<Eigen::Vector3f>& points,
                       const std::vector<std::uint32_t>& subset,
                       const ClusterGeometryOptions& options)
    : options_(options) {
  const std::size_t n = subset.empty() ? points.size() : subset.size();
  auto index = [&](std::size_t i) { return subset.empty() ? static_cast<std::uint32_t>(i) : subset[i]; };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
  // The same cell rule as the queries (ForEachXyColumn): a point on a cell edge must be
  // keyed into the cell a query looks it up in.
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(n); ++k) {
    const std::uint32_t i = index(static_cast<std::size_t>(k));
    const Eigen::Vector3f& p = points[i];
    keyed[static_cast<std::size_t>(k)] = {seg::XyCellKeyOf(p.x(), p.y(), options.ground_cell), i};
  }
  seg::ParallelSort(keyed);
  points_.resize(n);
  for (std::size_t k = 0; k < n; ++k) points_[k] = points[keyed[k].second];
  std::vector<float> z;
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;
    z.clear();
    while (b < n && keyed[b].first == keyed[a].first) z.push_back(points_[b++].z());
    keys_.push_back(keyed[a].first);
    begin_.push_back(static_cast<std::uint32_t>(a));
    cell_z_.push_back(Percentile(z, options.cell_percentile));
    a = b;
  }
  begin_.push_back(static_cast<std::uint32_t>(n));
}

std::size_t MapContext::CountInRing(const Eigen::Vector2d& xy, double r0, double r1, double z0,
                                    double z1) const {
  const double a2 = r0 * r0, b2 = r1 * r1;
  std::size_t count = 0;
  seg::ForEachXyColumn(xy, r1, options_.ground_cell, [&](std::int64_t, std::uint64_t first, std::uint64_t last) {
    auto it = std::lower_bound(keys_.begin(), keys_.end(), first);
    for (; it != keys_.end() && *it <= last; ++it) {
      const auto c = static_cast<std::size_t>(it - keys_.begin());
      for (std::uint32_t k = begin_[c]; k < begin_[c + 1]; ++k) {
        const Eigen::Vector3f& p = points_[k];
        if (p.z() < z0 || p.z() > z1) continue;
        const double d2 = (p.head<2>().cast<double>() - xy).squaredNorm();
        count += d2 >= a2 && d2 <= b2;
      }
    }
  });
  return count;
}

bool MapContext::GroundAt(const Eigen::Vector2d& xy, double radius, double& z) const {
  if (keys_.empty()) return false;
  const double cell = options_.ground_cell;
  const double inner = radius + options_.ring_margin;
  std::vector<float> values;
  for (double width = options_.ring_width, tries = 0; tries < 3; width *= 2.0, ++tries) {
    const double outer = inner + width;
    values.clear();
    seg::ForEachXyColumn(xy, outer, cell, [&](std::int64_t ix, std::uint64_t first, std::uint64_t last) {
      const double cx = (static_cast<double>(ix) + 0.5) * cell - xy.x();
      auto it = std::lower_bound(keys_.begin(), keys_.end(), first);
      for (; it != keys_.end() && *it <= last; ++it) {
        const double cy = (static_cast<double>(seg::XyCellY(*it)) + 0.5) * cell - xy.y();
        const double d = std::hypot(cx, cy);
        if (d >= inner && d <= outer) values.push_back(cell_z_[static_cast<std::size_t>(it - keys_.begin())]);
      }
    });
    if (!values.empty()) {
      z = Percentile(values, options_.ring_percentile);
      return true;
    }
  }
  return false;
}

ClusterGeometry ComputeClusterGeometry(const std::vector<Eigen::Vector3f>& points,
                                       const std::vector<std::uint32_t>& indices,
                                       const MapContext& context,
                                       const ClusterGeometryOptions& options) {
  ClusterGeometry g;
  g.num_points = static_cast<int>(indices.size());
  if (indices.empty()) return g;
  Eigen::Vector3d lo = points[indices[0]].cast<double>(), hi = lo, sum = Eigen::Vector3d::Zero();
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d p = points[i].cast<double>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    sum += p;
  }
  g.centroid = sum / static_cast<double>(indices.size());
  g.z_min = lo.z();
  g.z_max = hi.z();
  g.extent_x = hi.x() - lo.x();
  g.extent_y = hi.y() - lo.y();
  g.extent_z = hi.z() - lo.z();

  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d d = points[i].cast<double>() - g.centroid;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(indices.size());
  const Eigen::Vector3d values = seg::SymmetricEigenvalues(cov);
  g.eigenvalues = Eigen::Vector3d(values[2], values[1], values[0]);
  if (values[2] > values[1] * (1.0 + 1e-9) && values[2] > 0.0) {
    g.principal_axis = seg::SymmetricEigenvector(cov, values[2]);
    if (g.principal_axis.z() < 0) g.principal_axis = -g.principal_axis;
  }
  g.tilt_deg = std::acos(std::clamp(g.principal_axis.z(), -1.0, 1.0)) * 180.0 / M_PI;

  std::vector<Eigen::Vector2d> xy(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) xy[k] = points[indices[k]].head<2>().cast<double>();
  g.xy_extent = MainExtent(xy);

  // Horizontal slices: counting sort of the points by slice.
  const double h = options.slice_height;
  const auto slices = static_cast<std::size_t>(std::floor(g.extent_z / h)) + 1;
  std::vector<std::uint32_t> start(slices + 1, 0);
  std::vector<std::uint32_t> slice_of(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto s = std::min(slices - 1, static_cast<std::size_t>((points[indices[k]].z() - g.z_min) / h));
    slice_of[k] = static_cast<std::uint32_t>(s);
    ++start[s + 1];
  }
  for (std::size_t s = 0; s < slices; ++s) start[s + 1] += start[s];
  std::vector<Eigen::Vector2d> sorted(indices.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < indices.size(); ++k) sorted[fill[slice_of[k]]++] = xy[k];
  }
  std::vector<float> widths;
  std::vector<Eigen::Vector2d> slice;
  for (std::size_t s = 0; s < slices; ++s) {
    if (start[s + 1] - start[s] < 3) continue;
    slice.assign(sorted.begin() + start[s], sorted.begin() + start[s + 1]);
    widths.push_back(static_cast<float>(MainExtent(slice)));
  }
  g.diameter = widths.empty() ? g.xy_extent : Percentile(widths, 50.0);

  // Base: the lowest slice's centroid, standing on the local ground around it.
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  const std::uint32_t base_count = start[1] - start[0];
  for (std::uint32_t k = start[0]; k < start[1]; ++k) base += sorted[k];
  base /= static_cast<double>(base_count);
  double base_radius = 0.0;
  for (std::uint32_t k = start[0]; k < start[1]; ++k) {
    base_radius = std::max(base_radius, (sorted[k] - base).norm());
  }
  double ground_z = g.z_min;
  g.ground_found = context.GroundAt(base, std::min(base_radius, 5.0), ground_z);
  g.ground_z = g.ground_found ? ground_z : g.z_min;
  g.base = Eigen::Vector3d(base.x(), base.y(), g.ground_z);
  g.height = g.z_max - g.ground_z;
  g.base_gap = g.z_min - g.ground_z;

  // Clutter: what of the map stands right around the cluster, at the cluster's heights.
  g.clutter = std::numeric_limits<double>::quiet_NaN();
  if (g.xy_extent <= kClutterMaxWidth) {
    const double z0 = g.ground_z + kClutterAboveGround;
    std::size_t own = 0;
    for (std::uint32_t i : indices) own += points[i].z() >= z0;
    const double radius = 0.5 * g.xy_extent;
    const Eigen::Vector2d center = g.centroid.head<2>();
    const std::size_t around = context.CountInRing(center, radius + kClutterRing[0],
                                                   radius + kClutterRing[1], z0, g.z_max);
    g.clutter = static_cast<double>(around) / static_cast<double>(std::max<std::size_t>(own, 1));
  }

  // A foot hidden from the sensor leaves the cluster floating; a car, a wall or a hedge that
  // rises to where the cluster starts is what hides it.
  if (g.base_gap > kOccluderMinGap) {
    const double z1 = g.z_min;
    const double z0 = std::max(z1 - kOccluderBand, g.ground_z + kOccluderAboveGround);
    const double radius = 0.5 * g.xy_extent;
    g.foot_occluded = z1 > z0 && context.CountInRing(g.centroid.head<2>(), radius + kOccluderClearance,
                                                     radius + options.occluder_radius, z0, z1) >=
                                     kOccluderMinPoints;
  }
  return g;
}

bool StandsOnGround(const ClusterGeometry& g, double max_gap, double max_hidden_gap) {
  return g.base_gap <= max_gap || (g.foot_occluded && g.base_gap <= max_hidden_gap);
}

}  // namespace landmarker
