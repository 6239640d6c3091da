#include "landmarker/projection/thin_parts.h"

#include "landmarker/core/cube_grid.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace landmarker {

ThinParts FindThinParts(const std::vector<Eigen::Vector3f>& points, const ThinPartOptions& o) {
  ThinParts parts;
  const std::size_t n = points.size();
  parts.thin.assign(n, 0);
  if (o.radius_m <= 0.0 || n == 0) return parts;
  const float radius = static_cast<float>(o.radius_m);
  const CubeGrid grid(points, radius);

  // 1. Shape of each neighbourhood: thin when its spread across the main axis is small, the
  //    spread along it several times larger and the axis not vertical.
  std::vector<Eigen::Vector3f> axis(n, Eigen::Vector3f::Zero());
  for (std::uint32_t i = 0; i < n; ++i) {
    // Moments about the point itself (offsets are small: no cancellation in float sums).
    int count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    grid.ForEachNeighbour(points[i], radius, [&](std::uint32_t, const Eigen::Vector3f& d) {
      const Eigen::Vector3d e = d.cast<double>();
      ++count;
      sum += e;
      outer += e * e.transpose();
    });
    if (count < o.min_neighbours) continue;
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d cov = outer / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);  // ascending eigenvalues
    const double across = std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
    const double along = std::sqrt(std::max(eig.eigenvalues()(2), 0.0));
    const double tilt_deg =
        std::acos(std::min(1.0, std::abs(eig.eigenvectors()(2, 2)))) * 180.0 / M_PI;
    if (across <= o.max_spread_m && along >= o.min_elongation * std::max(across, 1e-6) &&
        tilt_deg >= o.min_tilt_deg) {
      parts.thin[i] = 1;
      axis[i] = eig.eigenvectors().col(2).cast<float>();
    }
  }

  // 2. Segments: each thin point to its nearest thin neighbour ahead and behind along its axis.
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!parts.thin[i]) continue;
    std::uint32_t best[2] = {0, 0};
    float best_d2[2] = {std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::infinity()};
    grid.ForEachNeighbour(points[i], radius, [&](std::uint32_t j, const Eigen::Vector3f& d) {
      if (j == i || !parts.thin[j]) return;
      const float d2 = d.squaredNorm();
      const int side = d.dot(axis[i]) >= 0.0f ? 0 : 1;
      if (d2 < best_d2[side] || (d2 == best_d2[side] && j < best[side])) {
        best_d2[side] = d2;
        best[side] = j;
      }
    });
    for (int side = 0; side < 2; ++side) {
      if (std::isfinite(best_d2[side]))
        parts.links.emplace_back(std::min(i, best[side]), std::max(i, best[side]));
    }
  }
  std::sort(parts.links.begin(), parts.links.end());
  parts.links.erase(std::unique(parts.links.begin(), parts.links.end()), parts.links.end());
  return parts;
}

}  // namespace landmarker
