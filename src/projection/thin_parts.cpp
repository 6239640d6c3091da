#include "landmarker/projection/thin_parts.h"

#include "neighbourhood_shape.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace landmarker {
namespace {

// Marks the points whose neighbourhood of `radius` is a thin tilted line, with the line's
// direction in `axis`, among those with `judge` set; clears `judge` where the neighbourhood
// spreads over most of its diameter (it showed its shape: no second look).
void JudgeShapes(const std::vector<Eigen::Vector3f>& points, const CubeGrid& grid, float radius,
                 const ThinPartOptions& o, std::vector<std::uint8_t>& judge,
                 std::vector<std::uint8_t>& thin, std::vector<Eigen::Vector3f>& axis) {
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (!judge[i]) continue;
    const NeighbourhoodShape shape = ShapeAround(grid, points[i], radius);
    if (shape.count < o.min_neighbours) continue;
    const auto& eig = shape.eig;  // ascending eigenvalues
    const double across = std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
    const double along = std::sqrt(std::max(eig.eigenvalues()(2), 0.0));
    const double tilt_deg =
        std::acos(std::min(1.0, std::abs(eig.eigenvectors()(2, 2)))) * 180.0 / M_PI;
    if (across <= o.max_spread_m && along >= o.min_elongation * std::max(across, 1e-6) &&
        tilt_deg >= o.min_tilt_deg) {
      thin[i] = 1;
      axis[i] = eig.eigenvectors().col(2).cast<float>();
      judge[i] = 0;
    } else if (along >= 0.4 * radius) {  // an RMS of 0.4 r: points over ~70 % of the diameter
      judge[i] = 0;
    }
  }
}

}  // namespace

ThinParts FindThinParts(const std::vector<Eigen::Vector3f>& points, const ThinPartOptions& o) {
  ThinParts parts;
  const std::size_t n = points.size();
  parts.thin.assign(n, 0);
  if (o.radius_m <= 0.0 || n == 0) return parts;
  const float radius = static_cast<float>(o.radius_m);
  const float wide_radius = static_cast<float>(std::max(1.0, o.wide_factor) * o.radius_m);
  const CubeGrid grid(points, radius);
  std::optional<CubeGrid> wide_grid;
  if (wide_radius > radius) wide_grid.emplace(points, wide_radius);
  const CubeGrid& link_grid = wide_grid ? *wide_grid : grid;

  // 1. Shape of each neighbourhood: thin when its spread across the main axis is small, the
  //    spread along it several times larger and the axis not vertical. Points whose
  //    neighbourhood is too small to show a shape (fewer than min_neighbours, or spread over
  //    less than ~70 % of its diameter: one patch of a far branch) get a second look in the
  //    wide neighbourhood.
  std::vector<Eigen::Vector3f> axis(n, Eigen::Vector3f::Zero());
  std::vector<std::uint8_t> judge(n, 1);
  JudgeShapes(points, grid, radius, o, judge, parts.thin, axis);
  if (wide_grid) JudgeShapes(points, *wide_grid, wide_radius, o, judge, parts.thin, axis);

  // 2. Segments: each thin point to its nearest thin neighbour ahead and behind along its axis
  //    (within the wide radius, which reaches the next patch of a far branch).
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!parts.thin[i]) continue;
    std::uint32_t best[2] = {0, 0};
    float best_d2[2] = {std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::infinity()};
    link_grid.ForEachNeighbour(points[i], std::max(radius, wide_radius),
                               [&](std::uint32_t j, const Eigen::Vector3f& d) {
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
