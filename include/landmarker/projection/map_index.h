#pragma once
// The map prepared once per labelling run: points sorted into a regular 3D grid (each cell a
// contiguous range with its tight bounds, so a camera frame visits only the cells in its frustum
// and range), and for every point its footprint (the surface it stands for, ~ the point
// spacing) and, where its neighbourhood is planar, the surface normal. Both size the point's
// splat in the depth buffer: a point at depth z covers about focal * footprint / z pixels,
// foreshortened by the angle under which the camera sees its surface (the road ahead is a thin
// strip, not a wall of squares). Both come from the points of each voxel: their covariance gives
// the area they cover (spacing = sqrt(area / n)) and, when flat, the normal.

#include "landmarker/core/point_cloud.h"
#include "landmarker/projection/projection_options.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace landmarker {

struct MapCell {
  Eigen::Vector3f lo = Eigen::Vector3f::Zero();  ///< tight bounds of the cell's points [m]
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();
  std::uint32_t begin = 0;  ///< range in MapIndex::points
  std::uint32_t end = 0;
};

struct MapIndex {
  std::vector<Eigen::Vector3f> points;      ///< map points (local coordinates), cell by cell
  std::vector<float> footprint;             ///< per point [m]
  std::vector<Eigen::Vector3f> normal;      ///< per point, unit; zero where not planar
  /// per point, 1 where its voxel's points lie along a line (a branch, a wire): flat as well
  /// when seen from one side, but not a surface
  std::vector<std::uint8_t> linear;
  std::vector<std::uint32_t> map_index;     ///< index of each point in the input cloud
  std::vector<MapCell> cells;
  double cell_size = 4.0;                   ///< [m]
  double median_footprint = 0.0;            ///< [m], for logs
  Eigen::Vector3f lo = Eigen::Vector3f::Zero();  ///< bounds of all points [m]
  Eigen::Vector3f hi = Eigen::Vector3f::Zero();

  std::size_t size() const { return points.size(); }
};

/// Sorts the map into cells and assigns footprints (options.footprint_m, or the density
/// estimate clamped to [footprint_min_m, footprint_max_m]). Deterministic.
MapIndex BuildMapIndex(const PointCloud& map, const ProjectionOptions& options = {});

struct SurfaceEstimate {
  std::vector<float> footprint;         ///< [m], clamped to [footprint_min_m, footprint_max_m]
  std::vector<Eigen::Vector3f> normal;  ///< unit normal, or zero (not planar, or too few points)
  std::vector<std::uint8_t> linear;     ///< 1 where the voxel's points lie along a line
};

/// Footprints (options.footprint_m when set, else the density estimate) and normals of any
/// cloud; used for the map and for landmark clouds. Deterministic.
SurfaceEstimate EstimateSurfaces(const std::vector<Eigen::Vector3f>& points,
                                 const ProjectionOptions& options = {});

}  // namespace landmarker
