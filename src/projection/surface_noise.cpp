#include "landmarker/projection/surface_noise.h"

#include "neighbourhood_shape.h"

#include <algorithm>
#include <cmath>

namespace landmarker {

SurfaceNoiseResult SmoothSurfaceNoise(const std::vector<Eigen::Vector3f>& points,
                                      const SurfaceNoiseOptions& o) {
  SurfaceNoiseResult result;
  result.points = points;
  if (o.radius_m <= 0.0 || points.empty()) return result;
  const float radius = static_cast<float>(o.radius_m);
  const CubeGrid grid(points, radius);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const NeighbourhoodShape shape = ShapeAround(grid, points[i], radius);
    if (shape.count < o.min_neighbours) continue;
    const auto& eig = shape.eig;  // ascending eigenvalues
    const Eigen::Vector3d& mean = shape.mean;
    const double across = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
    const double in_plane = std::sqrt(std::max(eig.eigenvalues()(1), 0.0));
    // A surface: wide in the plane (one scan line alone is a line, and any plane holds it)
    // and thin across it.
    if (in_plane < o.min_width * o.radius_m || in_plane < o.min_flatness * across) continue;
    const Eigen::Vector3d normal = eig.eigenvectors().col(0);
    // The point is at offset 0; its signed distance from the plane through `mean`.
    const double distance = -mean.dot(normal);
    // Only the part beyond the band: moving every point onto the plane would flatten a
    // curved surface (the plane through the neighbours lies inside a pole), the band keeps it.
    const double band = o.keep_spread * across;
    const double excess = distance - std::clamp(distance, -band, band);
    if (std::abs(excess) < 1e-6) continue;  // below a micrometre: rounding, not noise
    const double shift = std::clamp(excess, -o.max_shift_m, o.max_shift_m);
    result.points[i] = points[i] - (shift * normal).cast<float>();
    ++result.moved;
  }
  return result;
}

}  // namespace landmarker
