#pragma once
// The depth buffer of one camera frame, rendered from the whole map: every point in view is
// drawn as a square splat whose side follows its footprint and depth (a point at depth z covers
// about splat_scale * focal * footprint / z pixels), keeping the nearest depth per pixel. It is
// what decides whether a landmark point is visible or hidden behind a car, a wall or a tree.

#include "landmarker/projection/camera_view.h"
#include "landmarker/projection/map_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace landmarker {

inline constexpr float kNoDepth = std::numeric_limits<float>::infinity();

struct DepthBuffer {
  int width = 0;
  int height = 0;
  std::vector<float> depth;    ///< row-major camera z [m]; kNoDepth where nothing was drawn
  /// Optional: depth of the nearest point whose centre falls in the pixel (no splat); filled
  /// only when asked for (overlays of the projected map).
  std::vector<float> centres;

  float at(int x, int y) const { return depth[static_cast<std::size_t>(y) * width + x]; }
};

/// Half sizes of a point's splat along u and v [px].
struct SplatSize {
  float half_u = 0.5f;
  float half_v = 0.5f;
};

/// The splat of a point projected to `p` that stands for a disc of diameter
/// splat_scale * footprint [m] with unit normal `normal_in_camera` (zero: no normal, drawn as
/// if facing the camera): the half extents of the disc's image, from the projection's Jacobian
/// (f / z) [[1, 0, -x/z], [0, 1, -y/z]], so surfaces seen at a grazing angle get thin splats.
/// Each half size is clamped to [0.5, max_splat_px / 2].
template <class Normal>
inline SplatSize SplatOf(const ProjectedPoint& p, const Normal& normal_in_camera,
                         float footprint, float focal, const ProjectionOptions& o) {
  const float radius = 0.5f * static_cast<float>(o.splat_scale) * footprint * focal / p.depth;
  if (radius <= 0.5f) return {0.5f, 0.5f};  // one pixel whatever the orientation
  float su = 1.0f, sv = 1.0f;
  const Eigen::Vector3f n = normal_in_camera;
  if (n.z() != 0.0f || n.x() != 0.0f || n.y() != 0.0f) {
    const float du = n.x() - n.z() * p.x, dv = n.y() - n.z() * p.y;
    su = std::sqrt(std::max(0.0f, 1.0f + p.x * p.x - du * du));
    sv = std::sqrt(std::max(0.0f, 1.0f + p.y * p.y - dv * dv));
  }
  const float cap = 0.5f * static_cast<float>(o.max_splat_px);
  return {std::min(std::max(radius * su, 0.5f), cap), std::min(std::max(radius * sv, 0.5f), cap)};
}

/// The pixel range [x0, x1] covered by a splat of half size `half` centred at `u` (pixel
/// centres at integers); at least the pixel containing u.
inline void SplatSpan(float u, float half, int& x0, int& x1) {
  x0 = static_cast<int>(std::ceil(u - half));
  x1 = static_cast<int>(std::floor(u + half));
  if (x1 < x0) x0 = x1 = static_cast<int>(std::floor(u + 0.5f));
}

struct DepthRenderStats {
  std::size_t cells_visited = 0;   ///< grid cells in the frustum
  std::size_t points_tested = 0;   ///< points of those cells
  std::size_t points_drawn = 0;    ///< points in view that were splatted
};

/// Occlusion tolerance at `depth`: max(depth_tolerance_m, depth_tolerance_rel * depth) [m].
inline float DepthTolerance(float depth, const ProjectionOptions& o) {
  return std::max(static_cast<float>(o.depth_tolerance_m),
                  static_cast<float>(o.depth_tolerance_rel) * depth);
}

/// Fills gaps between scan lines: a pixel that has something nearer (beyond the tolerance)
/// within `radius` px both above and below it takes the farther of the two nearest depths, if
/// the two agree within the tolerance (one surface); then the same left/right. Silhouettes stay
/// where they are (a pixel beside an object has nearer pixels on one side only), and so does a
/// pixel between two different surfaces (a thin pole seen between a sign above and a car below).
void FillDepthHoles(DepthBuffer& buffer, int radius, const ProjectionOptions& options);

/// Renders the depth buffer of `map` for `view` (parallel over cells with one buffer per thread,
/// merged by minimum: the result does not depend on thread timing), then fills its holes
/// (options.hole_fill_px).
DepthBuffer RenderDepth(const MapIndex& map, const CameraView& view,
                        const ProjectionOptions& options, bool keep_centres = false,
                        DepthRenderStats* stats = nullptr);

}  // namespace landmarker
